#include "fapkit/faces/regions.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "faces/embedded_specs.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/io.hpp"
#include "core/text_input.hpp"

namespace fapkit {
namespace {

constexpr std::array<int, region_count> region_mirrors = {2, 1, 3, 5, 4, 7, 6, 9, 8, 11, 10, 12, 13, 15, 14, 16};
constexpr int regions_version = 1;

std::vector<int> read_points(const detail::XmlInput& xml, pugi::xml_node region, const char* list) {
  std::vector<int> points;
  pugi::xml_node node = region.child(list);
  if (!node) xml.fail(region, fmt::format("<{}> is missing (it may be empty)", list));
  if (node.next_sibling(list)) xml.fail(node.next_sibling(list), fmt::format("<{}> is given twice", list));
  for (const auto& token : detail::tokenize(node.child_value(), " \t\r\n")) {
    int index = feature_point_index(token.text);
    if (index < 0) xml.fail(node, fmt::format("\"{}\" is not a feature point", token.text));
    if (std::find(points.begin(), points.end(), index) != points.end())
      xml.fail(node, fmt::format("feature point {} is listed twice", token.text));
    points.push_back(index);
  }
  return points;
}

Region read_region(const detail::XmlInput& xml, pugi::xml_node node) {
  Region region;
  region.number = xml.integer(node, "number");
  if (region.number < 1 || region.number > region_count)
    xml.fail(node, fmt::format("region numbers are 1..{}", region_count));
  region.name = xml.text(node, "name");
  if (region.name.empty()) xml.fail(node, "empty name");
  for (pugi::xml_node muscle : node.children("muscle")) {
    std::string_view name = detail::trim(muscle.child_value());
    if (name.empty()) xml.fail(muscle, "empty muscle name");
    region.muscles.emplace_back(name);
  }
  region.owned = read_points(xml, node, "owned");
  region.shared = read_points(xml, node, "shared");
  for (int point : region.shared)
    if (std::find(region.owned.begin(), region.owned.end(), point) != region.owned.end())
      xml.fail(node.child("shared"), fmt::format("feature point {} is owned by this region already",
                                                 feature_point_table()[std::size_t(point)].id));
  return region;
}

}  // namespace

const Region& RegionSet::region(int number) const {
  if (number < 1 || number > region_count) throw InvalidArgument({}, fmt::format("there is no region {}", number));
  return regions[std::size_t(number - 1)];
}

RegionSet parse_regions(std::string_view text, const std::string& source) {
  detail::XmlInput xml(text, source);
  pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "regions") xml.fail(root, "the root element must be <regions>");
  if (xml.integer(root, "version") != regions_version)
    xml.fail(root,
             fmt::format("version {} is not supported (expected {})", xml.text(root, "version"), regions_version));
  RegionSet set;
  set.owners.fill(-1);
  std::array<bool, region_count> seen{};
  for (pugi::xml_node node : root.children()) {
    if (node.type() != pugi::node_element) continue;
    if (std::string_view(node.name()) != "region") xml.fail(node, "unknown element: <regions> holds <region> elements");
    Region region = read_region(xml, node);
    if (seen[std::size_t(region.number - 1)]) xml.fail(node, fmt::format("region {} is given twice", region.number));
    seen[std::size_t(region.number - 1)] = true;
    for (int point : region.owned) {
      int& owner = set.owners[std::size_t(point)];
      if (owner > 0)
        xml.fail(node.child("owned"), fmt::format("feature point {} is owned by region {} already",
                                                  feature_point_table()[std::size_t(point)].id, owner));
      owner = region.number;
    }
    set.regions[std::size_t(region.number - 1)] = std::move(region);
  }
  for (int k = 0; k < region_count; ++k)
    if (!seen[std::size_t(k)])
      throw ParseError(xml.where(root),
                       fmt::format("region {} is missing: a regions file has regions 1..{}", k + 1, region_count));
  return set;
}

RegionSet load_regions(const std::string& path) { return parse_regions(read_file(path), path); }

const RegionSet& default_regions() {
  static const RegionSet set = [] {
    return parse_regions(detail::required_embedded_spec("regions.xml"), "specs/regions.xml");
  }();
  return set;
}

int mirror_region(int number) {
  if (number < 1 || number > region_count) throw InvalidArgument({}, fmt::format("there is no region {}", number));
  return region_mirrors[std::size_t(number - 1)];
}

int mirror_point(int index) {
  const auto& table = feature_point_table();
  if (index < 0 || std::size_t(index) >= table.size())
    throw InvalidArgument({}, fmt::format("there is no feature point with index {}", index));
  const std::string& twin = table[std::size_t(index)].mirror;
  return twin.empty() ? index : feature_point_index(twin);
}

}  // namespace fapkit
