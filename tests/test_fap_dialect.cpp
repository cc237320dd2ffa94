// fapkit/streams/fap_dialect.hpp: the dialect and quirks of a file in words, as `fapkit info`
// prints them.
#include <algorithm>

#include "fap_text.hpp"
#include "fapkit/streams/fap_dialect.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/stream_codes.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

namespace {

bool lists(const std::vector<std::string>& phrases, std::string_view phrase) {
  return std::find(phrases.begin(), phrases.end(), phrase) != phrases.end();
}

}  // namespace

TEST_CASE("a canonical stream: MPEG-4 with 68-entry masks, no quirk, FAP 1 and 2 not set") {
  const FapStream s = read_fap_text("2.1 smile 25 1\n" + mask_line({3}) + "\n0 5\n", "s.fap");
  CHECK(dialect_name(s.dialect) == "MPEG-4 (68-entry masks)");
  CHECK(quirks(s.dialect).empty());
  CHECK(high_level_forms(s.dialect) == "not set");
}

TEST_CASE("Greta's headerless 69-entry masks: named so, each quirk listed in the stream codes' words") {
  const FapStream s = read_fap_text(mask_line({3}, 69) + "\r\n0 5\r\n", "g.fap");
  REQUIRE(s.dialect.mask69);
  REQUIRE(s.dialect.no_header);
  const std::string name = dialect_name(s.dialect);
  CHECK(name.find("Greta") != std::string::npos);
  CHECK(name.find("69-entry") != std::string::npos);
  CHECK(name.find("headerless") != std::string::npos);
  const std::vector<std::string> listed = quirks(s.dialect);
  for (StreamCode code : {StreamCode::crlf, StreamCode::no_header, StreamCode::mask69})
    CHECK_MESSAGE(lists(listed, code_info(code).meaning), code_info(code).id);
}

TEST_CASE("FAP 1 and FAP 2 forms: records and single values named as written") {
  const FapStream records = read_fap_text(mask_line({1, 2}) + "\n0 3 7 40 1 1 63 4 20 0 1\n", "r.fap");
  CHECK(high_level_forms(records.dialect) == "FAP 1 as viseme records, FAP 2 as expression records");
  FapDialect single;
  single.viseme_single = true;
  CHECK(high_level_forms(single).find("FAP 1 as single values") != std::string::npos);
}
