#include "fapkit/faces/spec.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <optional>
#include <pugixml.hpp>
#include <span>
#include <utility>

#include "faces/embedded_specs.hpp"
#include "fapkit/core/error.hpp"
#include "core/text_input.hpp"

namespace fapkit {
namespace {

constexpr const char* faps_file = "specs/faps.xml";
constexpr const char* points_file = "specs/feature_points.xml";
constexpr int spec_version = 1;
constexpr int first_point_group = 2;
// Feature points per group, groups 2..11.
constexpr std::array<int, 10> group_sizes = {14, 14, 6, 4, 4, 1, 10, 15, 10, 6};
static_assert(std::accumulate(group_sizes.begin(), group_sizes.end(), 0) == feature_point_count);

template <class Enum>
using Names = std::span<const std::pair<std::string_view, Enum>>;

constexpr std::pair<std::string_view, Fapu> fapu_names[] = {
    {"na", Fapu::none}, {"IRISD", Fapu::IRISD}, {"ES", Fapu::ES}, {"ENS", Fapu::ENS},
    {"MNS", Fapu::MNS}, {"MW", Fapu::MW},       {"AU", Fapu::AU}};
constexpr std::pair<std::string_view, Side> side_names[] = {
    {"center", Side::center}, {"left", Side::left}, {"right", Side::right}};
// The spec files write sides as the standard's tables do.
constexpr std::pair<std::string_view, Side> side_codes[] = {
    {"C", Side::center}, {"L", Side::left}, {"R", Side::right}};
constexpr std::pair<std::string_view, Axis> axis_names[] = {
    {"none", Axis::none}, {"x", Axis::x}, {"y", Axis::y}, {"z", Axis::z}};
constexpr std::pair<std::string_view, Motion> motion_names[] = {{"high_level", Motion::high_level},
                                                                {"translation", Motion::translation},
                                                                {"rotation", Motion::rotation},
                                                                {"dilation", Motion::dilation}};
// "na": the high-level FAPs 1-2, which have no direction of motion.
constexpr std::pair<std::string_view, int> directionality_names[] = {
    {"unidirectional", 0}, {"bidirectional", 1}, {"na", -1}};

template <class Enum>
std::string_view name_of(Names<Enum> names, Enum value) {
  for (const auto& [name, candidate] : names)
    if (candidate == value) return name;
  return "?";
}

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) { return lower(x) == lower(y); });
}

std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  size_t start = 0;
  while ((start = text.find_first_not_of(' ', start)) != std::string_view::npos) {
    size_t end = std::min(text.find(' ', start), text.size());
    words.push_back(text.substr(start, end - start));
    start = end;
  }
  return words;
}

// One parsed spec file. Every complaint names the file, the line and column, and the
// element ("<fap number="19">") it is about.
class SpecReader {
 public:
  SpecReader(const char* file, std::string_view text) : xml_(non_empty(file, text), file) {}

  // The root element, checked for its name and version.
  pugi::xml_node root(const char* name) const {
    pugi::xml_node node = xml_.root();
    if (std::string_view(node.name()) != name) fail(node, fmt::format("the root element must be <{}>", name));
    if (integer(node, "version") != spec_version)
      fail(node,
           fmt::format("version {} is not supported (expected {})", text(node, "version"), spec_version));
    return node;
  }

  SourceLocation where(pugi::xml_node node) const { return xml_.where(node); }
  [[noreturn]] void fail(pugi::xml_node node, const std::string& message) const { xml_.fail(node, message); }
  std::string_view text(pugi::xml_node node, const char* attribute) const { return xml_.text(node, attribute); }
  int integer(pugi::xml_node node, const char* attribute) const { return xml_.integer(node, attribute); }

  template <class Enum>
  Enum choice(pugi::xml_node node, const char* attribute, Names<Enum> names) const {
    std::string_view value = text(node, attribute);
    for (const auto& [name, candidate] : names)
      if (name == value) return candidate;
    std::string expected;
    for (const auto& entry : names) expected += (expected.empty() ? "" : ", ") + std::string(entry.first);
    fail(node, fmt::format("{}=\"{}\" is not one of {}", attribute, value, expected));
  }

  std::string description(pugi::xml_node node) const {
    std::string_view value = node.child("description").child_value();
    if (value.empty()) fail(node, "<description> is missing or empty");
    return std::string(value);
  }

 private:
  static std::string_view non_empty(const char* file, std::string_view text) {
    if (text.empty()) throw Error({file}, "empty (or not embedded in the library)");
    return text;
  }

  detail::XmlInput xml_;
};

using PointIndex = std::map<std::string, int, std::less<>>;

PointIndex index_of(const std::vector<FeaturePointInfo>& points) {
  PointIndex index;
  for (size_t i = 0; i < points.size(); ++i) index.emplace(points[i].id, int(i));
  return index;
}

std::string point_id(int group, int index) { return fmt::format("{}.{}", group, index); }

// The ids in table order: 2.1 .. 2.14, 3.1, ..., 11.6.
std::vector<std::string> expected_point_ids() {
  std::vector<std::string> ids;
  for (size_t g = 0; g < group_sizes.size(); ++g)
    for (int index = 1; index <= group_sizes[g]; ++index)
      ids.push_back(point_id(first_point_group + int(g), index));
  return ids;
}

FapInfo read_fap(const SpecReader& reader, pugi::xml_node node, int expected_number) {
  FapInfo fap;
  fap.number = reader.integer(node, "number");
  if (fap.number != expected_number)
    reader.fail(node, fmt::format("expected FAP {} here: FAPs are numbered 1..{} in order", expected_number,
                                  fap_count));
  fap.name = reader.text(node, "name");
  if (fap.name.empty()) reader.fail(node, "empty name");
  fap.description = reader.description(node);
  fap.unit = reader.choice<Fapu>(node, "unit", fapu_names);
  int directionality = reader.choice<int>(node, "directionality", directionality_names);
  fap.bidirectional = directionality == 1;
  fap.motion = reader.choice<Motion>(node, "motion", motion_names);
  fap.direction = reader.text(node, "direction");
  fap.axis = reader.choice<Axis>(node, "axis", axis_names);
  fap.sign = reader.integer(node, "sign");
  for (std::string_view id : split_words(reader.text(node, "points"))) fap.feature_points.emplace_back(id);
  fap.group = reader.integer(node, "group");
  fap.quant_step = reader.integer(node, "quant");
  fap.range = reader.integer(node, "range");
  fap.side = reader.choice<Side>(node, "side", side_codes);
  fap.mirror = reader.integer(node, "mirror");

  bool high_level = fap.motion == Motion::high_level;
  if (high_level != (fap.unit == Fapu::none) || high_level != (directionality < 0) ||
      high_level != fap.feature_points.empty())
    reader.fail(node, "only the high-level FAPs have unit and directionality \"na\" and move no point");
  if (!high_level && (fap.motion == Motion::rotation) != (fap.unit == Fapu::AU))
    reader.fail(node, "rotations, and only they, are in AU");
  if (fap.sign < -1 || fap.sign > 1 || (fap.sign == 0) != (fap.axis == Axis::none))
    reader.fail(node, "sign must be +1 or -1 along an axis, and 0 without one");
  if (fap.motion == Motion::translation && fap.axis == Axis::none)
    reader.fail(node, "a translation needs an axis");
  if (fap.group < 1 || fap.group > 10) reader.fail(node, "FAP groups are 1..10");
  if (fap.quant_step < 1 || fap.range < 0) reader.fail(node, "quant must be >= 1 and range >= 0");
  if (fap.mirror < 0 || fap.mirror > fap_count || fap.mirror == fap.number)
    reader.fail(node, fmt::format("mirror {} is not another FAP", fap.mirror));
  return fap;
}

FeaturePointInfo read_point(const SpecReader& reader, pugi::xml_node node, const std::string& expected_id) {
  FeaturePointInfo point;
  point.id = reader.text(node, "id");
  if (point.id != expected_id)
    reader.fail(node,
                fmt::format("expected feature point {} here: points go by group, then index", expected_id));
  size_t dot = point.id.find('.');
  point.group = *detail::parse_int(std::string_view(point.id).substr(0, dot));
  point.index = *detail::parse_int(std::string_view(point.id).substr(dot + 1));
  point.description = reader.description(node);
  point.side = reader.choice<Side>(node, "side", side_codes);
  for (std::string_view word : split_words(reader.text(node, "faps"))) {
    auto number = detail::parse_int(word);
    if (!number || *number < 1 || *number > fap_count)
      reader.fail(node, fmt::format("\"{}\" is not a FAP number", word));
    point.faps.push_back(*number);
  }
  if (!std::is_sorted(point.faps.begin(), point.faps.end()))
    reader.fail(node, "faps must be listed in ascending order");
  point.mirror = reader.text(node, "mirror");
  return point;
}

// Reads the FAPs into faps; returns their elements, for the messages of later checks.
std::vector<pugi::xml_node> read_faps(const SpecReader& reader, std::vector<FapInfo>& faps) {
  pugi::xml_node root = reader.root("faps");
  std::vector<pugi::xml_node> nodes;
  for (pugi::xml_node node : root.children("fap")) {
    if (int(faps.size()) == fap_count) reader.fail(node, fmt::format("more than {} FAPs", fap_count));
    faps.push_back(read_fap(reader, node, int(faps.size()) + 1));
    nodes.push_back(node);
  }
  if (int(faps.size()) != fap_count)
    reader.fail(root, fmt::format("{} FAPs, expected {}", faps.size(), fap_count));
  for (size_t i = 0; i < faps.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (equal_ignoring_case(faps[i].name, faps[j].name))
        reader.fail(nodes[i], fmt::format("name {} is also FAP {}'s", faps[i].name, j + 1));
  return nodes;
}

// Reads the feature points into points; returns their elements.
std::vector<pugi::xml_node> read_points(const SpecReader& reader, std::vector<FeaturePointInfo>& points) {
  pugi::xml_node root = reader.root("feature_points");
  const std::vector<std::string> ids = expected_point_ids();
  std::vector<pugi::xml_node> nodes;
  for (pugi::xml_node node : root.children("point")) {
    if (points.size() == ids.size())
      reader.fail(node, fmt::format("more than {} feature points", ids.size()));
    points.push_back(read_point(reader, node, ids[points.size()]));
    nodes.push_back(node);
  }
  if (points.size() != ids.size())
    reader.fail(root, fmt::format("{} feature points, expected {}", points.size(), ids.size()));
  return nodes;
}

Side opposite(Side side) {
  return side == Side::left ? Side::right : side == Side::right ? Side::left : Side::center;
}

// Cross-checks of one table against the other; each failure points at the element at fault.
class SpecChecker {
 public:
  SpecChecker(const SpecTables& tables, const SpecReader& fap_reader, std::vector<pugi::xml_node> fap_nodes,
              const SpecReader& point_reader, std::vector<pugi::xml_node> point_nodes)
      : tables_(tables),
        fap_reader_(fap_reader),
        fap_nodes_(std::move(fap_nodes)),
        point_reader_(point_reader),
        point_nodes_(std::move(point_nodes)),
        index_(index_of(tables.feature_points)) {}

  // Points first: the FAP checks rely on the points' mirrors.
  void check() const {
    for (size_t i = 0; i < tables_.feature_points.size(); ++i)
      check_point(tables_.feature_points[i], point_nodes_[i]);
    for (size_t i = 0; i < tables_.faps.size(); ++i) check_fap(tables_.faps[i], fap_nodes_[i]);
  }

 private:
  const FeaturePointInfo* point(std::string_view id) const {
    auto found = index_.find(id);
    return found == index_.end() ? nullptr : &tables_.feature_points[size_t(found->second)];
  }

  std::vector<std::string> mirrored(const std::vector<std::string>& ids) const {
    std::vector<std::string> result;
    for (const auto& id : ids) result.push_back(point(id)->side == Side::center ? id : point(id)->mirror);
    return result;
  }

  void check_fap(const FapInfo& fap, pugi::xml_node node) const {
    for (const auto& id : fap.feature_points) {
      const FeaturePointInfo* moved = point(id);
      if (!moved) fap_reader_.fail(node, fmt::format("feature point {} is not in {}", id, points_file));
      if (moved->group != fap.group)
        fap_reader_.fail(node, fmt::format("FAP group {} moves point {} of another group", fap.group, id));
      // A midline FAP may move a left/right pair of points (tongue_roll), but no lone side point.
      if (fap.side != Side::center
              ? moved->side != fap.side
              : moved->side != Side::center && !contains(fap.feature_points, moved->mirror))
        fap_reader_.fail(node, fmt::format("a {} FAP moves the {} point {}", to_string(fap.side),
                                           to_string(moved->side), id));
    }
    if ((fap.side == Side::center) != (fap.mirror == 0))
      fap_reader_.fail(node, "left and right FAPs, and only they, have a mirror");
    if (fap.mirror == 0) return;
    const FapInfo& twin = tables_.faps[size_t(fap.mirror) - 1];
    if (twin.mirror != fap.number || twin.side != opposite(fap.side))
      fap_reader_.fail(node, fmt::format("FAP {} is not its mirror on the other side", fap.mirror));
    if (twin.unit != fap.unit || twin.motion != fap.motion || twin.axis != fap.axis ||
        twin.group != fap.group)
      fap_reader_.fail(node, fmt::format("mirror FAP {} differs in unit, motion, axis or group", fap.mirror));
    if (mirrored(fap.feature_points) != twin.feature_points)
      fap_reader_.fail(node, fmt::format("mirror FAP {} does not move the mirror points", fap.mirror));
  }

  void check_point(const FeaturePointInfo& fp, pugi::xml_node node) const {
    std::vector<int> moved_by;
    for (const auto& fap : tables_.faps)
      if (contains(fap.feature_points, fp.id)) moved_by.push_back(fap.number);
    if (moved_by != fp.faps)
      point_reader_.fail(node, fmt::format("faps=\"{}\" but {} says {}", fmt::join(fp.faps, " "), faps_file,
                                           fmt::join(moved_by, " ")));
    if ((fp.side == Side::center) != fp.mirror.empty())
      point_reader_.fail(node, "left and right points, and only they, have a mirror");
    if (fp.mirror.empty()) return;
    const FeaturePointInfo* twin = point(fp.mirror);
    if (!twin || twin->mirror != fp.id || twin->side != opposite(fp.side))
      point_reader_.fail(node, fmt::format("{} is not its mirror on the other side", fp.mirror));
  }

  template <class T>
  static bool contains(const std::vector<T>& items, const T& item) {
    return std::find(items.begin(), items.end(), item) != items.end();
  }

  const SpecTables& tables_;
  const SpecReader& fap_reader_;
  std::vector<pugi::xml_node> fap_nodes_;
  const SpecReader& point_reader_;
  std::vector<pugi::xml_node> point_nodes_;
  PointIndex index_;
};

struct LoadedSpec {
  SpecTables tables;
  PointIndex point_index;
};

const LoadedSpec& loaded_spec() {
  static const LoadedSpec spec = [] {
    SpecTables tables =
        parse_spec_tables(detail::required_embedded_spec("faps.xml"), detail::required_embedded_spec("feature_points.xml"));
    PointIndex index = index_of(tables.feature_points);
    return LoadedSpec{std::move(tables), std::move(index)};
  }();
  return spec;
}

}  // namespace

SpecTables parse_spec_tables(std::string_view faps_xml, std::string_view feature_points_xml) {
  SpecTables tables;
  SpecReader fap_reader(faps_file, faps_xml);
  std::vector<pugi::xml_node> fap_nodes = read_faps(fap_reader, tables.faps);
  SpecReader point_reader(points_file, feature_points_xml);
  std::vector<pugi::xml_node> point_nodes = read_points(point_reader, tables.feature_points);
  SpecChecker(tables, fap_reader, std::move(fap_nodes), point_reader, std::move(point_nodes)).check();
  return tables;
}

const std::vector<FapInfo>& fap_table() { return loaded_spec().tables.faps; }

const FapInfo& fap_info(int number) {
  if (number < 1 || number > fap_count)
    throw InvalidArgument({}, fmt::format("there is no FAP {}: FAPs are numbered 1..{}", number, fap_count));
  return fap_table()[size_t(number) - 1];
}

const FapInfo* find_fap(std::string_view name) {
  for (const auto& fap : fap_table())
    if (equal_ignoring_case(fap.name, name)) return &fap;
  return nullptr;
}

const std::vector<FeaturePointInfo>& feature_point_table() { return loaded_spec().tables.feature_points; }

int feature_point_index(std::string_view id) {
  // Ids are matched as written, so "9.01" or "09.1" never alias "9.1".
  const auto& index = loaded_spec().point_index;
  auto found = index.find(id);
  return found == index.end() ? -1 : found->second;
}

const FeaturePointInfo* find_feature_point(std::string_view id) {
  int index = feature_point_index(id);
  return index < 0 ? nullptr : &feature_point_table()[size_t(index)];
}

std::string_view to_string(Fapu unit) { return name_of<Fapu>(fapu_names, unit); }
std::string_view to_string(Side side) { return name_of<Side>(side_names, side); }
std::string_view to_string(Axis axis) { return name_of<Axis>(axis_names, axis); }
std::string_view to_string(Motion motion) { return name_of<Motion>(motion_names, motion); }

}  // namespace fapkit
