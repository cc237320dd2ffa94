#include "fapkit/landmarks/layout.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <map>

#include "core/text_input.hpp"
#include "faces/embedded_specs.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {
namespace {

constexpr int layout_version = 1;
// More landmarks than any tracker writes: a bound against a typo that would allocate for it.
constexpr std::size_t max_landmarks = 100000;

constexpr std::string_view builtin_names[] = {"ibug68", "mediapipe478"};

std::vector<int> read_indices(const detail::XmlInput& xml, pugi::xml_node node, std::size_t limit) {
  std::vector<int> indices;
  for (const auto& token : detail::tokenize(xml.text(node, "from"), " \t\r\n")) {
    auto index = detail::parse_int(token.text);
    if (!index || *index < 0 || std::size_t(*index) >= limit)
      xml.fail(node, fmt::format("\"{}\" is no landmark index (0..{})", token.text, limit - 1));
    if (std::find(indices.begin(), indices.end(), *index) != indices.end())
      xml.fail(node, fmt::format("landmark {} is listed twice", *index));
    indices.push_back(*index);
  }
  if (indices.empty()) xml.fail(node, "from=\"\" names no landmark");
  return indices;
}

int read_feature_point(const detail::XmlInput& xml, pugi::xml_node node) {
  std::string_view id = xml.text(node, "fp");
  int index = feature_point_index(id);
  if (index < 0) xml.fail(node, fmt::format("\"{}\" is not a feature point", id));
  return index;
}

std::vector<std::size_t> read_counts(const detail::XmlInput& xml, pugi::xml_node root) {
  std::vector<std::size_t> counts;
  for (const auto& token : detail::tokenize(xml.text(root, "points"), " \t\r\n")) {
    auto count = detail::parse_int(token.text);
    if (!count || *count < 1 || std::size_t(*count) > max_landmarks)
      xml.fail(root, fmt::format("points=\"{}\": \"{}\" is no point count (1..{})", xml.text(root, "points"),
                                 token.text, max_landmarks));
    counts.push_back(std::size_t(*count));
  }
  if (counts.empty()) xml.fail(root, "points=\"\" gives no point count");
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  return counts;
}

// Each pupil needs a rule that a set of every allowed count can use.
void check_pupils(const detail::XmlInput& xml, const LandmarkLayout& layout) {
  for (const char* id : {"3.6", "3.5"}) {
    const int pupil = feature_point_index(id);
    for (std::size_t count : layout.counts) {
      const bool usable = std::any_of(layout.pupils.begin(), layout.pupils.end(), [&](const PupilRule& rule) {
        return rule.feature_point == pupil &&
               std::all_of(rule.from.begin(), rule.from.end(), [&](int index) { return std::size_t(index) < count; });
      });
      if (!usable)
        xml.fail(xml.root(), fmt::format("no <pupil fp=\"{}\"> rule uses only landmarks below {}: a set of {} "
                                         "points would have no pupil",
                                         id, count, count));
    }
  }
}

}  // namespace

bool LandmarkLayout::accepts(std::size_t count) const {
  if (by_feature_point()) return count >= 1 && count <= landmarks.size();
  return std::find(counts.begin(), counts.end(), count) != counts.end();
}

std::string LandmarkLayout::count_text() const {
  if (by_feature_point()) return fmt::format("1..{} feature points", landmarks.size());
  std::string text;
  for (std::size_t i = 0; i < counts.size(); ++i)
    text += fmt::format("{}{}", i == 0 ? "" : i + 1 == counts.size() ? " or " : ", ", counts[i]);
  return text;
}

LandmarkLayout parse_layout(std::string_view text, const std::string& source) {
  detail::XmlInput xml(text, source);
  pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "layout") xml.fail(root, "the root element must be <layout>");
  if (xml.integer(root, "version") != layout_version)
    xml.fail(root, fmt::format("version {} is not supported (expected {})", xml.text(root, "version"), layout_version));
  LandmarkLayout layout;
  layout.source = source;
  layout.name = std::string(detail::trim(xml.text(root, "name")));
  if (layout.name.empty() || layout.name == "fp") xml.fail(root, "a layout needs a name (and \"fp\" is taken)");
  layout.counts = read_counts(xml, root);
  const std::size_t size = layout.counts.back();
  layout.landmarks.resize(size);

  std::vector<bool> seen(size);
  std::map<int, pugi::xml_node> given;  // feature point -> the element that gives it
  auto claim = [&](pugi::xml_node node, int point) {
    auto [at, fresh] = given.emplace(point, node);
    if (!fresh)
      xml.fail(node, fmt::format("feature point {} is given already (line {})", feature_point_table()[std::size_t(point)].id,
                                 xml.where(at->second).line));
  };
  for (pugi::xml_node node : root.children()) {
    if (node.type() != pugi::node_element) continue;
    const std::string_view element = node.name();
    if (element == "landmark") {
      const int index = xml.integer(node, "index");
      if (index < 0 || std::size_t(index) >= size)
        xml.fail(node, fmt::format("index {} is outside 0..{} (points=\"{}\")", index, size - 1, xml.text(root, "points")));
      if (seen[std::size_t(index)]) xml.fail(node, fmt::format("landmark {} is given twice", index));
      seen[std::size_t(index)] = true;
      LayoutLandmark& landmark = layout.landmarks[std::size_t(index)];
      if (node.attribute("region")) {
        landmark.region = xml.integer(node, "region");
        if (landmark.region < 1 || landmark.region > region_count)
          xml.fail(node, fmt::format("region {} is outside 1..{}", landmark.region, region_count));
      }
      if (node.attribute("fp")) {
        landmark.feature_point = read_feature_point(xml, node);
        claim(node, landmark.feature_point);
      }
    } else if (element == "derived") {
      DerivedPoint point{read_feature_point(xml, node), read_indices(xml, node, size)};
      claim(node, point.feature_point);
      layout.derived.push_back(std::move(point));
    } else if (element == "pupil") {
      PupilRule rule{read_feature_point(xml, node), read_indices(xml, node, size)};
      const std::string& id = feature_point_table()[std::size_t(rule.feature_point)].id;
      if (id != "3.5" && id != "3.6") xml.fail(node, fmt::format("fp=\"{}\": a pupil is 3.5 or 3.6", id));
      if (rule.from.size() > 2)
        xml.fail(node, "a pupil is one landmark (an iris centre) or the midpoint of two (the eye's corners)");
      layout.pupils.push_back(std::move(rule));
    } else if (element == "rigid") {
      if (!layout.rigid.empty()) xml.fail(node, "<rigid> is given twice");
      layout.rigid = read_indices(xml, node, size);
      if (layout.rigid.size() < 2) xml.fail(node, "<rigid> needs two landmarks or more to align on");
    } else {
      xml.fail(node, "unknown element: <layout> holds <landmark>, <derived>, <pupil> and <rigid>");
    }
  }
  for (const PupilRule& rule : layout.pupils)
    if (given.count(rule.feature_point))
      xml.fail(given.at(rule.feature_point), "a pupil is given by <pupil> rules, not as a landmark or derived point");
  check_pupils(xml, layout);
  return layout;
}

const LandmarkLayout& builtin_layout(std::string_view name) {
  static const std::vector<LandmarkLayout> layouts = [] {
    std::vector<LandmarkLayout> all;
    for (std::string_view builtin : builtin_names) {
      const std::string file = fmt::format("layouts/{}.xml", builtin);
      all.push_back(parse_layout(detail::required_embedded_spec(file), "specs/" + file));
    }
    return all;
  }();
  for (const LandmarkLayout& layout : layouts)
    if (layout.name == name) return layout;
  throw InvalidArgument({}, fmt::format("there is no built-in layout \"{}\" (known: {})", name,
                                        fmt::join(layout_names(), ", ")));
}

std::vector<std::string> layout_names() {
  std::vector<std::string> names(std::begin(builtin_names), std::end(builtin_names));
  names.emplace_back("fp");
  return names;
}

LandmarkLayout feature_point_layout(const RegionSet& regions) {
  LandmarkLayout layout;
  layout.name = "fp";
  layout.landmarks.resize(feature_point_count);
  for (int point = 0; point < feature_point_count; ++point) {
    const std::string& id = feature_point_table()[std::size_t(point)].id;
    if (id == "3.5" || id == "3.6") {
      layout.pupils.push_back({point, {point}});
      continue;
    }
    layout.landmarks[std::size_t(point)] = {point, std::max(regions.owner(point), 0)};
  }
  // The eye corners, the nose's top at eye level and the outline there.
  for (const char* id : {"3.7", "3.8", "3.11", "3.12", "9.6", "9.7", "10.9", "10.10"})
    layout.rigid.push_back(feature_point_index(id));
  return layout;
}

LandmarkLayout load_layout(const std::string& name_or_path, const RegionSet& regions) {
  if (name_or_path == "fp") return feature_point_layout(regions);
  for (std::string_view builtin : builtin_names)
    if (name_or_path == builtin) return builtin_layout(builtin);
  return parse_layout(read_file(name_or_path), name_or_path);
}

const LandmarkLayout* layout_for_count(std::size_t count) {
  for (std::string_view name : builtin_names)
    if (const LandmarkLayout& layout = builtin_layout(name); layout.accepts(count)) return &layout;
  return nullptr;
}

std::string known_layout_counts() {
  std::vector<std::string> parts;
  for (std::string_view name : builtin_names)
    parts.push_back(fmt::format("{} ({})", builtin_layout(name).count_text(), name));
  parts.push_back(fmt::format("{} (fp)", feature_point_count));
  return fmt::format("{}", fmt::join(parts, ", "));
}

std::string landmark_name(const LandmarkLayout& layout, std::size_t index) {
  if (index < layout.landmarks.size() && layout.landmarks[index].feature_point >= 0)
    return feature_point_table()[std::size_t(layout.landmarks[index].feature_point)].id;
  return fmt::format("{}:{}", layout.name, index);
}

}  // namespace fapkit
