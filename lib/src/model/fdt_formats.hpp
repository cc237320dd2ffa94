#pragma once
// What the three FDT file formats share: assembling a table from regions read one by one
// (with the checks every format needs), and writing numbers losslessly.
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit::detail {

// Collects regions in file order and refuses numbers out of 1..16, duplicates, missing
// regions, and std given for some regions but not others.
class FdtBuilder {
 public:
  explicit FdtBuilder(std::string file) : file_(std::move(file)) {}

  // `where` locates the region's entry (a row, an element).
  void add(int number, const FdtParameters& parameters, const std::optional<FdtParameters>& std_dev,
           const SourceLocation& where);
  // `end` is where a missing region would have had to be (the end of the table).
  Fdt finish(std::string expression, std::optional<int> subjects, const SourceLocation& end);

 private:
  struct Seen {
    SourceLocation where;
    bool has_std = false;
  };
  std::string file_;
  Fdt table_;
  std::array<std::optional<Seen>, region_count> seen_;
  std::array<FdtParameters, region_count> std_dev_{};
};

// How a group of numbers is written: fixed decimals when some count from 3 to 12 gives
// back every value exactly, else each value's shortest exact form (decimals = nullopt).
struct NumberStyle {
  std::optional<int> decimals;
};
NumberStyle lossless_style(std::span<const double> values);
std::string format_number(double value, NumberStyle style);

// Every parameter (or std) of the table, region by region, for lossless_style.
std::array<double, region_count * quadratic_parameter_count> all_parameters(const Fdt& table);
std::array<double, region_count * quadratic_parameter_count> all_std(const Fdt& table);

// Exactly "a1".."b6" -> 0..11.
std::optional<int> parameter_index(std::string_view name);

Fdt parse_fdt_xml(std::string_view text, const std::string& file);
Fdt parse_fdt_csv(std::string_view text, const std::string& file);
Fdt parse_fdt_table(std::string_view text, const std::string& file);

std::string format_fdt_xml(const Fdt& table);
std::string format_fdt_csv(const Fdt& table);
std::string format_fdt_table(const Fdt& table);

}  // namespace fapkit::detail
