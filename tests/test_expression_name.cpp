// expression_name.hpp: a table made from a file is named after the file's stem, nothing for
// standard input.
#include "fapkit/model/expression_name.hpp"
#include "support.hpp"

using namespace fapkit;

TEST_CASE("an expression is named after its file's stem, a folder after itself, standard input gives none") {
  CHECK(expression_from_file("joy.fap") == "joy");
  CHECK(expression_from_file("tables/smile.fdt") == "smile");
  CHECK(expression_from_file("a.b/surprise.table.csv") == "surprise.table");
  CHECK(expression_from_file("joy/") == "joy");
  CHECK(expression_from_file("-").empty());
  CHECK(expression_from_file("").empty());
}
