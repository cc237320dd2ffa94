#include "number_checks.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace fapkit::cli {
namespace {

std::optional<double> parse_number(const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const char* start = text.data();
  if (start != end && *start == '+') ++start;  // from_chars takes no '+'; CLI11 does
  const auto [stop, error] = std::from_chars(start, end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_whole_number(const std::string& text) {
  long long value = 0;
  const char* end = text.data() + text.size();
  const char* start = text.data();
  if (start != end && *start == '+') ++start;
  const auto [stop, error] = std::from_chars(start, end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

// A bound on a number check: inclusive or not.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool above_min = false;  // min itself excluded

  bool holds(double value) const { return (above_min ? value > min : value >= min) && value <= max; }
  std::string text() const {
    if (std::isinf(max)) {
      if (std::isinf(min)) return "any number";
      return above_min ? fmt::format("above {:g}", min) : fmt::format("{:g} or more", min);
    }
    return fmt::format("{:g} to {:g}", min, max);
  }
};

CLI::Validator number_check(const Bounds& bounds, const std::string& kind) {
  return CLI::Validator(
      [bounds, kind](std::string& text) -> std::string {
        const std::optional<double> value = parse_number(text);
        if (!value) return fmt::format("{} is not a number", text);
        if (!bounds.holds(*value)) return fmt::format("{} is not {}", text, bounds.text());
        return {};
      },
      std::isinf(bounds.min) && std::isinf(bounds.max) ? kind : fmt::format("{} {}", kind, bounds.text()));
}

}  // namespace

CLI::Validator number() { return number_check({}, "NUMBER"); }

CLI::Validator number_in(double min, double max) { return number_check({min, max, false}, "NUMBER"); }

CLI::Validator positive_number() {
  return number_check({0, std::numeric_limits<double>::infinity(), true}, "NUMBER");
}

CLI::Validator non_negative_number() {
  return number_check({0, std::numeric_limits<double>::infinity(), false}, "NUMBER");
}

CLI::Validator whole_number_in(long long min, long long max) {
  const std::string range = max == std::numeric_limits<long long>::max() ? fmt::format("{} or more", min)
                                                                         : fmt::format("{} to {}", min, max);
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        const std::optional<long long> value = parse_whole_number(text);
        if (!value) return fmt::format("{} is not a whole number", text);
        if (*value < min || *value > max) return fmt::format("{} is not {}", text, range);
        return {};
      },
      "WHOLE NUMBER " + range);
}

CLI::Validator whole_number_from(long long min) { return whole_number_in(min, std::numeric_limits<long long>::max()); }

}  // namespace fapkit::cli
