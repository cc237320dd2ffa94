#include "fap_text.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_validate.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

namespace {

ValidationReport validate_text(const std::string& text) {
  fapkit::test::TempDir dir;
  auto path = (dir / "v.fap").string();
  fapkit::test::write_text(path, text);
  return validate_fap_file(path);
}

const Finding* finding(const ValidationReport& report, const std::string& code) {
  for (const auto& f : report.findings)
    if (f.id() == code) return &f;
  return nullptr;
}

}  // namespace

TEST_CASE("a clean file is valid, also strictly") {
  ValidationReport r = validate_text("2.1 x 25 2\n" + mask_line({3, 48}) + "\n0 10 -3000\n" + mask_line({3}) + "\n1 0\n");
  CHECK(r.valid());
  CHECK(r.valid(true));
  CHECK(r.frames == 2);
  CHECK(summary_line(r).find(": valid, 2 frames, 0 warnings") != std::string::npos);
  const ValidationReport single = validate_text("2.1 x 25 1\n" + mask_line({3}) + "\n0 10\n");
  CHECK(summary_line(single).ends_with(": valid, 1 frame, 0 warnings"));
}

TEST_CASE("rotations beyond +-pi are errors, with the data line") {
  ValidationReport r = validate_text("2.1 x 25 2\n" + mask_line({48}) + "\n0 314159\n" + mask_line({49}) + "\n1 -314160\n");
  CHECK_FALSE(r.valid());
  const Finding* f = finding(r, "E-ROTATION");
  REQUIRE(f);
  CHECK(f->where.line == 5);
  CHECK(f->message.find("head_yaw") != std::string::npos);
}

TEST_CASE("negative unidirectional FAPs and values beyond the coding range are warnings") {
  ValidationReport r = validate_text("2.1 x 25 3\n" + mask_line({3}) + "\n0 -5\n" + mask_line({3}) + "\n1 -6\n" +
                                     mask_line({4}) + "\n2 100000\n");
  CHECK(r.valid());
  CHECK_FALSE(r.valid(true));
  const Finding* f = finding(r, "W-UNIDIRECTIONAL");
  REQUIRE(f);
  CHECK(f->occurrences == 2);
  CHECK(f->where.line == 3);
  CHECK(finding(r, "W-RANGE"));
}

TEST_CASE("frame numbers must increase") {
  ValidationReport r = validate_text(mask_line({3}) + "\n5 1\n" + mask_line({3}) + "\n5 2\n");
  const Finding* f = finding(r, "E-FRAME-ORDER");
  REQUIRE(f);
  CHECK(f->where.line == 4);
  CHECK_FALSE(r.valid());
}

TEST_CASE("FAP 1 / FAP 2 record fields in range") {
  ValidationReport ok = validate_text(mask_line({1, 2}) + "\n0 14 0 63 1 6 63 0 0 1 1\n");
  CHECK(ok.errors() == 0);
  ValidationReport viseme = validate_text(mask_line({1}) + "\n0 15 0 63 1\n");
  CHECK(finding(viseme, "E-VISEME"));
  ValidationReport expression = validate_text(mask_line({2}) + "\n0 1 64 0 0 0 0\n");
  CHECK(finding(expression, "E-EXPRESSION"));
}

TEST_CASE("malformed input becomes one E-PARSE finding, reader quirks warnings") {
  ValidationReport r = validate_text("2.1 x 25 1\r\n" + mask_line({3}) + "\r\n0 1 2\r\n");
  CHECK(finding(r, "W-CRLF"));
  const Finding* f = finding(r, "E-PARSE");
  REQUIRE(f);
  CHECK(f->where.line == 3);
  CHECK(r.errors() == 1);
  CHECK(summary_line(r).find("invalid: ") != std::string::npos);
  CHECK(finding(validate_fap_file("no/such/file.fap"), "E-IO"));
}

TEST_CASE("streams in memory: a header promising more frames is an error") {
  FapStream s = read_fap_text(mask_line({3}) + "\n0 1\n", "m");
  s.header.declared_frames = 4;
  CHECK(finding(validate_fap_stream(s, "m"), "E-FRAME-COUNT"));
  s.header.declared_frames = 0;
  CHECK(finding(validate_fap_stream(s, "m"), "W-FRAME-COUNT"));
}

TEST_CASE("every corpus file is valid (warnings allowed)") {
  FAPKIT_REQUIRE_CORPUS();
  for (const auto& path : fapkit::test::corpus_files(".fap")) {
    ValidationReport r = validate_fap_file(path.string());
    INFO(summary_line(r));
    CHECK(r.valid());
  }
}
