#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fdt.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// Table I of the paper, as printed: region, a1..a6, b1..b6.
const std::array<std::string, region_count> table_i{
    "1 -0.003 0.009 -0.002 0.991 0.007 0.000 -0.007 0.015 0.011 -0.018 0.987 0.000",
    "2 -0.002 0.000 -0.007 1.005 0.015 0.000 0.005 0.005 0.004 -0.021 0.998 0.000",
    "3 -0.016 -0.119 0.093 1.070 -0.045 -0.001 0.009 -0.037 0.073 -0.009 0.951 0.001",
    "4 -0.009 -0.019 -0.104 0.977 -0.024 0.000 -0.009 0.086 0.101 -0.015 0.994 0.001",
    "5 0.001 -0.005 0.104 1.001 0.026 -0.001 -0.012 -0.126 0.089 0.021 1.037 0.001",
    "6 0.040 -0.041 -0.026 1.054 -0.012 0.000 -0.078 0.022 0.003 -0.194 1.012 0.000",
    "7 -0.050 -0.088 -0.031 1.035 -0.048 0.000 -0.082 -0.030 -0.015 0.197 0.992 0.000",
    "8 0.064 -0.035 -0.022 0.978 -0.023 -0.001 0.132 -0.021 0.057 -0.022 1.072 0.004",
    "9 -0.024 -0.207 0.010 0.803 0.008 0.000 0.247 -0.059 0.010 -0.088 1.048 0.000",
    "10 0.157 -0.007 0.022 1.387 -0.012 0.000 -0.113 -0.028 -0.020 -0.286 0.931 0.000",
    "11 -0.107 -0.008 -0.048 1.222 -0.112 0.000 -0.132 0.022 -0.028 0.314 0.911 0.000",
    "12 0.013 0.050 -0.006 1.308 -0.012 0.000 0.107 0.018 0.007 0.047 0.961 0.000",
    "13 0.021 0.065 0.005 1.326 0.015 0.000 0.306 0.057 -0.023 0.133 0.972 0.000",
    "14 0.318 0.061 0.003 1.609 -0.014 0.000 -0.173 -0.322 0.073 -1.521 1.315 0.000",
    "15 -0.321 0.066 0.003 1.673 0.042 0.000 -0.218 0.146 0.038 1.052 1.222 0.000",
    "16 0.044 0.153 0.005 1.632 0.015 0.000 0.003 0.036 0.023 0.042 1.110 0.000",
};

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

std::string smile_path() { return (source_dir() / "samples" / "smile.fdt").string(); }
std::string smile_text() { return read_text(smile_path()); }

// A table with full-precision values, for lossless round trips.
Fdt random_table(unsigned seed, bool with_std) {
  std::mt19937 random(seed);
  std::normal_distribution<double> value(0, 0.3);
  Fdt table;
  table.expression = "fear & <surprise>";
  table.subjects = 7;
  for (auto& region : table.regions) {
    auto p = region.parameters();
    for (double& x : p) x += value(random);
    region = QuadraticMap::from_parameters(p);
  }
  if (with_std) {
    table.std_dev.emplace();
    for (auto& row : *table.std_dev)
      for (double& x : row) x = std::abs(value(random));
  }
  return table;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, "test input lacks: ", from);
  return text.replace(at, from.size(), to);
}

std::string drop_line_containing(const std::string& text, const std::string& needle) {
  std::string out;
  for (const auto& line : lines_of(text))
    if (line.find(needle) == std::string::npos) out += line + "\n";
  return out;
}

double distance(const QuadraticMap& p, const QuadraticMap& q) {
  const auto a = p.parameters(), b = q.parameters();
  double sum = 0;
  for (int k = 0; k < quadratic_parameter_count; ++k) sum += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(sum);
}

}  // namespace

TEST_CASE("samples/smile.fdt is Table I of the paper") {
  const Fdt smile = read_fdt(smile_path());
  CHECK(smile.expression == "smile");
  CHECK(smile.subjects == 12);
  CHECK_FALSE(smile.std_dev.has_value());
  for (int k = 1; k <= region_count; ++k) {
    const auto printed = words(table_i[k - 1]);
    REQUIRE(printed.size() == 13);
    CHECK(printed[0] == std::to_string(k));
    const auto p = smile.region(k).parameters();
    for (int j = 0; j < quadratic_parameter_count; ++j) {
      INFO("region ", k, " ", quadratic_parameter_names[j]);
      CHECK(p[j] == std::stod(printed[1 + j]));
    }
  }
  CHECK(smile.region(14).a[0] == 0.318);
  CHECK(smile.region(14).b[3] == -1.521);
  CHECK_THROWS_AS(smile.region(0), InvalidArgument);
  CHECK_THROWS_AS(smile.region(17), InvalidArgument);
}

TEST_CASE("fapkit fdt show samples/smile.fdt --format csv prints Table I: 16 rows, 192 numbers") {
  const auto result = run_fapkit({"fdt", "show", smile_path(), "--format", "csv"});
  REQUIRE(result.exit_code == 0);
  CHECK(result.err.empty());
  const auto lines = lines_of(result.out);
  REQUIRE(lines.size() == 17);
  CHECK(lines[0] == "region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6");
  CHECK(lines[1] == "1,-0.003,0.009,-0.002,0.991,0.007,0.000,-0.007,0.015,0.011,-0.018,0.987,0.000");
  CHECK(lines[3] == "3,-0.016,-0.119,0.093,1.070,-0.045,-0.001,0.009,-0.037,0.073,-0.009,0.951,0.001");
  CHECK(lines[14] == "14,0.318,0.061,0.003,1.609,-0.014,0.000,-0.173,-0.322,0.073,-1.521,1.315,0.000");
  CHECK(lines[16] == "16,0.044,0.153,0.005,1.632,0.015,0.000,0.003,0.036,0.023,0.042,1.110,0.000");
  int numbers = 0;
  for (int k = 1; k <= region_count; ++k) {
    const auto printed = words(table_i[k - 1]);
    CHECK(lines[k] == fmt::format("{}", fmt::join(printed, ",")));
    numbers += static_cast<int>(printed.size()) - 1;
  }
  CHECK(numbers == 192);
}

TEST_CASE("fdt show prints the text table and XML") {
  const auto table = run_fapkit({"fdt", "show", smile_path()});
  REQUIRE(table.exit_code == 0);
  const auto lines = lines_of(table.out);
  REQUIRE(lines.size() == 20);
  CHECK(lines[0] == "expression: smile");
  CHECK(lines[1] == "subjects: 12");
  CHECK(words(lines[3]) == words("region a1 a2 a3 a4 a5 a6 b1 b2 b3 b4 b5 b6"));
  for (int k = 1; k <= region_count; ++k) CHECK(words(lines[3 + k]) == words(table_i[k - 1]));
  CHECK(lines[4] == "     1  -0.003   0.009  -0.002   0.991   0.007   0.000  -0.007   0.015   0.011  -0.018   0.987   0.000");

  const auto xml = run_fapkit({"fdt", "show", smile_path(), "--format", "xml"});
  REQUIRE(xml.exit_code == 0);
  CHECK(parse_fdt(xml.out, "stdout.fdt") == read_fdt(smile_path()));
  CHECK(xml.out.find(R"(<region number="10" a1="0.157" a2="-0.007")") != std::string::npos);
}

TEST_CASE("xml, csv and table round trips keep every value") {
  for (bool with_std : {false, true}) {
    const Fdt table = random_table(with_std ? 2 : 1, with_std);
    CAPTURE(with_std);
    CHECK(parse_fdt(format_fdt(table, FdtFormat::xml), "t.fdt") == table);
    CHECK(parse_fdt(format_fdt(table, FdtFormat::table), "t.txt") == table);
    Fdt from_csv = parse_fdt(format_fdt(table, FdtFormat::csv), "fear.csv");
    CHECK(from_csv.expression == "fear");  // CSV has no metadata: the file's stem
    CHECK_FALSE(from_csv.subjects.has_value());
    from_csv.expression = table.expression;
    from_csv.subjects = table.subjects;
    CHECK(from_csv == table);
  }
  const Fdt smile = read_fdt(smile_path());
  for (FdtFormat format : {FdtFormat::xml, FdtFormat::csv, FdtFormat::table}) {
    CAPTURE(to_string(format));
    // Told from the content when no format is given.
    Fdt back = parse_fdt(format_fdt(smile, format), "smile");
    if (format == FdtFormat::csv) back.subjects = 12;
    CHECK(back == smile);
  }
}

TEST_CASE("provenance (version 2) round-trips through XML, tables without it stay version 1") {
  Fdt table = random_table(2, true);
  CHECK(format_fdt(table, FdtFormat::xml).find(R"(<fdt version="1")") != std::string::npos);
  CHECK_FALSE(has_provenance(table));
  table.points = FittedPoints::fap;
  table.sources = {{.id = "xface/Faps/joy.fap", .kind = "fap-stream", .label = "joy", .subjects = 1,
                    .origin = "bestdpf/xface-new", .licence = "MPL-1.1", .detail = "plateau <median> & more", .distance = 0.4123},
                   {.id = "table-i", .kind = "table", .label = "smile", .subjects = 12, .origin = {}, .licence = {}, .detail = {}, .distance = {}}};
  table.licence = "derived numbers";
  table.note = "built by a test";
  CHECK(has_provenance(table));
  const std::string xml = format_fdt(table, FdtFormat::xml);
  CHECK(xml.find(R"(<fdt version="2" expression="fear &amp; &lt;surprise>" subjects="7" points="fap">)") != std::string::npos);
  CHECK(parse_fdt(xml, "t.fdt") == table);
  // The text table shows provenance as comments and reads back without it.
  const std::string text = format_fdt(table, FdtFormat::table);
  CHECK(text.find("# source: xface/Faps/joy.fap (fap-stream, MPL-1.1) as \"joy\"") != std::string::npos);
  Fdt from_text = parse_fdt(text, "t.txt");
  CHECK_FALSE(has_provenance(from_text));
  from_text.points = table.points, from_text.sources = table.sources, from_text.licence = table.licence,
  from_text.note = table.note;
  CHECK(from_text == table);
  CHECK(to_string(FittedPoints::dense) == "dense");
  CHECK(parse_enum<FittedPoints>("dense") == FittedPoints::dense);
  CHECK_FALSE(parse_enum<FittedPoints>("sparse").has_value());
}

TEST_CASE("the reference neutral (version 3) round-trips through XML, versions 1 and 2 read without one") {
  Fdt table = random_table(2, true);
  table.reference[11] = {{"8.1", {0.0, -1.9}}, {"8.5", {-0.31, -1.97}}, {"ibug68:50", {-0.1, -1.93}}};
  table.reference[0] = {{"4.2", {-0.25, 0.61}}};
  CHECK(has_reference(table));
  const std::string xml = format_fdt(table, FdtFormat::xml);
  CHECK(xml.find(R"(<fdt version="3")") != std::string::npos);
  CHECK(xml.find(R"(<point name="ibug68:50" x="-0.1" y="-1.93" />)") != std::string::npos);
  CHECK(parse_fdt(xml, "t.fdt") == table);
  // CSV and the text table hold maps only.
  CHECK_FALSE(has_reference(parse_fdt(format_fdt(table, FdtFormat::csv), "t.csv")));
  // A version 1 file (Table I) has none: its maps apply as they are.
  CHECK_FALSE(has_reference(read_fdt(smile_path())));
  // The mean keeps a reference where every table names the same points, and averages them.
  Fdt other = table;
  other.reference[11][0].position = {0.2, -2.1};
  other.reference[0].clear();
  const Fdt mean = mean_fdt({table, other});
  CHECK(mean.reference[11][0].position.x == doctest::Approx(0.1));
  CHECK(mean.reference[11][0].position.y == doctest::Approx(-2.0));
  CHECK(mean.reference[0].empty());
}

TEST_CASE("write_fdt and read_fdt go by the extension") {
  const TempDir dir;
  const Fdt table = random_table(3, true);
  for (std::string name : {"t.fdt", "t.xml", "t.csv", "t.txt"}) {
    const std::string path = (dir / name).string();
    write_fdt(table, path);
    const std::string text = read_text(path);
    const auto format = fdt_format_for_path(name);
    REQUIRE(format.has_value());
    CHECK(text == format_fdt(table, *format));
    Fdt back = read_fdt(path);
    if (*format == FdtFormat::csv) back.expression = table.expression, back.subjects = table.subjects;
    CHECK(back == table);
  }
  CHECK(read_text(dir / "t.csv").starts_with("region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6,a1_std,"));
  CHECK_FALSE(fdt_format_for_path("t.json").has_value());
  CHECK(parse_enum<FdtFormat>("table") == FdtFormat::table);
  CHECK_FALSE(parse_enum<FdtFormat>("yaml").has_value());
}

TEST_CASE("the XML reader takes parameters as attributes or child elements") {
  std::string text = replace_once(smile_text(), R"(a4="1.070" a5="-0.045")", R"(a5="-0.045")");
  text = replace_once(text, R"(b6="0.001"/>)", "b6=\"0.001\">\n    <a4> 1.070 </a4>\n  </region>");
  CHECK(parse_fdt(text, "mixed.fdt") == read_fdt(smile_path()));
}

TEST_CASE("mean and sample std of known tables") {
  // Three subjects whose parameters are base, base + 1, base + 2: mean base + 1, std 1.
  std::vector<Fdt> tables(3);
  for (int i = 0; i < 3; ++i) {
    tables[i].expression = "smile";
    for (int k = 0; k < region_count; ++k) {
      FdtParameters p;
      for (int j = 0; j < quadratic_parameter_count; ++j) p[j] = k + 0.25 * j + i;
      tables[i].regions[k] = QuadraticMap::from_parameters(p);
    }
  }
  const Fdt mean = mean_fdt(tables);
  CHECK(mean.expression == "smile");
  CHECK(mean.subjects == 3);
  REQUIRE(mean.std_dev.has_value());
  for (int k = 0; k < region_count; ++k) {
    const auto p = mean.regions[k].parameters();
    for (int j = 0; j < quadratic_parameter_count; ++j) {
      CHECK(p[j] == k + 0.25 * j + 1);
      CHECK((*mean.std_dev)[k][j] == 1.0);
    }
  }
  // Two values x, y: std |x - y| / sqrt(2) (n - 1 = 1). Table I states 12 subjects: one each here.
  Fdt a = read_fdt(smile_path());
  a.subjects.reset();
  Fdt b = a;
  b.region(14).a[0] = 0.418;
  const Fdt two = mean_fdt({a, b});
  CHECK(two.region(14).a[0] == doctest::Approx(0.368));
  CHECK((*two.std_dev)[13][0] == doctest::Approx(0.1 / std::sqrt(2.0)));
  CHECK((*two.std_dev)[0][0] == 0);

  const Fdt one = mean_fdt({a});
  CHECK(one.subjects == 1);
  CHECK_FALSE(one.std_dev.has_value());
  CHECK(one.regions == a.regions);

  CHECK_THROWS_AS(mean_fdt({}), InvalidArgument);
  b.expression = "sad";
  CHECK_THROWS_WITH_AS(mean_fdt({a, b}), doctest::Contains("different expressions"), InvalidArgument);
}

TEST_CASE("mean_fdt weighs each table by its subjects and pools their std, points kept when all agree") {
  // A 3-subject table (every parameter 1, std 0.5) and a 1-subject table (every parameter 5):
  // 4 subjects, mean (3 x 1 + 5) / 4 = 2; sum of squares (3 - 1) 0.25 + 3 (1 - 2)^2 + (5 - 2)^2 = 12.5.
  Fdt three, one;
  three.expression = one.expression = "joy";
  three.subjects = 3;
  three.points = one.points = FittedPoints::fap;
  FdtParameters ones, fives, halves;
  ones.fill(1), fives.fill(5), halves.fill(0.5);
  for (int k = 0; k < region_count; ++k) {
    three.regions[k] = QuadraticMap::from_parameters(ones);
    one.regions[k] = QuadraticMap::from_parameters(fives);
  }
  three.std_dev.emplace();
  three.std_dev->fill(halves);
  const Fdt mean = mean_fdt({three, one});
  CHECK(mean.subjects == 4);
  CHECK(mean.points == FittedPoints::fap);
  REQUIRE(mean.std_dev.has_value());
  for (int k = 0; k < region_count; ++k)
    for (int j = 0; j < quadratic_parameter_count; ++j) {
      CHECK(mean.regions[k].parameters()[j] == doctest::Approx(2));
      CHECK((*mean.std_dev)[k][j] == doctest::Approx(std::sqrt(12.5 / 3)));
    }
  one.points = FittedPoints::dense;
  CHECK_FALSE(mean_fdt({three, one}).points.has_value());
}

TEST_CASE("fapkit fdt mean writes the mean table") {
  const TempDir dir;
  Fdt a = read_fdt(smile_path());
  a.subjects.reset();  // one subject each, not Table I's 12
  Fdt b = a;
  b.region(3).b[5] = 0.003;
  write_fdt(a, (dir / "a.fdt").string());
  write_fdt(b, (dir / "b.csv").string());
  const std::string out = (dir / "mean.fdt").string();
  // b.csv reads as expression "b": mixing it with "smile" is refused.
  const auto mixed = run_fapkit({"fdt", "mean", (dir / "a.fdt").string(), (dir / "b.csv").string(), "-o", out});
  CHECK(mixed.exit_code == 1);
  CHECK(mixed.err.find("fapkit: error: tables of different expressions") != std::string::npos);
  CHECK(mixed.err.find("<input>") == std::string::npos);  // no placeholder where a file name belongs
  CHECK_FALSE(fs::exists(out));

  write_fdt(b, (dir / "b.fdt").string());
  const auto result = run_fapkit({"fdt", "mean", (dir / "a.fdt").string(), (dir / "b.fdt").string(), "-o", out});
  REQUIRE(result.exit_code == 0);
  const Fdt mean = read_fdt(out);
  CHECK(mean.subjects == 2);
  CHECK(mean.region(3).b[5] == doctest::Approx(0.002));
  CHECK((*mean.std_dev)[2][11] == doctest::Approx(0.002 / std::sqrt(2.0)));
  CHECK(mean.region(1) == a.region(1));

  const auto to_stdout = run_fapkit({"fdt", "mean", (dir / "a.fdt").string(), (dir / "b.fdt").string(), "-o", "-"});
  REQUIRE(to_stdout.exit_code == 0);
  CHECK(parse_fdt(to_stdout.out, "stdout") == mean);

  const auto as_csv = run_fapkit({"fdt", "mean", (dir / "a.fdt").string(), (dir / "b.fdt").string(), "-o", "-", "--format", "csv"});
  REQUIRE(as_csv.exit_code == 0);
  CHECK(lines_of(as_csv.out).size() == 17);
  CHECK(lines_of(as_csv.out)[0].ends_with(",b6,a1_std,a2_std,a3_std,a4_std,a5_std,a6_std,b1_std,b2_std,b3_std,b4_std,b5_std,b6_std"));
}

TEST_CASE("bad tables: exit 1, the file and the line or element named, no output file") {
  const std::string xml = smile_text();  // <fdt> on line 5, region k on line 5 + k
  const std::string csv = format_fdt(read_fdt(smile_path()), FdtFormat::csv);  // region k on line k + 1
  const std::string table = format_fdt(read_fdt(smile_path()), FdtFormat::table);  // region k on line k + 4
  struct Case {
    std::string name, text, where, message;
  };
  const std::vector<Case> cases{
      {"missing-region.fdt", drop_line_containing(xml, R"(number="7")"), ":5:1:", "16 regions expected, found 15: region 7 is missing"},
      {"extra-region.fdt", replace_once(xml, "</fdt>", R"(<region number="17" a1="0" a2="0" a3="0" a4="1" a5="0" a6="0" b1="0" b2="0" b3="0" b4="0" b5="1" b6="0"/></fdt>)"),
       ":22:1:", "region number 17 is outside 1..16"},
      {"duplicate.fdt", replace_once(xml, R"(number="8")", R"(number="7")"), ":13:3:", "region 7 is given twice (first at"},
      {"missing-b6.fdt", replace_once(xml, R"( b6="0.004")", ""), ":13:3:", R"(<region number="8">: parameter b6 is missing)"},
      {"not-a-number.fdt", replace_once(xml, R"(a4="1.070")", R"(a4="1.07x")"), ":8:3:", R"(a4="1.07x" is not a number)"},
      {"empty-value.fdt", replace_once(xml, R"(a4="1.070")", R"(a4="")"), ":8:3:", R"(a4="" is not a number)"},
      {"version-4.fdt", replace_once(xml, R"(version="1")", R"(version="4")"), ":5:1:", R"(version "4" is not supported (this build reads versions 1 to 3))"},
      {"v2-point.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="2")"), R"(b6="0.004"/>)", R"(b6="0.004"><point name="8.4" x="0" y="0"/></region>)"), ":13:", "<point> needs version 3 (this file says version 2)"},
      {"point-twice.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="3")"), R"(b6="0.004"/>)", R"(b6="0.004"><point name="8.4" x="0" y="0"/><point name="8.4" x="1" y="0"/></region>)"), ":13:", R"(point "8.4" is given twice in one region)"},
      {"point-no-y.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="3")"), R"(b6="0.004"/>)", R"(b6="0.004"><point name="8.4" x="0"/></region>)"), ":13:", "y"},
      {"v1-points.fdt", replace_once(xml, R"(subjects="12")", R"(subjects="12" points="fap")"), ":5:1:", "the attribute points needs version 2"},
      {"v1-source.fdt", replace_once(xml, "</fdt>", R"(<source id="a"/></fdt>)"), ":22:", "<source> needs version 2"},
      {"bad-points.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="2")"), R"(subjects="12")", R"(subjects="12" points="some")"), ":5:1:", R"(points "some" is neither "fap" nor "dense")"},
      {"source-twice.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="2")"), "</fdt>", R"(<source id="a"/><source id="a"/></fdt>)"), ":22:", R"(source "a" is listed twice)"},
      {"source-no-id.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="2")"), "</fdt>", R"(<source kind="x"/></fdt>)"), ":22:", "a <source> needs a non-empty id"},
      {"note-element.fdt", replace_once(replace_once(xml, R"(version="1")", R"(version="2")"), "</fdt>", R"(<note>a <b/></note></fdt>)"), ":22:", "<note> holds text only"},
      {"no-version.fdt", replace_once(xml, R"( version="1")", ""), ":5:1:", "attribute version is missing"},
      {"malformed.fdt", replace_once(xml, "</fdt>", ""), ":22:", "malformed XML"},
      {"unknown-attribute.fdt", replace_once(xml, R"(a6="0.000" b1="0.005")", R"(a6="0.000" c1="1" b1="0.005")"), ":7:3:", R"(unknown attribute "c1")"},
      {"wrong-root.fdt", replace_once(replace_once(xml, "<fdt ", "<fdx "), "</fdt>", "</fdx>"), ":5:1:", "the root element must be <fdt>"},
      {"partial-std.fdt", replace_once(xml, R"(b6="0.001"/>)", "b6=\"0.001\"><std a1=\"0\" a2=\"0\" a3=\"0\" a4=\"0\" a5=\"0\" a6=\"0\" b1=\"0\" b2=\"0\" b3=\"0\" b4=\"0\" b5=\"0\" b6=\"0\"/></region>"),
       ":6:3:", "this region has no std while region 3 has one"},
      {"no-header.csv", csv.substr(csv.find('\n') + 1), ":1:", "the first line must be the header \"region,a1,a2,a3,a4,a5,a6,b1,b2,b3,b4,b5,b6\""},
      {"bad-header.csv", replace_once(csv, "a3,a4", "a3,a5"), ":1:17:", R"(header column 5 is "a5", expected "a4")"},
      {"not-a-number.csv", replace_once(csv, "\n5,0.001,", "\n5,abc,"), ":6:3:", R"(a1: "abc" is not a number)"},
      {"short-row.csv", replace_once(csv, ",1.110,0.000\n", ",1.110\n"), ":17:", "the row has 12 fields, the header 13"},
      {"empty-field.csv", replace_once(csv, ",1.110,0.000\n", ",1.110,\n"), ":17:", "b6 is missing"},
      {"missing-region.csv", drop_line_containing(csv, "7,-0.050"), ":16:", "region 7 is missing"},
      {"bad-region.csv", replace_once(csv, "\n9,", "\nnine,"), ":10:1:", R"(region "nine" is not a whole number)"},
      {"not-a-number.txt", replace_once(table, "  1.308 ", " 1.3o8  "), ":16:", R"(a4: "1.3o8" is not a number)"},
      {"duplicate.txt", replace_once(table, "\n    16 ", "\n    15 "), ":20:1:", "region 15 is given twice"},
      {"short-row.txt", replace_once(table, "   1.110   0.000\n", "   1.110\n"), ":20:", "the row has 12 columns, expected 13"},
  };
  const TempDir dir;
  write_text(dir / "good.fdt", xml);
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const fs::path path = dir / c.name;
    write_text(path, c.text);
    const auto shown = run_fapkit({"fdt", "show", path.string()});
    CHECK(shown.exit_code == 1);
    CHECK(shown.out.empty());
    CHECK(shown.err.find(c.name + c.where) != std::string::npos);
    CHECK(shown.err.find(c.message) != std::string::npos);
    CHECK(std::count(shown.err.begin(), shown.err.end(), '\n') == 1);
    INFO(shown.err);

    const fs::path out = dir / "mean.fdt";
    const auto mean = run_fapkit({"fdt", "mean", (dir / "good.fdt").string(), path.string(), "-o", out.string()});
    CHECK(mean.exit_code == 1);
    CHECK_FALSE(fs::exists(out));
  }
  // Nothing but the inputs is left in the folder (no temporary files either).
  CHECK(static_cast<std::size_t>(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator())) ==
        cases.size() + 1);
  CHECK_THROWS_AS(parse_fdt("region,a1\n", "x.csv"), ParseError);
}

TEST_CASE("fdt usage errors and unreadable files") {
  CHECK(run_fapkit({"fdt"}).exit_code == 2);
  CHECK(run_fapkit({"fdt", "show", smile_path(), "--format", "yaml"}).exit_code == 2);
  CHECK(run_fapkit({"fdt", "mean", smile_path()}).exit_code == 2);  // -o is required
  const auto missing = run_fapkit({"fdt", "show", "no-such-table.fdt"});
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("no-such-table.fdt") != std::string::npos);
}

TEST_CASE("Table I: left/right region pairs are mirror images, regions 1 and 2 near identity") {
  const Fdt smile = read_fdt(smile_path());
  for (auto [right, left] : {std::pair{4, 5}, {6, 7}, {10, 11}, {14, 15}}) {
    CAPTURE(right);
    const double plain = distance(smile.region(right), smile.region(left));
    const double mirrored = distance(smile.region(right).mirror(), smile.region(left));
    CHECK(mirrored < plain / 3);
  }
  CHECK(smile.region(1).distance_from_identity() < 0.05);
  CHECK(smile.region(2).distance_from_identity() < 0.05);
}

TEST_CASE("fdt show --decimals rounds a fitted table for display") {
  Fdt table;
  table.expression = "fitted";
  table.region(14).a[0] = 0.31812345678;
  table.region(3).b[5] = -0.0004;
  std::string text = format_fdt(table, FdtFormat::csv, 3);
  CHECK(text.find("\n14,0.318,0.000,0.000,1.000,") != std::string::npos);
  CHECK(text.find("\n3,0.000,0.000,0.000,1.000,0.000,0.000,0.000,0.000,0.000,0.000,1.000,0.000\n") != std::string::npos);
  CHECK_THROWS_AS(format_fdt(table, FdtFormat::csv, 13), InvalidArgument);
  fapkit::test::TempDir dir;
  write_fdt(table, (dir / "fitted.fdt").string());
  auto shown = fapkit::test::run_fapkit({"fdt", "show", (dir / "fitted.fdt").string(), "--decimals", "2"});
  CHECK(shown.exit_code == 0);
  CHECK(shown.out.find("0.318") == std::string::npos);
  CHECK(fapkit::test::run_fapkit({"fdt", "show", (dir / "fitted.fdt").string(), "--decimals", "20"}).exit_code == 2);
}
