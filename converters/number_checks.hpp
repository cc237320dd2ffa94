#pragma once
// The checks of every numeric option. CLI11's own (CLI::Range, CLI::PositiveNumber) answer a
// word with the range message and print the range with std::to_string, which turns "above 0"
// into "0.000000 to 1797693134862315...". These say "not a number" for what does not parse and
// write a range as a reader would ("1 to 50", "above 0", "0 or more").
#include <CLI/CLI.hpp>

namespace fapkit::cli {

// A finite number (what does not parse, or is nan or inf, is refused).
CLI::Validator number();
// A finite number from min to max, both included.
CLI::Validator number_in(double min, double max);
// A finite number above 0.
CLI::Validator positive_number();
// A finite number of 0 or more.
CLI::Validator non_negative_number();
// A whole number from min to max, both included.
CLI::Validator whole_number_in(long long min, long long max);
// A whole number of min or more.
CLI::Validator whole_number_from(long long min);

}  // namespace fapkit::cli
