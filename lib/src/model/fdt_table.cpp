// FDT as a plain-text table laid out like the paper's Table I: a few "key: value" lines,
// a header row "region a1 ... b6", one row per region, and under a region's row a "std"
// row when the table has a std. Columns are separated by spaces.
#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "model/fdt_formats.hpp"
#include "core/text_input.hpp"

namespace fapkit::detail {

namespace {

constexpr int region_width = 6;

struct PendingRow {
  int number = 0;
  FdtParameters parameters{};
  std::optional<FdtParameters> std_dev;
  SourceLocation where;
};

FdtParameters row_values(const std::vector<Token>& tokens, const std::string& file, int line) {
  FdtParameters values;
  for (int j = 0; j < quadratic_parameter_count; ++j) {
    const Token& token = tokens[1 + j];
    const auto value = parse_double(token.text);
    if (!value)
      throw ParseError({file, line, token.column},
                       fmt::format("{}: \"{}\" is not a number", quadratic_parameter_names[j], token.text));
    values[j] = *value;
  }
  return values;
}

bool is_header(const std::vector<Token>& tokens) { return !tokens.empty() && tokens[0].text == "region"; }

void check_header(const std::vector<Token>& tokens, const std::string& file, int line) {
  for (int j = 0; j < quadratic_parameter_count; ++j) {
    const std::string_view expected = quadratic_parameter_names[j];
    if (1 + j >= static_cast<int>(tokens.size()))
      throw ParseError({file, line}, fmt::format("the header ends before {}", expected));
    if (tokens[1 + j].text != expected)
      throw ParseError({file, line, tokens[1 + j].column},
                       fmt::format("header column \"{}\", expected \"{}\"", tokens[1 + j].text, expected));
  }
  if (tokens.size() > 1 + quadratic_parameter_count)
    throw ParseError({file, line, tokens[1 + quadratic_parameter_count].column}, "the header goes on after b6");
}

}  // namespace

Fdt parse_fdt_table(std::string_view text, const std::string& file) {
  const std::vector<TextLine> lines = split_lines(text);
  std::string expression;
  std::optional<int> subjects;
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    const std::string_view content = trim(line.text);
    if (content.empty() || content.starts_with('#')) continue;
    if (is_header(tokenize(content))) break;
    const std::size_t colon = content.find(':');
    const std::string_view key = trim(content.substr(0, colon)), value = colon == std::string_view::npos ? "" : trim(content.substr(colon + 1));
    if (colon != std::string_view::npos && key == "expression") {
      expression = std::string(value);
    } else if (colon != std::string_view::npos && key == "subjects") {
      subjects = parse_int(value);
      if (!subjects) throw ParseError({file, line.number}, fmt::format("subjects: \"{}\" is not a whole number", value));
    } else {
      throw ParseError({file, line.number}, "expected \"expression: NAME\", \"subjects: N\" or the header row \"region a1 ... b6\"");
    }
  }
  if (i == lines.size()) throw ParseError({file}, "no header row \"region a1 ... b6\"");
  check_header(tokenize(lines[i].text), file, lines[i].number);

  FdtBuilder builder(file);
  std::optional<PendingRow> pending;
  const auto flush = [&] {
    if (pending) builder.add(pending->number, pending->parameters, pending->std_dev, pending->where);
    pending.reset();
  };
  for (++i; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    const std::vector<Token> tokens = tokenize(line.text);
    if (tokens.empty() || tokens[0].text.starts_with('#')) continue;
    if (tokens.size() != 1 + quadratic_parameter_count)
      throw ParseError({file, line.number}, fmt::format("the row has {} columns, expected {}", tokens.size(), 1 + quadratic_parameter_count));
    if (tokens[0].text == "std") {
      if (!pending || pending->std_dev) throw ParseError({file, line.number, tokens[0].column}, "a std row must follow its region's row");
      pending->std_dev = row_values(tokens, file, line.number);
      continue;
    }
    const auto number = parse_int(tokens[0].text);
    if (!number)
      throw ParseError({file, line.number, tokens[0].column}, fmt::format("region \"{}\" is not a whole number", tokens[0].text));
    flush();
    pending = PendingRow{*number, row_values(tokens, file, line.number), std::nullopt, {file, line.number, 1}};
  }
  flush();
  return builder.finish(std::move(expression), subjects, {file, lines.back().number});
}

std::string format_fdt_table(const Fdt& table) {
  const NumberStyle style = lossless_style(all_parameters(table));
  const NumberStyle std_style = lossless_style(all_std(table));
  std::size_t width = 0;
  for (double value : all_parameters(table)) width = std::max(width, format_number(value, style).size());
  if (table.std_dev)
    for (double value : all_std(table)) width = std::max(width, format_number(value, std_style).size());
  width += 2;

  std::string out = fmt::format("expression: {}\n", table.expression);
  if (table.subjects) out += fmt::format("subjects: {}\n", *table.subjects);
  // Provenance as comments: for people to read; the table format does not carry it.
  if (table.points) out += fmt::format("# fitted on: {} points\n", to_string(*table.points));
  for (const FdtSource& source : table.sources)
    out += fmt::format("# source: {} ({}{}{}){}\n", source.id, source.kind, source.licence.empty() ? "" : ", ",
                       source.licence, source.label.empty() ? "" : fmt::format(" as \"{}\"", source.label));
  out += fmt::format("\n{:<{}}", "region", region_width);
  for (auto name : quadratic_parameter_names) out += fmt::format("{:>{}}", name, width);
  out += '\n';
  const auto row = [&](std::string_view label, const FdtParameters& values, NumberStyle row_style) {
    out += fmt::format("{:>{}}", label, region_width);
    for (double value : values) out += fmt::format("{:>{}}", format_number(value, row_style), width);
    out += '\n';
  };
  for (int k = 0; k < region_count; ++k) {
    row(std::to_string(k + 1), table.regions[k].parameters(), style);
    if (table.std_dev) row("std", (*table.std_dev)[k], std_style);
  }
  return out;
}

}  // namespace fapkit::detail
