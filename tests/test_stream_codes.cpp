// The table of warning and error codes (stream_codes.hpp) is the one source of their words:
// the reader, validate and docs/stream-codes.md agree with it.
#include <fmt/format.h>

#include <set>
#include <sstream>

#include "fap_text.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_validate.hpp"
#include "fapkit/streams/stream_codes.hpp"
#include "support.hpp"

using namespace fapkit;
using fapkit::test::mask_line;

namespace {

const char* severity_word(Severity severity) { return severity == Severity::error ? "error" : "warning"; }
const char* stage_word(StreamStage stage) {
  switch (stage) {
    case StreamStage::reader: return "reader";
    case StreamStage::checks: return "checks";
    case StreamStage::writer: return "writer";
    case StreamStage::compare: return "compare";
  }
  return "";
}

// The row docs/stream-codes.md holds for a code.
std::string doc_row(const StreamCodeInfo& code) {
  std::string flag = code.flag ? fmt::format("`{}`", code.flag_name) : "-";
  return fmt::format("| `{}` | {} | {} | {} | {} |", code.id, severity_word(code.severity), stage_word(code.stage),
                     code.meaning, flag);
}

}  // namespace

TEST_CASE("every code once, with a unique id of the right prefix, found back by its id") {
  std::set<std::string_view> ids;
  for (const StreamCodeInfo& code : stream_codes()) {
    INFO(std::string(code.id));
    CHECK(ids.insert(code.id).second);
    CHECK(code.id.starts_with(code.severity == Severity::error ? "E-" : "W-"));
    CHECK(find_stream_code(code.id) == code.code);
    CHECK(&code_info(code.code) == &code);
    CHECK_FALSE(code.meaning.empty());
    CHECK(code.meaning.find('\n') == std::string_view::npos);
    // Only the reader's quirks set a dialect flag, and each its own.
    if (code.flag) CHECK(code.stage == StreamStage::reader);
  }
  CHECK(ids.size() == stream_code_count);
  CHECK_FALSE(find_stream_code("W-NOTHING"));
}

TEST_CASE("each reader warning sets its dialect flag and says the table's meaning") {
  // One file with many quirks; every warning the reader gives sets the flag the table names.
  const std::string text = "2.0 x y 30 1 \r\n\r\n# note\r\n" + mask_line({1, 3, 69}, 69) + "\r\n1\t5 12.5 3 \r\n" +
                           mask_line({3}, 69) + "\r\n2 1";
  std::vector<Warning> warnings;
  ReadOptions options;
  options.warnings = [&](const Warning& w) { warnings.push_back(w); };
  FapStream stream = read_fap_text(text, "q.fap", options);
  REQUIRE(warnings.size() >= 10);
  for (const Warning& w : warnings) {
    INFO(w.code);
    auto code = find_stream_code(w.code);
    REQUIRE(code);
    const StreamCodeInfo& info = code_info(*code);
    CHECK(info.stage == StreamStage::reader);
    CHECK(w.message.starts_with(info.meaning));
    REQUIRE(info.flag);
    CHECK(stream.dialect.*info.flag);
  }
  // And no flag is set without its warning.
  std::set<std::string> given;
  for (const Warning& w : warnings) given.insert(w.code);
  for (const StreamCodeInfo& code : stream_codes())
    if (code.flag && stream.dialect.*code.flag) CHECK_MESSAGE(given.count(std::string(code.id)), code.id);
  // `fapkit info` lists the quirks in the table's words.
  auto listed = quirks(stream.dialect);
  CHECK(std::find(listed.begin(), listed.end(), std::string(code_info(StreamCode::crlf).meaning)) != listed.end());
}

TEST_CASE("validate reports the table's codes and meanings") {
  FapStream stream;
  stream.frames.emplace_back().set(48, 400000);
  ValidationReport report = validate_fap_stream(stream, "r.fap");
  REQUIRE(report.findings.size() == 1);
  CHECK(report.findings[0].code == StreamCode::rotation);
  CHECK(report.findings[0].id() == "E-ROTATION");
  CHECK(report.findings[0].severity() == Severity::error);
  CHECK(report.findings[0].message.starts_with(code_info(StreamCode::rotation).meaning));
}

TEST_CASE("docs/stream-codes.md lists exactly the table, in its order") {
  std::istringstream doc(fapkit::test::read_text(fapkit::test::source_dir() / "docs/stream-codes.md"));
  std::vector<std::string> rows;
  for (std::string line; std::getline(doc, line);)
    if (line.starts_with("| `")) rows.push_back(line);
  const auto codes = stream_codes();
  CHECK(rows.size() == codes.size());
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const std::string expected = doc_row(codes[i]);
    CHECK_MESSAGE((i < rows.size() && rows[i] == expected), "expected row: " << expected);
  }
}

TEST_CASE("the reader refuses what validate calls an error, with the code and the data line") {
  try {
    read_fap_text("2.1 x 25 2\n" + mask_line({3}) + "\n4 1\n" + mask_line({3}) + "\n3 1\n", "order.fap");
    FAIL("no StreamError");
  } catch (const StreamError& error) {
    CHECK(error.code() == StreamCode::frame_order);
    CHECK(error.where().line == 5);
    CHECK(std::string(error.what()) == "order.fap:5: frame numbers do not increase: frame 3 after frame 4");
  }
  // validate reads the same stream through and reports it under the code.
  fapkit::test::TempDir dir;
  fapkit::test::write_text(dir / "order.fap", "2.1 x 25 2\n" + mask_line({3}) + "\n4 1\n" + mask_line({3}) + "\n3 1\n");
  ValidationReport report = validate_fap_file((dir / "order.fap").string());
  REQUIRE(report.findings.size() == 1);
  CHECK(report.findings[0].code == StreamCode::frame_order);
  CHECK(report.frames == 2);
}
