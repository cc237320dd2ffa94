#include "fapkit/model/fdt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "model/fdt_formats.hpp"
#include "core/text_input.hpp"
#include "core/file_kind_registry.hpp"
#include "fapkit/core/file_kind.hpp"

namespace fapkit {

namespace detail {

void FdtBuilder::add(int number, const FdtParameters& parameters, const std::optional<FdtParameters>& std_dev,
                     const SourceLocation& where) {
  if (number < 1 || number > region_count)
    throw ParseError(where, fmt::format("region number {} is outside 1..{}", number, region_count));
  auto& seen = seen_[number - 1];
  if (seen) throw ParseError(where, fmt::format("region {} is given twice (first at {})", number, to_string(seen->where)));
  seen = Seen{where, std_dev.has_value()};
  table_.regions[number - 1] = QuadraticMap::from_parameters(parameters);
  if (std_dev) std_dev_[number - 1] = *std_dev;
}

Fdt FdtBuilder::finish(std::string expression, std::optional<int> subjects, const SourceLocation& end) {
  const auto found = std::count_if(seen_.begin(), seen_.end(), [](const auto& s) { return s.has_value(); });
  for (int k = 0; k < region_count; ++k)
    if (!seen_[k])
      throw ParseError(end, fmt::format("{} regions expected, found {}: region {} is missing", region_count, found,
                                        k + 1));
  const auto with_std = std::find_if(seen_.begin(), seen_.end(), [](const auto& s) { return s->has_std; });
  if (with_std != seen_.end()) {
    for (const auto& s : seen_)
      if (!s->has_std)
        throw ParseError(s->where, fmt::format("this region has no std while region {} has one",
                                               with_std - seen_.begin() + 1));
    table_.std_dev = std_dev_;
  }
  if (subjects && *subjects < 1) throw ParseError(end, fmt::format("subject count {} is below 1", *subjects));
  table_.expression = std::move(expression);
  table_.subjects = subjects;
  return table_;
}

NumberStyle lossless_style(std::span<const double> values) {
  // Three decimals at least, the paper's own layout; more only when a value needs them.
  for (int decimals = 3; decimals <= max_fdt_decimals; ++decimals) {
    const bool exact = std::all_of(values.begin(), values.end(), [&](double v) {
      return parse_double(format_number(v, {decimals})) == v;
    });
    if (exact) return {decimals};
  }
  return {};
}

std::string format_number(double value, NumberStyle style) {
  if (value == 0) value = 0;  // no "-0.000"
  return style.decimals ? fmt::format("{:.{}f}", value, *style.decimals) : fmt::format("{}", value);
}

std::array<double, region_count * quadratic_parameter_count> all_parameters(const Fdt& table) {
  std::array<double, region_count * quadratic_parameter_count> values;
  for (int k = 0; k < region_count; ++k) {
    const auto p = table.regions[k].parameters();
    std::copy(p.begin(), p.end(), values.begin() + k * quadratic_parameter_count);
  }
  return values;
}

std::array<double, region_count * quadratic_parameter_count> all_std(const Fdt& table) {
  std::array<double, region_count * quadratic_parameter_count> values{};
  if (table.std_dev)
    for (int k = 0; k < region_count; ++k)
      std::copy((*table.std_dev)[k].begin(), (*table.std_dev)[k].end(), values.begin() + k * quadratic_parameter_count);
  return values;
}

std::optional<int> parameter_index(std::string_view name) {
  const auto found = std::find(quadratic_parameter_names.begin(), quadratic_parameter_names.end(), name);
  if (found == quadratic_parameter_names.end()) return std::nullopt;
  return static_cast<int>(found - quadratic_parameter_names.begin());
}

}  // namespace detail

namespace {

void require_region_number(int number) {
  if (number < 1 || number > region_count)
    throw InvalidArgument({}, fmt::format("region number {} is outside 1..{}", number, region_count));
}

// The format the content shows (an FDT of another format, or another kind of file, is
// refused); where the content says nothing, the extension's, else the text table, whose
// reader then says what it expected.
FdtFormat format_of(std::string_view text, const std::string& source_name) {
  const FileKind& kind = detect_file_kind(text, source_name);
  require_family(kind, FileFamily::fdt, source_name);
  if (kind.family == FileFamily::fdt) return FdtFormat(kind.format);
  return fdt_format_for_path(source_name).value_or(FdtFormat::table);
}

constexpr std::string_view xml_extensions[] = {".fdt", ".xml"};
constexpr std::string_view csv_extensions[] = {".csv"};
constexpr std::string_view table_extensions[] = {".txt"};
constexpr FileKind fdt_xml_kind{"fdt_xml", FileFamily::fdt, int(FdtFormat::xml), "an FDT (XML)", xml_extensions};
constexpr FileKind fdt_csv_kind{"fdt_csv", FileFamily::fdt, int(FdtFormat::csv), "an FDT (CSV)", csv_extensions};
constexpr FileKind fdt_table_kind{"fdt_table", FileFamily::fdt, int(FdtFormat::table), "an FDT (text table)",
                                  table_extensions};

}  // namespace

const QuadraticMap& Fdt::region(int number) const {
  require_region_number(number);
  return regions[number - 1];
}

QuadraticMap& Fdt::region(int number) {
  require_region_number(number);
  return regions[number - 1];
}

bool has_reference(const Fdt& table) {
  for (const RegionReference& region : table.reference)
    if (!region.empty()) return true;
  return false;
}

bool has_provenance(const Fdt& table) {
  return table.points || !table.sources.empty() || !table.licence.empty() || !table.note.empty();
}

std::optional<FdtFormat> fdt_format_for_path(std::string_view path) {
  if (const FileKind* kind = file_kind_for_extension(path, FileFamily::fdt)) return FdtFormat(kind->format);
  return std::nullopt;
}

namespace detail {

extern "C" void fapkit_register_model_file_kinds(FileKindRegistry& registry) {
  registry.add(fdt_xml_kind, [](const FileHead& head) { return xml_root_is(head, "fdt"); });
  registry.add(fdt_csv_kind, [](const FileHead& head) { return first_line_starts_with(head, {"region,"}); });
  registry.add(fdt_table_kind, [](const FileHead& head) { return first_line_starts_with(head, {"expression:", "subjects:"}); });
}

}  // namespace detail

Fdt parse_fdt(std::string_view text, const std::string& source_name, std::optional<FdtFormat> format) {
  switch (format ? *format : format_of(text, source_name)) {
    case FdtFormat::xml: return detail::parse_fdt_xml(text, source_name);
    case FdtFormat::csv: return detail::parse_fdt_csv(text, source_name);
    case FdtFormat::table: return detail::parse_fdt_table(text, source_name);
  }
  throw InvalidArgument({source_name}, "unknown FDT format");
}

Fdt read_fdt(const std::string& path) {
  const std::string text = read_file(path);
  return parse_fdt(text, path);
}

std::string format_fdt(const Fdt& table, FdtFormat format) {
  switch (format) {
    case FdtFormat::xml: return detail::format_fdt_xml(table);
    case FdtFormat::csv: return detail::format_fdt_csv(table);
    case FdtFormat::table: return detail::format_fdt_table(table);
  }
  throw InvalidArgument({}, "unknown FDT format");
}

std::string format_fdt(const Fdt& table, FdtFormat format, int decimals) {
  if (decimals < 0 || decimals > max_fdt_decimals)
    throw InvalidArgument({}, fmt::format("decimals must be 0..{}, not {}", max_fdt_decimals, decimals));
  const double scale = std::pow(10.0, decimals);
  auto rounded = [scale](double value) { return std::round(value * scale) / scale + 0.0; };
  Fdt shown = table;
  for (auto& map : shown.regions) {
    for (double& value : map.a) value = rounded(value);
    for (double& value : map.b) value = rounded(value);
  }
  if (shown.std_dev)
    for (auto& row : *shown.std_dev)
      for (double& value : row) value = rounded(value);
  return format_fdt(shown, format);
}

void check_fdt_output_path(const std::string& path, std::optional<FdtFormat> format) {
  const std::optional<FdtFormat> named = fdt_format_for_path(path);
  const std::string extension = std::filesystem::path(path).extension().string();
  if (!named) check_output_path(path, {".fdt", ".xml", ".csv", ".txt"}, "a table (XML, CSV or the text table)");
  if (format && named && *format != *named)
    throw InvalidArgument({path}, fmt::format("a table written as {} would be named {}, which is read as {}",
                                              to_string(*format), extension, to_string(*named)));
  check_output_folder(path);
}

void write_fdt(const Fdt& table, const std::string& path, std::optional<FdtFormat> format) {
  check_fdt_output_path(path, format);
  const FdtFormat chosen = format.value_or(fdt_format_for_path(path).value_or(FdtFormat::xml));
  write_file_atomic(path, format_fdt(table, chosen));
}

Fdt mean_fdt(const std::vector<Fdt>& tables) {
  if (tables.empty()) throw InvalidArgument({}, "the mean of no tables");
  for (const Fdt& table : tables)
    if (table.expression != tables.front().expression)
      throw InvalidArgument({}, fmt::format("tables of different expressions: \"{}\" and \"{}\"",
                                            tables.front().expression, table.expression));
  const auto weight = [](const Fdt& table) {
    if (table.subjects && *table.subjects < 1)
      throw InvalidArgument({}, fmt::format("a table of \"{}\" averages {} subjects", table.expression, *table.subjects));
    return static_cast<double>(table.subjects.value_or(1));
  };
  double n = 0;
  for (const Fdt& table : tables) n += weight(table);
  Fdt mean;
  mean.expression = tables.front().expression;
  mean.subjects = static_cast<int>(n);
  std::array<FdtParameters, region_count> spread{};
  for (int k = 0; k < region_count; ++k) {
    FdtParameters sum{};
    for (const Fdt& table : tables) {
      const auto p = table.regions[k].parameters();
      for (int j = 0; j < quadratic_parameter_count; ++j) sum[j] += weight(table) * p[j];
    }
    for (double& s : sum) s /= n;
    // Sum of squares about the mean of all N subjects: within each table, (n_i - 1) s_i^2;
    // between them, n_i (mean_i - mean)^2.
    FdtParameters squares{};
    for (const Fdt& table : tables) {
      const auto p = table.regions[k].parameters();
      const double w = weight(table);
      for (int j = 0; j < quadratic_parameter_count; ++j) {
        const double within = table.std_dev ? (*table.std_dev)[k][j] : 0.0;
        squares[j] += (w - 1) * within * within + w * (p[j] - sum[j]) * (p[j] - sum[j]);
      }
    }
    mean.regions[k] = QuadraticMap::from_parameters(sum);
    for (int j = 0; j < quadratic_parameter_count; ++j) spread[k][j] = n > 1 ? std::sqrt(squares[j] / (n - 1)) : 0.0;
  }
  if (n > 1) mean.std_dev = spread;
  bool same_points = true;
  for (const Fdt& table : tables) same_points = same_points && table.points == tables.front().points;
  if (same_points) mean.points = tables.front().points;
  for (int k = 0; k < region_count; ++k) {
    const RegionReference& first = tables.front().reference[k];
    bool same = true;
    for (const Fdt& table : tables) {
      const RegionReference& other = table.reference[k];
      same = same && other.size() == first.size();
      for (std::size_t i = 0; same && i < first.size(); ++i) same = other[i].name == first[i].name;
    }
    if (!same) continue;
    RegionReference average = first;
    for (std::size_t i = 0; i < average.size(); ++i) {
      Vec2 sum;
      for (const Fdt& table : tables) sum = sum + weight(table) * table.reference[k][i].position;
      average[i].position = (1 / n) * sum;
    }
    mean.reference[k] = std::move(average);
  }
  return mean;
}

}  // namespace fapkit
