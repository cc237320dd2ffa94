#pragma once
// A library of expression tables: one Facial Deformation Table per expression name. The
// built-in library is specs/expressions/*.fdt (the six basic expressions and contempt, built by
// scripts/build-expressions; docs/expressions.md says from what); a user's own library is a
// folder of .fdt files.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/model/fdt.hpp"

namespace fapkit {

// FAP 2's expression_select numbering (MPEG-4): 0 neutral, then the six basic expressions.
inline constexpr std::array<std::string_view, 7> mpeg4_expressions{"neutral", "joy",  "sadness", "anger",
                                                                   "fear",    "disgust", "surprise"};

class ExpressionLibrary {
 public:
  // Each table's name is its expression; throws InvalidArgument for an empty name, a name
  // given twice or no table at all, located at `origin` (the folder).
  ExpressionLibrary(std::vector<Fdt> tables, std::string origin);

  // In name order.
  const std::vector<Fdt>& tables() const { return tables_; }
  const std::string& origin() const { return origin_; }
  const Fdt* find(std::string_view name) const;
  // Throws InvalidArgument naming the tables the library has.
  const Fdt& get(std::string_view name) const;
  // The names, comma separated, for messages.
  std::string names() const;

 private:
  std::vector<Fdt> tables_;
  std::string origin_;
};

// specs/expressions/*.fdt, embedded in the library; parsed once.
const ExpressionLibrary& builtin_expression_library();
// Every table embedded under specs/<folder> ("expressions/", "aus/"), in path order: the built-in
// expression and action-unit libraries.
ExpressionLibrary embedded_library(std::string_view folder, std::string origin);
// Every *.fdt file directly in `folder` (sorted; other files are ignored). A table without an
// expression name takes its file's stem. Throws IoError for a folder that cannot be read,
// ParseError for a bad table, InvalidArgument as the constructor.
ExpressionLibrary load_expression_library(const std::string& folder);
// The built-in library for an empty folder name, else load_expression_library(folder).
ExpressionLibrary expression_library(const std::string& folder);

}  // namespace fapkit
