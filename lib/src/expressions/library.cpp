#include "fapkit/expressions/library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "faces/embedded_specs.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/model/expression_name.hpp"

namespace fapkit {

namespace fs = std::filesystem;

ExpressionLibrary::ExpressionLibrary(std::vector<Fdt> tables, std::string origin)
    : tables_(std::move(tables)), origin_(std::move(origin)) {
  if (tables_.empty()) throw InvalidArgument({origin_}, "the expression library holds no table");
  std::sort(tables_.begin(), tables_.end(), [](const Fdt& a, const Fdt& b) { return a.expression < b.expression; });
  for (std::size_t i = 0; i < tables_.size(); ++i) {
    if (tables_[i].expression.empty()) throw InvalidArgument({origin_}, "a table of the library has no expression name");
    if (i > 0 && tables_[i].expression == tables_[i - 1].expression)
      throw InvalidArgument({origin_}, fmt::format("two tables of the library are named \"{}\"", tables_[i].expression));
  }
}

const Fdt* ExpressionLibrary::find(std::string_view name) const {
  for (const Fdt& table : tables_)
    if (table.expression == name) return &table;
  return nullptr;
}

const Fdt& ExpressionLibrary::get(std::string_view name) const {
  if (const Fdt* table = find(name)) return *table;
  throw InvalidArgument({origin_}, fmt::format("no expression \"{}\" in the library (it has {})", name, names()));
}

std::string ExpressionLibrary::names() const {
  std::string text;
  for (const Fdt& table : tables_) text += (text.empty() ? "" : ", ") + table.expression;
  return text;
}

ExpressionLibrary embedded_library(std::string_view folder, std::string origin) {
  std::vector<Fdt> tables;
  for (std::string_view name : detail::embedded_spec_names(folder))
    tables.push_back(parse_fdt(detail::embedded_spec(name), "specs/" + std::string(name)));
  return ExpressionLibrary(std::move(tables), std::move(origin));
}

const ExpressionLibrary& builtin_expression_library() {
  static const ExpressionLibrary library = embedded_library("expressions/", "the built-in expression library");
  return library;
}

ExpressionLibrary load_expression_library(const std::string& folder) {
  std::error_code error;
  fs::directory_iterator entries(folder, error);
  if (error) throw IoError({folder}, fmt::format("cannot read the library folder: {}", error.message()));
  std::vector<fs::path> paths;
  for (const fs::directory_entry& entry : entries)
    if (entry.path().extension() == ".fdt" && entry.is_regular_file()) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  std::vector<Fdt> tables;
  for (const fs::path& path : paths) {
    Fdt table = read_fdt(path.string());
    if (table.expression.empty()) table.expression = expression_from_file(path.string());
    tables.push_back(std::move(table));
  }
  if (tables.empty()) throw InvalidArgument({folder}, "the library folder holds no .fdt file");
  return ExpressionLibrary(std::move(tables), folder);
}

ExpressionLibrary expression_library(const std::string& folder) {
  return folder.empty() ? builtin_expression_library() : load_expression_library(folder);
}

}  // namespace fapkit
