#include <fmt/format.h>

#include <algorithm>
#include <fapkit/core/error.hpp>
#include <fapkit/faces/spec.hpp>
#include <set>
#include <string>

#include "support.hpp"

namespace fapkit {
namespace {

const FeaturePointInfo& point(std::string_view id) {
  const FeaturePointInfo* found = find_feature_point(id);
  REQUIRE_MESSAGE(found != nullptr, id);
  return *found;
}

// The ids of the points that some x or y translation FAP moves.
std::set<std::string> in_plane_points() {
  std::set<std::string> ids;
  for (const auto& fap : fap_table())
    if (fap.in_plane()) ids.insert(fap.feature_points.begin(), fap.feature_points.end());
  return ids;
}

std::string source_spec(const std::string& name) {
  return test::read_text(test::source_dir() / "specs" / name);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  return text.replace(at, from.size(), to);
}

// The message of the Error that parsing these texts throws.
std::string parse_error(const std::string& faps_xml, const std::string& points_xml) {
  try {
    parse_spec_tables(faps_xml, points_xml);
  } catch (const Error& error) {
    return error.what();
  }
  FAIL("parse_spec_tables accepted inconsistent tables");
  return {};
}

}  // namespace

TEST_CASE("the tables have 68 FAPs and 84 feature points, in order") {
  const auto& faps = fap_table();
  REQUIRE(faps.size() == 68);
  for (size_t i = 0; i < faps.size(); ++i) CHECK(faps[i].number == int(i) + 1);
  CHECK(faps.front().name == "viseme");
  CHECK(faps.back().name == "pull_r_ear");

  const auto& points = feature_point_table();
  REQUIRE(points.size() == 84);
  const std::pair<int, int> group_sizes[] = {{2, 14}, {3, 14}, {4, 6},  {5, 4},   {6, 4},
                                             {7, 1},  {8, 10}, {9, 15}, {10, 10}, {11, 6}};
  size_t next = 0;
  for (auto [group, size] : group_sizes)
    for (int index = 1; index <= size; ++index, ++next) {
      CHECK(points[next].group == group);
      CHECK(points[next].index == index);
      CHECK(points[next].id == std::to_string(group) + "." + std::to_string(index));
      CHECK(feature_point_index(points[next].id) == int(next));
    }
  CHECK(next == points.size());
}

TEST_CASE("spot checks against the standard's table") {
  const FapInfo& open_jaw = fap_info(3);
  CHECK(open_jaw.name == "open_jaw");
  CHECK(open_jaw.unit == Fapu::MNS);
  CHECK_FALSE(open_jaw.bidirectional);
  CHECK(open_jaw.motion == Motion::translation);
  CHECK(open_jaw.direction == "down");
  CHECK(open_jaw.axis == Axis::y);
  CHECK(open_jaw.sign == -1);
  CHECK(open_jaw.feature_points == std::vector<std::string>{"2.1"});
  CHECK(open_jaw.group == 2);
  CHECK(open_jaw.quant_step == 4);
  CHECK(open_jaw.range == 1080);
  CHECK(open_jaw.side == Side::center);
  CHECK(open_jaw.mirror == 0);

  const FapInfo& stretch = fap_info(53);
  CHECK(stretch.name == "stretch_l_cornerlip_o");
  CHECK(stretch.unit == Fapu::MW);
  CHECK(stretch.bidirectional);
  CHECK(stretch.direction == "left");
  CHECK(stretch.axis == Axis::x);
  CHECK(stretch.sign == +1);
  CHECK(stretch.feature_points == std::vector<std::string>{"8.3"});
  CHECK(stretch.side == Side::left);
  CHECK(stretch.mirror == 54);

  // Xface scales this one by MNS; the standard's unit is IRISD.
  const FapInfo& eyelid = fap_info(19);
  CHECK(eyelid.name == "close_t_l_eyelid");
  CHECK(eyelid.unit == Fapu::IRISD);
  CHECK(eyelid.axis == Axis::y);
  CHECK(eyelid.sign == -1);
  CHECK(eyelid.feature_points == std::vector<std::string>{"3.1"});
  CHECK(eyelid.group == 3);

  const FapInfo& pitch = fap_info(48);
  CHECK(pitch.name == "head_pitch");
  CHECK(pitch.unit == Fapu::AU);
  CHECK(pitch.motion == Motion::rotation);
  CHECK(pitch.axis == Axis::x);
  CHECK(pitch.sign == +1);
  CHECK(pitch.feature_points == std::vector<std::string>{"7.1"});
  CHECK(pitch.quant_step == 170);

  const FapInfo& roll = fap_info(47);
  CHECK(roll.name == "tongue_roll");
  CHECK(roll.motion == Motion::rotation);
  CHECK_FALSE(roll.bidirectional);
  CHECK(roll.feature_points == std::vector<std::string>{"6.3", "6.4"});
  CHECK(roll.quant_step == 512);

  CHECK(fap_info(1).motion == Motion::high_level);
  CHECK(fap_info(2).unit == Fapu::none);
  CHECK(fap_info(2).feature_points.empty());
  CHECK(fap_info(29).motion == Motion::dilation);
  CHECK(fap_info(23).feature_points == std::vector<std::string>{"3.5"});

  CHECK(point("2.6").side == Side::left);
  CHECK(point("2.8").side == Side::left);
  CHECK(point("8.5").side == Side::left);
  CHECK(point("8.7").side == Side::left);
  CHECK(point("8.10").side == Side::left);
  CHECK(point("8.9").side == Side::right);
  CHECK(point("10.7").side == Side::left);
  CHECK(point("10.8").side == Side::right);
  CHECK(point("3.5").faps == std::vector<int>{23, 25, 27, 29});
  CHECK(point("9.15").faps.empty());
  CHECK(point("3.8").mirror == "3.11");
  CHECK(point("9.3").mirror.empty());
  CHECK_FALSE(point("11.6").description.empty());
}

TEST_CASE("every FAP's feature points exist, on the FAP's side") {
  for (const auto& fap : fap_table()) {
    CAPTURE(fap.number);
    CHECK(fap.feature_points.empty() == (fap.motion == Motion::high_level));
    CHECK(fap.name.size() > 0);
    CHECK(fap.description.size() > 0);
    for (const auto& id : fap.feature_points) {
      CAPTURE(id);
      const FeaturePointInfo* moved = find_feature_point(id);
      REQUIRE(moved != nullptr);
      CHECK(moved->group == fap.group);
      // tongue_roll, a midline FAP, moves the pair of tongue borders.
      if (fap.side == Side::center && moved->side != Side::center)
        CHECK(std::count(fap.feature_points.begin(), fap.feature_points.end(), moved->mirror) == 1);
      else
        CHECK(moved->side == fap.side);
    }
  }
}

TEST_CASE("the point table's FAP lists agree with the FAP table, both ways") {
  for (const auto& fap : fap_table())
    for (const auto& id : fap.feature_points) {
      const auto& faps = point(id).faps;
      CHECK_MESSAGE(std::count(faps.begin(), faps.end(), fap.number) == 1, "FAP ", fap.number, " on ", id);
    }
  size_t links = 0;
  for (const auto& fp : feature_point_table()) {
    links += fp.faps.size();
    for (int number : fp.faps) {
      const auto& moved = fap_info(number).feature_points;
      CHECK_MESSAGE(std::count(moved.begin(), moved.end(), fp.id) == 1, fp.id, " by FAP ", number);
    }
  }
  // 66 low-level FAPs, tongue_roll moving two points.
  CHECK(links == 67);
}

TEST_CASE("mirrors are symmetric") {
  int pairs = 0;
  for (const auto& fap : fap_table()) {
    CAPTURE(fap.number);
    if (fap.mirror == 0) {
      CHECK(fap.side == Side::center);
      continue;
    }
    ++pairs;
    const FapInfo& twin = fap_info(fap.mirror);
    CHECK(twin.mirror == fap.number);
    CHECK(twin.unit == fap.unit);
    CHECK(twin.axis == fap.axis);
    CHECK(twin.motion == fap.motion);
    CHECK(twin.side != fap.side);
    CHECK(twin.side != Side::center);
    CHECK(fap.side != Side::center);
    // Mirroring flips x displacements only (yaw of both eyes is a parallel gaze, not mirrored).
    if (fap.motion == Motion::translation) CHECK(twin.sign == (fap.axis == Axis::x ? -fap.sign : fap.sign));
    REQUIRE(twin.feature_points.size() == fap.feature_points.size());
    for (size_t i = 0; i < fap.feature_points.size(); ++i)
      CHECK(point(fap.feature_points[i]).mirror == twin.feature_points[i]);
  }
  CHECK(pairs == 2 * 23);

  int sided = 0;
  for (const auto& fp : feature_point_table()) {
    CAPTURE(fp.id);
    if (fp.mirror.empty()) {
      CHECK(fp.side == Side::center);
      continue;
    }
    ++sided;
    const FeaturePointInfo& twin = point(fp.mirror);
    CHECK(twin.mirror == fp.id);
    CHECK(twin.group == fp.group);
    CHECK(twin.side != fp.side);
    CHECK(twin.side != Side::center);
  }
  CHECK(sided == 2 * 32);
}

TEST_CASE("35 points of the visible face have an in-plane FAP") {
  std::set<std::string> face;
  for (const auto& id : in_plane_points())
    if (point(id).group != 6 && point(id).group != 10) face.insert(id);  // not tongue or ears
  CHECK(face.size() == 35);
  std::set<std::string> expected;
  auto add = [&](int group, int first, int last) {
    for (int index = first; index <= last; ++index)
      expected.insert(fmt::format("{}.{}", group, index));
  };
  add(2, 1, 10);
  add(3, 1, 4);
  add(4, 1, 6);
  add(5, 1, 4);
  add(8, 1, 8);
  add(9, 1, 3);
  CHECK(face == expected);
  // With the tongue (6.1, 6.2) and the ears (10.1 .. 10.4), which a frontal view does not show.
  CHECK(in_plane_points().size() == 41);
  CHECK_FALSE(in_plane_points().contains("3.5"));  // the pupils only turn, dilate and thrust
}

TEST_CASE("lookups by FAP number and name") {
  CHECK(&fap_info(1) == &fap_table()[0]);
  CHECK(&fap_info(68) == &fap_table()[67]);
  CHECK_THROWS_AS(fap_info(0), InvalidArgument);
  CHECK_THROWS_AS(fap_info(69), InvalidArgument);
  CHECK_THROWS_AS(fap_info(-3), InvalidArgument);

  REQUIRE(find_fap("open_jaw") != nullptr);
  CHECK(find_fap("open_jaw")->number == 3);
  REQUIRE(find_fap("OPEN_JAW") != nullptr);
  CHECK(find_fap("OPEN_JAW")->number == 3);
  REQUIRE(find_fap("Head_Pitch") != nullptr);
  CHECK(find_fap("Head_Pitch")->number == 48);
  CHECK(find_fap("stretch_l_cornerlip")->number == 6);
  CHECK(find_fap("stretch_l_cornerlip_o")->number == 53);
  CHECK(find_fap("open jaw") == nullptr);
  CHECK(find_fap("open_jaw ") == nullptr);
  CHECK(find_fap("") == nullptr);
  for (const auto& fap : fap_table()) CHECK(find_fap(fap.name) == &fap);
}

TEST_CASE("lookups by feature point id") {
  CHECK(feature_point_index("2.1") == 0);
  CHECK(feature_point_index("11.6") == 83);
  CHECK(feature_point_index("9.1") != feature_point_index("9.10"));
  CHECK(point("9.1").index == 1);
  CHECK(point("9.10").index == 10);
  CHECK(point("8.3").faps == std::vector<int>{53, 59});
  for (std::string_view malformed :
       {"9", "9.", "09.1", "9.01", "12.1", "", ".1", "9.1 ", " 9.1", "1.1", "9.16", "7.2", "9,1", "a.b"}) {
    CAPTURE(malformed);
    CHECK(feature_point_index(malformed) == -1);
    CHECK(find_feature_point(malformed) == nullptr);
  }
}

TEST_CASE("to_string") {
  CHECK(to_string(Fapu::IRISD) == "IRISD");
  CHECK(to_string(Fapu::ES) == "ES");
  CHECK(to_string(Fapu::ENS) == "ENS");
  CHECK(to_string(Fapu::MNS) == "MNS");
  CHECK(to_string(Fapu::MW) == "MW");
  CHECK(to_string(Fapu::AU) == "AU");
  CHECK(to_string(Fapu::none) == "na");
  CHECK(to_string(Side::left) == "left");
  CHECK(to_string(Side::right) == "right");
  CHECK(to_string(Side::center) == "center");
  CHECK(to_string(Axis::x) == "x");
  CHECK(to_string(Axis::z) == "z");
  CHECK(to_string(Axis::none) == "none");
  CHECK(to_string(Motion::high_level) == "high_level");
  CHECK(to_string(Motion::rotation) == "rotation");
}

TEST_CASE("the embedded tables are the files of specs/") {
  SpecTables tables = parse_spec_tables(source_spec("faps.xml"), source_spec("feature_points.xml"));
  REQUIRE(tables.faps.size() == fap_table().size());
  REQUIRE(tables.feature_points.size() == feature_point_table().size());
  for (size_t i = 0; i < tables.faps.size(); ++i) {
    CHECK(tables.faps[i].name == fap_table()[i].name);
    CHECK(tables.faps[i].description == fap_table()[i].description);
    CHECK(tables.faps[i].range == fap_table()[i].range);
  }
  for (size_t i = 0; i < tables.feature_points.size(); ++i)
    CHECK(tables.feature_points[i].description == feature_point_table()[i].description);
}

TEST_CASE("inconsistent tables fail, naming the file and the element") {
  const std::string faps = source_spec("faps.xml");
  const std::string points = source_spec("feature_points.xml");

  SUBCASE("a right FAP moving a left point") {
    std::string message =
        parse_error(replaced(faps, R"(side="L" mirror="20")", R"(side="R" mirror="20")"), points);
    CHECK(message.find("specs/faps.xml:") == 0);
    CHECK(message.find(R"(<fap number="19">: a right FAP moves the left point 3.1)") != std::string::npos);
  }
  SUBCASE("a point's FAP list disagreeing with the FAP table") {
    std::string message = parse_error(faps, replaced(points, R"(faps="3 14 15")", R"(faps="3 14")"));
    CHECK(message.find("specs/feature_points.xml:") == 0);
    CHECK(message.find(R"(<point id="2.1">: faps="3 14" but specs/faps.xml says 3 14 15)") !=
          std::string::npos);
  }
  SUBCASE("a FAP out of order") {
    std::string message = parse_error(replaced(faps, R"(<fap number="5")", R"(<fap number="6")"), points);
    CHECK(message.find("specs/faps.xml:") == 0);
    CHECK(message.find("expected FAP 5 here") != std::string::npos);
  }
  SUBCASE("a missing FAP") {
    size_t start = faps.find(R"(  <fap number="68")");
    size_t end = faps.find("</faps>");
    std::string message = parse_error(faps.substr(0, start) + faps.substr(end), points);
    CHECK(message.find("<faps version=\"1\">: 67 FAPs, expected 68") != std::string::npos);
  }
  SUBCASE("a one-sided FAP mirror") {
    std::string message =
        parse_error(replaced(faps, R"(side="L" mirror="7")", R"(side="L" mirror="9")"), points);
    CHECK(message.find(R"(<fap number="6">: FAP 9 is not its mirror)") != std::string::npos);
  }
  SUBCASE("a point mirror that is not symmetric") {
    std::string message = parse_error(faps, replaced(points, R"(mirror="2.5")", R"(mirror="2.7")"));
    CHECK(message.find(R"(<point id="2.4">: 2.7 is not its mirror)") != std::string::npos);
  }
  SUBCASE("a FAP moving a point that does not exist") {
    std::string message = parse_error(replaced(faps, R"(points="2.10")", R"(points="2.15")"),
                                      replaced(points, R"(faps="18")", R"(faps="")"));
    CHECK(message.find(R"(<fap number="18">: feature point 2.15 is not in specs/feature_points.xml)") !=
          std::string::npos);
  }
  SUBCASE("a bad attribute value") {
    std::string message = parse_error(replaced(faps, R"(unit="MNS")", R"(unit="mm")"), points);
    CHECK(message.find(R"(<fap number="3">: unit="mm" is not one of na, IRISD)") != std::string::npos);
  }
  SUBCASE("a point out of order") {
    std::string message = parse_error(faps, replaced(points, R"(<point id="9.10")", R"(<point id="9.01")"));
    CHECK(message.find("expected feature point 9.10 here") != std::string::npos);
  }
  SUBCASE("malformed XML") {
    CHECK_THROWS_AS(parse_spec_tables(faps.substr(0, faps.size() / 2), points), ParseError);
  }
  SUBCASE("an unknown version") {
    std::string message =
        parse_error(replaced(faps, R"(<faps version="1">)", R"(<faps version="2">)"), points);
    CHECK(message.find("version 2 is not supported") != std::string::npos);
  }
}

TEST_CASE("errors give the line and column of the element") {
  const std::string faps = source_spec("faps.xml");
  std::string bad =
      replaced(faps, R"(unit="MNS" directionality="unidirectional")", R"(unit="MNS" directionality="both")");
  size_t at = faps.find(R"(<fap number="3")");
  int line = int(std::count(faps.begin(), faps.begin() + std::ptrdiff_t(at), '\n')) + 1;
  try {
    parse_spec_tables(bad, source_spec("feature_points.xml"));
    FAIL("accepted directionality=\"both\"");
  } catch (const Error& error) {
    CHECK(error.where().file == "specs/faps.xml");
    CHECK(error.where().line == line);
    CHECK(error.where().column == 3);
  }
}

}  // namespace fapkit
