// CSV fields (fapkit/core/csv_field.hpp): quoted where RFC 4180 needs it, inner quotes doubled.
#include "fapkit/core/csv_field.hpp"

#include "support.hpp"

using fapkit::csv_field;

TEST_CASE("a plain field is written as it is; a comma, quote or line break quotes it, doubling inner quotes") {
  CHECK(csv_field("joy.fap") == "joy.fap");
  CHECK(csv_field("") == "");
  CHECK(csv_field("a,b.fap") == "\"a,b.fap\"");
  CHECK(csv_field("say \"hi\".fap") == "\"say \"\"hi\"\".fap\"");
  CHECK(csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(csv_field("\"") == "\"\"\"\"");
}
