// The 16 face regions: the default assignment, its mirror symmetry, and user files.
#include <algorithm>
#include <set>

#include "fapkit/faces/regions.hpp"
#include "support.hpp"

using namespace fapkit;
namespace ft = fapkit::test;

namespace {

int index_of(const char* id) { return feature_point_index(id); }

std::set<int> mirror_of(const std::vector<int>& points) {
  std::set<int> out;
  for (int p : points) out.insert(mirror_point(p));
  return out;
}

std::set<int> as_set(const std::vector<int>& points) { return {points.begin(), points.end()}; }

// A valid file whose region `changed` gets the body `body`.
std::string regions_file(int changed, const std::string& body) {
  std::string text = "<?xml version=\"1.0\"?>\n<regions version=\"1\">\n";
  for (int r = 1; r <= region_count; ++r) {
    if (r == changed) {
      text += body;
      continue;
    }
    text += "  <region number=\"" + std::to_string(r) + "\" name=\"r" + std::to_string(r) + "\"><owned>" +
            (r == 1 ? "2.1" : "") + "</owned><shared/></region>\n";
  }
  return text + "</regions>\n";
}

ParseError parse_error_of(const std::string& text) {
  try {
    parse_regions(text, "user.xml");
  } catch (const ParseError& error) {
    return error;
  }
  FAIL("no ParseError for:\n" << text);
  return ParseError({}, "");
}

}  // namespace

TEST_CASE("the default regions: 16, numbered, named, each owned point owned once") {
  const RegionSet& set = default_regions();
  std::vector<int> owned_count(feature_point_count);
  for (int r = 1; r <= region_count; ++r) {
    const Region& region = set.region(r);
    CHECK(region.number == r);
    CHECK_FALSE(region.name.empty());
    CHECK_FALSE(region.muscles.empty());
    CHECK_FALSE(region.owned.empty());
    for (int p : region.owned) {
      ++owned_count[std::size_t(p)];
      CHECK(set.owner(p) == r);
    }
    for (int p : region.shared) CHECK(set.owner(p) != r);
  }
  CHECK(std::all_of(owned_count.begin(), owned_count.end(), [](int n) { return n <= 1; }));
  CHECK(std::count(owned_count.begin(), owned_count.end(), 1) == 60);
  for (const char* unowned : {"3.5", "3.6", "6.1", "7.1", "9.8", "9.11", "10.1", "11.4", "11.6"})
    CHECK_MESSAGE(set.owner(index_of(unowned)) == -1, unowned);
  CHECK(set.owner(index_of("8.4")) == 14);  // lower-numbered of a pair = the subject's right
  CHECK(set.owner(index_of("8.3")) == 15);
  CHECK(set.owner(index_of("4.2")) == 1);
  CHECK(set.owner(index_of("8.9")) == 12);
  CHECK(set.owner(index_of("2.1")) == 16);
  CHECK(set.region(12).name == "upper lip");
  CHECK_THROWS_AS(set.region(0), InvalidArgument);
  CHECK_THROWS_AS(set.region(17), InvalidArgument);
}

TEST_CASE("mirror maps of regions and feature points") {
  const std::pair<int, int> pairs[] = {{1, 2}, {4, 5}, {6, 7}, {8, 9}, {10, 11}, {14, 15}};
  for (auto [a, b] : pairs) {
    CHECK(mirror_region(a) == b);
    CHECK(mirror_region(b) == a);
  }
  for (int midline : {3, 12, 13, 16}) CHECK(mirror_region(midline) == midline);
  CHECK_THROWS_AS(mirror_region(17), InvalidArgument);

  CHECK(mirror_point(index_of("2.6")) == index_of("2.7"));
  CHECK(mirror_point(index_of("8.9")) == index_of("8.10"));
  CHECK(mirror_point(index_of("10.7")) == index_of("10.8"));
  CHECK(mirror_point(index_of("9.15")) == index_of("9.15"));
  CHECK_THROWS_AS(mirror_point(84), InvalidArgument);
  for (int p = 0; p < feature_point_count; ++p) CHECK(mirror_point(mirror_point(p)) == p);
}

TEST_CASE("the mirror of each region's points are the points of the mirrored region") {
  const RegionSet& set = default_regions();
  for (int r = 1; r <= region_count; ++r) {
    const Region& mirror = set.region(mirror_region(r));
    CHECK_MESSAGE(mirror_of(set.region(r).owned) == as_set(mirror.owned), r);
    CHECK_MESSAGE(mirror_of(set.region(r).shared) == as_set(mirror.shared), r);
  }
}

TEST_CASE("the default file's right-hand regions hold right-hand points") {
  const RegionSet& set = default_regions();
  for (int r : {1, 4, 6, 8, 10, 14})
    for (int p : set.region(r).owned) CHECK_MESSAGE(feature_point_table()[std::size_t(p)].side == Side::right, p);
}

TEST_CASE("a user's regions file is read and checked") {
  ft::TempDir dir;
  ft::write_text(dir / "mine.xml", regions_file(3,
                                                "  <region number=\"3\" name=\"nose\"><muscle> procerus </muscle>"
                                                "<owned>9.3 9.15</owned><shared>2.1</shared></region>\n"));
  RegionSet set = load_regions((dir / "mine.xml").string());
  CHECK(set.region(3).name == "nose");
  CHECK(set.region(3).muscles == std::vector<std::string>{"procerus"});
  CHECK(set.region(3).owned == std::vector<int>{index_of("9.3"), index_of("9.15")});
  CHECK(set.owner(index_of("9.15")) == 3);
  CHECK(set.owner(index_of("2.1")) == 1);
  CHECK(set.owner(index_of("8.3")) == -1);
  CHECK_THROWS_AS(load_regions((dir / "none.xml").string()), IoError);

  // The default file is itself a valid user file.
  RegionSet copy = load_regions((ft::source_dir() / "specs/regions.xml").string());
  CHECK(copy.owners == default_regions().owners);
}

TEST_CASE("bad regions files give ParseErrors that say where") {
  ParseError owned_twice =
      parse_error_of(regions_file(5, "  <region number=\"5\" name=\"x\"><owned>3.1 2.1</owned><shared/></region>\n"));
  CHECK(owned_twice.where().file == "user.xml");
  CHECK(owned_twice.where().line == 7);
  CHECK(owned_twice.message().find("feature point 2.1 is owned by region 1 already") != std::string::npos);

  ParseError unknown =
      parse_error_of(regions_file(2, "  <region number=\"2\" name=\"x\"><owned>4.7</owned><shared/></region>\n"));
  CHECK(unknown.where().line == 4);
  CHECK(unknown.message().find("\"4.7\" is not a feature point") != std::string::npos);

  CHECK(parse_error_of(regions_file(2, "  <region number=\"17\" name=\"x\"><owned/><shared/></region>\n"))
            .message()
            .find("1..16") != std::string::npos);
  CHECK(parse_error_of(regions_file(2, "  <region number=\"3\" name=\"x\"><owned/><shared/></region>\n"))
            .message()
            .find("given twice") != std::string::npos);
  CHECK(parse_error_of(regions_file(2, "")).message().find("region 2 is missing") != std::string::npos);
  CHECK(parse_error_of(regions_file(2, "  <region number=\"2\" name=\"x\"><owned>3.1 3.1</owned><shared/></region>\n"))
            .message()
            .find("listed twice") != std::string::npos);
  CHECK(parse_error_of(
            regions_file(2, "  <region number=\"2\" name=\"x\"><owned>3.1</owned><shared>3.1</shared></region>\n"))
            .message()
            .find("owned by this region already") != std::string::npos);
  CHECK(parse_error_of(regions_file(2, "  <region number=\"2\" name=\"x\"><shared/></region>\n"))
            .message()
            .find("<owned> is missing") != std::string::npos);
  CHECK(parse_error_of(regions_file(2, "  <region number=\"2\"><owned/><shared/></region>\n"))
            .message()
            .find("attribute name") != std::string::npos);
  CHECK(parse_error_of(regions_file(2, "  <area/>\n")).message().find("unknown element") != std::string::npos);
  CHECK(parse_error_of("<regions version=\"2\"/>").message().find("version 2 is not supported") != std::string::npos);
  CHECK(parse_error_of("<faces version=\"1\"/>").message().find("root element must be <regions>") != std::string::npos);
  ParseError malformed = parse_error_of("<regions version=\"1\">\n<region number=\"1\"\n");
  CHECK(malformed.message().find("malformed XML") != std::string::npos);
  CHECK(malformed.where().line >= 2);
}
