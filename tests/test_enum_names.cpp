// fapkit/core/enum_names.hpp: one {value, name} table per enum gives to_string, parse_enum and
// the list of names; the command line's options and the Python module take the same names.
#include <set>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/enum_names.hpp"
#include "fapkit/expressions/fap2_expansion.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/streams/fap_unmasked.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// Every value's name parses back to it, and no two values share a name.
template <class Enum>
void check_round_trip(const std::vector<std::string>& expected) {
  CHECK(enum_name_list<Enum>() == expected);
  std::set<std::string> seen;
  for (const EnumName<Enum>& entry : enum_table<Enum>()) {
    CAPTURE(entry.name);
    CHECK(to_string(entry.value) == entry.name);
    CHECK(parse_enum<Enum>(entry.name) == entry.value);
    CHECK(seen.insert(std::string(entry.name)).second);
  }
  CHECK_FALSE(parse_enum<Enum>("").has_value());
}

}  // namespace

TEST_CASE("each enum's table names every value once, and the names parse back") {
  check_round_trip<UnmaskedPolicy>({"hold", "zero"});
  check_round_trip<ExpressionCombine>({"add", "frame", "expression"});
  check_round_trip<FrameChoice>({"index", "apex", "plateau"});
  check_round_trip<PupilSource>({"aligned", "own", "neutral"});
  check_round_trip<PointWeights>({"per_region", "per_point"});
  check_round_trip<FdtFormat>({"xml", "csv", "table"});
  check_round_trip<FittedPoints>({"fap", "dense"});
  check_round_trip<FdtSequenceFormat>({"csv", "npy"});
  check_round_trip<FapOutputDialect>({"mpeg4", "greta"});
  check_round_trip<LandmarkFormat>(
      {"pts", "xy", "fp-csv", "fp-sequence", "openface", "mediapipe-text", "mediapipe-json", "detected"});
}

TEST_CASE("names match exactly, and a wrong one is refused with the choices") {
  CHECK_FALSE(parse_enum<UnmaskedPolicy>("Hold").has_value());
  CHECK_FALSE(parse_enum<UnmaskedPolicy>("hold ").has_value());
  CHECK(enum_choices_text<UnmaskedPolicy>() == "\"hold\" or \"zero\"");
  CHECK(enum_choices_text<ExpressionCombine>() == "\"add\", \"frame\" or \"expression\"");
  try {
    parse_enum_or_throw<ExpressionCombine>("sum", "combine");
    FAIL("no InvalidArgument");
  } catch (const InvalidArgument& error) {
    CHECK(error.message() == "combine must be \"add\", \"frame\" or \"expression\", not \"sum\"");
  }
  CHECK(to_string(static_cast<UnmaskedPolicy>(7)) == "?");
}

TEST_CASE("fapkit options take the table's names, show them and their default, and refuse others") {
  const std::string stream = (test_data() / "wave.fap").string();
  const std::string table = (source_dir() / "samples" / "smile.fdt").string();

  CommandResult csv = run_fapkit({"fdt", "show", table, "--format", "csv"});
  REQUIRE(csv.exit_code == 0);
  CHECK(csv.out.starts_with("region,a1,"));
  CommandResult wrong = run_fapkit({"fdt", "show", table, "--format", "yaml"});
  CHECK(wrong.exit_code == 2);
  CHECK(wrong.err.find("yaml is not one of {xml,csv,table}") != std::string::npos);

  CommandResult help = run_fapkit({"expand", "--help"});
  REQUIRE(help.exit_code == 0);
  CHECK(help.out.find("{add,frame,expression}") != std::string::npos);
  CHECK(help.out.find("{add,frame,expression}=add") != std::string::npos);  // the default, by name

  TempDir dir;
  const std::string out = (dir / "greta.fap").string();
  CommandResult greta = run_fapkit({"convert", stream, "-o", out, "--dialect", "greta"});
  REQUIRE(greta.exit_code == 0);
  CHECK(run_fapkit({"convert", stream, "-o", out, "--dialect", "xface"}).exit_code == 2);
  CHECK(run_fapkit({"classify", stream, "--unmasked", "zero"}).exit_code == 0);
  CHECK(run_fapkit({"classify", stream, "--unmasked", "keep"}).exit_code == 2);
}
