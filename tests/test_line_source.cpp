// The readers' line source (core/line_source.hpp): every line of any input comes back whole,
// whatever the reads return, and a short input is read through a small buffer.
#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "src/core/line_source.hpp"
#include "support.hpp"

using fapkit::detail::LineSource;

namespace {

struct Reads {
  explicit Reads(std::string input) : text(std::move(input)) {}
  std::string text;
  std::size_t at = 0;
  std::size_t largest_piece = 0;   // 0: each read fills what it is given
  std::vector<std::size_t> asked;  // what each read was offered
  std::mt19937 random{5};

  std::size_t read(char* into, std::size_t most) {
    asked.push_back(most);
    std::size_t count = std::min(most, text.size() - at);
    if (largest_piece) count = std::min(count, std::uniform_int_distribution<std::size_t>(1, largest_piece)(random));
    std::copy_n(text.data() + at, count, into);
    at += count;
    return count;
  }
};

std::vector<std::string> lines_of(Reads& reads, std::size_t max_length, bool* too_long = nullptr) {
  LineSource source([&reads](char* into, std::size_t most) { return reads.read(into, most); }, max_length);
  std::vector<std::string> lines;
  std::string_view line;
  bool newline = false;
  for (;;) {
    const auto status = source.next(line, newline);
    if (status == LineSource::Status::end) break;
    if (status == LineSource::Status::too_long) {
      if (too_long) *too_long = true;
      break;
    }
    lines.emplace_back(line);
  }
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + '\n';
  return text;
}

}  // namespace

TEST_CASE("line source: lines of every length across the buffer's growth come back whole") {
  // Lengths around the first buffer (64 KiB), the full chunk (1 MiB) and beyond it.
  const std::vector<std::size_t> lengths = {0, 1, 65535, 65536, 65537, 3, 200000, (1u << 20) - 1, 1u << 20,
                                            (1u << 20) + 1, 2500000, 7, 0, 131072};
  std::vector<std::string> expected;
  for (std::size_t i = 0; i < lengths.size(); ++i) expected.push_back(std::string(lengths[i], char('a' + i)));
  for (std::size_t piece : {std::size_t(0), std::size_t(1000), std::size_t(100000)}) {
    CAPTURE(piece);
    Reads reads{joined(expected)};
    reads.largest_piece = piece;
    CHECK(lines_of(reads, 3000000) == expected);
  }
}

TEST_CASE("line source: the last line without a newline, and a line over the limit") {
  Reads unterminated{"one\ntwo\nthree"};
  CHECK(lines_of(unterminated, 100) == std::vector<std::string>{"one", "two", "three"});

  for (std::size_t limit : {std::size_t(10), std::size_t(70000), std::size_t(1u << 20)}) {
    CAPTURE(limit);
    Reads reads{"short\n" + std::string(limit + 1, 'x') + "\nafter\n"};
    bool too_long = false;
    CHECK(lines_of(reads, limit, &too_long) == std::vector<std::string>{"short"});
    CHECK(too_long);
    // The buffer never grows past what the limit needs.
    CHECK(*std::max_element(reads.asked.begin(), reads.asked.end()) <= std::max<std::size_t>(limit + (1u << 20), 1u << 20));
  }
}

TEST_CASE("line source: a short input is read through a small buffer, a long one through growing reads") {
  Reads short_input{"frame 1\nframe 2\n"};
  CHECK(lines_of(short_input, 100).size() == 2);
  CHECK(short_input.asked.front() == std::size_t(1) << 16);

  // Full reads double the buffer up to 1 MiB beside the line in progress, which the reads then keep.
  std::string text;
  while (text.size() < (std::size_t(6) << 20)) text += "0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15\n";
  Reads long_input{text};
  CHECK(lines_of(long_input, 1000).size() == text.size() / 38);
  REQUIRE(long_input.asked.size() > 6);
  for (std::size_t i = 0; i + 1 < 5; ++i) CHECK(long_input.asked[i + 1] > long_input.asked[i]);
  CHECK(*std::max_element(long_input.asked.begin(), long_input.asked.end()) <= (std::size_t(1) << 20) + 38);
  CHECK(long_input.asked[long_input.asked.size() / 2] > std::size_t(900) << 10);
}
