// FDT as CSV: a header line, then one row per region: region,a1,...,a6,b1,...,b6, and
// a1_std..b6_std when the table has a std. CSV has no room for the expression name: it is
// the file's stem.
#include <fmt/format.h>

#include <vector>

#include "fapkit/model/expression_name.hpp"
#include "model/fdt_formats.hpp"
#include "core/text_input.hpp"

namespace fapkit::detail {

namespace {

std::vector<std::string> csv_columns(bool with_std) {
  std::vector<std::string> columns{"region"};
  for (auto name : quadratic_parameter_names) columns.emplace_back(name);
  if (with_std)
    for (auto name : quadratic_parameter_names) columns.push_back(std::string(name) + "_std");
  return columns;
}

FdtParameters row_values(const std::vector<Token>& fields, std::size_t first, const std::vector<std::string>& columns,
                         const std::string& file, int line) {
  FdtParameters values;
  for (int j = 0; j < quadratic_parameter_count; ++j) {
    const Token& field = fields[first + j];
    const std::string& column = columns[first + j];
    if (field.text.empty()) throw ParseError({file, line, field.column}, fmt::format("{} is missing", column));
    const auto value = parse_double(field.text);
    if (!value) throw ParseError({file, line, field.column}, fmt::format("{}: \"{}\" is not a number", column, field.text));
    values[j] = *value;
  }
  return values;
}

}  // namespace

Fdt parse_fdt_csv(std::string_view text, const std::string& file) {
  std::vector<TextLine> lines;
  for (const TextLine& line : split_lines(text))
    if (!trim(line.text).empty()) lines.push_back(line);
  const std::string expected_header = fmt::format("{}", fmt::join(csv_columns(false), ","));
  if (lines.empty()) throw ParseError({file}, fmt::format("no header line (expected \"{}\")", expected_header));

  const TextLine& header = lines.front();
  const std::vector<Token> names = split_fields(header.text);
  if (names.front().text != "region")
    throw ParseError({file, header.number}, fmt::format("the first line must be the header \"{}\"", expected_header));
  const bool with_std = names.size() == csv_columns(true).size();
  const std::vector<std::string> columns = csv_columns(with_std);
  if (names.size() != columns.size())
    throw ParseError({file, header.number}, fmt::format("the header has {} columns, expected 13 (\"{}\") or 25 (with a1_std..b6_std)",
                                                       names.size(), expected_header));
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (names[i].text != columns[i])
      throw ParseError({file, header.number, names[i].column},
                       fmt::format("header column {} is \"{}\", expected \"{}\"", i + 1, names[i].text, columns[i]));

  FdtBuilder builder(file);
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const TextLine& line = lines[r];
    const std::vector<Token> fields = split_fields(line.text);
    if (fields.size() != columns.size())
      throw ParseError({file, line.number}, fmt::format("the row has {} fields, the header {}", fields.size(), columns.size()));
    const auto number = parse_int(fields[0].text);
    if (!number)
      throw ParseError({file, line.number, fields[0].column}, fmt::format("region \"{}\" is not a whole number", fields[0].text));
    const FdtParameters parameters = row_values(fields, 1, columns, file, line.number);
    std::optional<FdtParameters> std_dev;
    if (with_std) std_dev = row_values(fields, 1 + quadratic_parameter_count, columns, file, line.number);
    builder.add(*number, parameters, std_dev, {file, line.number, 1});
  }
  return builder.finish(expression_from_file(file), std::nullopt, {file, lines.back().number});
}

std::string format_fdt_csv(const Fdt& table) {
  const NumberStyle style = lossless_style(all_parameters(table));
  const NumberStyle std_style = lossless_style(all_std(table));
  std::string out = fmt::format("{}\n", fmt::join(csv_columns(table.std_dev.has_value()), ","));
  for (int k = 0; k < region_count; ++k) {
    out += std::to_string(k + 1);
    for (double value : table.regions[k].parameters()) out.append(",").append(format_number(value, style));
    if (table.std_dev)
      for (double value : (*table.std_dev)[k]) out.append(",").append(format_number(value, std_style));
    out += '\n';
  }
  return out;
}

}  // namespace fapkit::detail
