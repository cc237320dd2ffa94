#pragma once
// std::to_chars(first, last, value) for a double, the shortest form that reads back as the same
// value: the same characters (fixed or scientific, whichever is shorter, fixed on a tie; an
// integer's exact digits), about a third faster. Its shortest digits come from fmt's Dragonbox,
// those of libstdc++ from Ryu: both the shortest digits nearest the value, the same ones
// (tests/test_fdt_sequence.cpp compares the two on millions of values). Writing a frame's
// numbers is most of fap2fdt --all's time with CSV output.
#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace fapkit::detail {

// Room to leave after `out`: the longest form is 24 characters, and whole groups of digits
// are stored past it.
inline constexpr std::size_t shortest_decimal_room = 48;

namespace shortest {

inline constexpr char two_digits[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

inline constexpr std::uint64_t powers_of_ten[] = {1ull,
                                                  10ull,
                                                  100ull,
                                                  1000ull,
                                                  10000ull,
                                                  100000ull,
                                                  1000000ull,
                                                  10000000ull,
                                                  100000000ull,
                                                  1000000000ull,
                                                  10000000000ull,
                                                  100000000000ull,
                                                  1000000000000ull,
                                                  10000000000000ull,
                                                  100000000000000ull,
                                                  1000000000000000ull,
                                                  10000000000000000ull,
                                                  100000000000000000ull,
                                                  1000000000000000000ull,
                                                  10000000000000000000ull};

// The digits of n > 0: floor(log10 n) + 1, from its bit length (1233 / 4096 < log10 2).
inline int decimal_length(std::uint64_t n) {
  const int guess = ((64 - std::countl_zero(n)) * 1233) >> 12;
  return guess + (n >= powers_of_ten[guess]);
}

inline void write_two(char* at, unsigned n) { std::memcpy(at, two_digits + 2 * n, 2); }

// The `length` decimal digits of n at `at`.
inline void write_digits(char* at, std::uint64_t n, int length) {
  char* end = at + length;
  while (length >= 8) {
    end -= 8, length -= 8;
    const auto eight = static_cast<std::uint32_t>(n % 100000000);
    n /= 100000000;
    const std::uint32_t high = eight / 10000, low = eight % 10000;
    write_two(end, high / 100), write_two(end + 2, high % 100);
    write_two(end + 4, low / 100), write_two(end + 6, low % 100);
  }
  while (length >= 2) {
    end -= 2, length -= 2;
    write_two(end, static_cast<unsigned>(n % 100));
    n /= 100;
  }
  if (length) *--end = static_cast<char>('0' + n);
}

}  // namespace shortest

// As std::to_chars(out, last, value); `last - out` at least shortest_decimal_room.
inline char* to_chars_shortest(char* out, char* last, double value) {
  using namespace shortest;
  if (!std::isfinite(value)) return std::to_chars(out, last, value).ptr;
  char* const start = out;
  *out = '-';
  out += std::signbit(value);
  if (value == 0) {
    *out = '0';
    return out + 1;
  }
  const double magnitude = std::abs(value);
  // The value is digits * 10^exponent, digits without trailing zeros.
  std::uint64_t digits;
  int exponent;
  const bool integral = magnitude < 9007199254740992.0 && magnitude == std::trunc(magnitude);
  if (integral) {  // below 2^53 an integer's neighbours are 1 or less away: its own digits
    digits = static_cast<std::uint64_t>(magnitude);
    exponent = 0;
    while (digits % 10 == 0) digits /= 10, ++exponent;
  } else {
    const auto decimal = fmt::detail::dragonbox::to_decimal(magnitude);
    digits = decimal.significand;
    exponent = decimal.exponent;
  }
  const int length = decimal_length(digits);
  const int scientific = exponent + length - 1;  // the value is d.ddd * 10^scientific
  const int abs_scientific = scientific < 0 ? -scientific : scientific;
  const int scientific_length = length + (length > 1) + 2 + (abs_scientific < 100 ? 2 : 3);
  const int fixed_length = exponent >= 0     ? length + exponent
                           : scientific >= 0 ? length + 1
                                             : 2 + (-scientific - 1) + length;
  if (fixed_length <= scientific_length) {
    if (exponent >= 0) {
      if (integral) {
        write_digits(out, digits, length);
        std::memcpy(out + length, "00000000", 8);  // exponent <= 5: the fixed form is the shorter
        return out + fixed_length;
      }
      // A larger integer: its exact digits, as libstdc++ writes them (not the shortest ones
      // and zeros).
      if (magnitude >= 18446744073709551616.0) return std::to_chars(start, last, value).ptr;
      write_digits(out, static_cast<std::uint64_t>(magnitude), fixed_length);
      return out + fixed_length;
    }
    if (scientific >= 0) {  // d.ddd with `integer` digits before the point (length <= 17)
      const int integer = scientific + 1;
      char text[40];
      write_digits(text, digits, length);
      std::memcpy(out, text, 17);
      out[integer] = '.';
      std::memcpy(out + integer + 1, text + integer, 17);
      return out + length + 1;
    }
    const int zeros = -scientific - 1;  // at most 3: the fixed form is the shorter
    std::memcpy(out, "0.000000", 8);
    write_digits(out + 2 + zeros, digits, length);
    return out + fixed_length;
  }
  // d[.ddd]e±XX
  write_digits(out + 1, digits, length);
  out[0] = out[1];
  char* at = out + 1;
  if (length > 1) *at = '.', at += length;
  *at++ = 'e';
  *at++ = scientific < 0 ? '-' : '+';
  if (abs_scientific >= 100) *at++ = static_cast<char>('0' + abs_scientific / 100);
  write_two(at, static_cast<unsigned>(abs_scientific % 100));
  return at + 2;
}

}  // namespace fapkit::detail
