// The project's XML .fdt files (docs/fdt-format.md).
#include <fmt/format.h>

#include <pugixml.hpp>
#include <sstream>

#include "model/fdt_formats.hpp"
#include "core/text_input.hpp"

namespace fapkit::detail {

namespace {

bool is_blank_text(pugi::xml_node node) {
  return (node.type() != pugi::node_pcdata && node.type() != pugi::node_cdata) || trim(node.value()).empty();
}

// <point name="8.4" x="..." y="..."/>: one point of a region's reference neutral (version 3).
ReferencePoint read_reference_point(const XmlInput& xml, pugi::xml_node node, const RegionReference& earlier) {
  for (pugi::xml_attribute attribute : node.attributes()) {
    const std::string_view name = attribute.name();
    if (name != "name" && name != "x" && name != "y")
      xml.fail(node, fmt::format("unknown attribute \"{}\" (expected name, x, y)", name));
  }
  ReferencePoint point{std::string(xml.text(node, "name")), {xml.number(node, "x"), xml.number(node, "y")}};
  if (point.name.empty()) xml.fail(node, "a <point> needs a non-empty name");
  for (const ReferencePoint& other : earlier)
    if (other.name == point.name) xml.fail(node, fmt::format("point \"{}\" is given twice in one region", point.name));
  if (!node.first_child().empty()) xml.fail(node, "<point> holds no content");
  return point;
}

// The twelve parameters of `node`, as attributes a1="..." or child elements <a1>...</a1>.
// A region may hold one <std> child with the same layout; `std_dev` receives it; and
// <point> children (its reference neutral), which `reference` receives.
FdtParameters read_parameters(const XmlInput& xml, pugi::xml_node node, std::optional<FdtParameters>* std_dev,
                              RegionReference* reference) {
  std::array<std::optional<double>, quadratic_parameter_count> values;
  const auto store = [&](pugi::xml_node at, std::string_view name, double value) {
    const auto index = parameter_index(name);
    if (!index) xml.fail(at, fmt::format("unknown parameter \"{}\" (expected a1..a6, b1..b6)", name));
    if (values[*index]) xml.fail(at, fmt::format("parameter {} is given twice", name));
    values[*index] = value;
  };
  for (pugi::xml_attribute attribute : node.attributes()) {
    const std::string_view name = attribute.name();
    if (std_dev && name == "number") continue;
    if (!parameter_index(name)) xml.fail(node, fmt::format("unknown attribute \"{}\"", name));
    store(node, name, xml.number(node, attribute.name()));
  }
  for (pugi::xml_node child : node.children()) {
    if (!is_blank_text(child)) xml.fail(node, fmt::format("unexpected text \"{}\"", trim(child.value())));
    if (child.type() != pugi::node_element) continue;
    const std::string_view name = child.name();
    if (std_dev && name == "std") {
      if (*std_dev) xml.fail(child, "a second <std> in one region");
      *std_dev = read_parameters(xml, child, nullptr, nullptr);
      continue;
    }
    if (reference && name == "point") {
      reference->push_back(read_reference_point(xml, child, *reference));
      continue;
    }
    if (!parameter_index(name))
      xml.fail(child, std_dev ? "unknown element (expected a1..b6, <std> or <point>)" : "unknown element (expected a1..b6)");
    const std::string_view text = trim(child.child_value());
    const auto value = parse_double(text);
    if (!value) xml.fail(child, fmt::format("\"{}\" is not a number", text));
    store(child, name, *value);
  }
  FdtParameters parameters;
  for (int j = 0; j < quadratic_parameter_count; ++j) {
    if (!values[j]) xml.fail(node, fmt::format("parameter {} is missing", quadratic_parameter_names[j]));
    parameters[j] = *values[j];
  }
  return parameters;
}

// The text of an element that holds text only (<licence>, <note>, <source>), trimmed.
std::string element_text(const XmlInput& xml, pugi::xml_node node) {
  std::string text;
  for (pugi::xml_node child : node.children()) {
    if (child.type() == pugi::node_element) xml.fail(child, fmt::format("<{}> holds text only", node.name()));
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) text += child.value();
  }
  return std::string(trim(text));
}

FdtSource read_source(const XmlInput& xml, pugi::xml_node node, const std::vector<FdtSource>& earlier) {
  FdtSource source;
  for (pugi::xml_attribute attribute : node.attributes()) {
    const std::string_view name = attribute.name();
    if (name == "id") source.id = attribute.value();
    else if (name == "kind") source.kind = attribute.value();
    else if (name == "label") source.label = attribute.value();
    else if (name == "origin") source.origin = attribute.value();
    else if (name == "licence") source.licence = attribute.value();
    else if (name == "subjects") {
      source.subjects = xml.integer(node, "subjects");
      if (*source.subjects < 1) xml.fail(node, fmt::format("subject count {} is below 1", *source.subjects));
    } else if (name == "distance") {
      source.distance = xml.number(node, "distance");
      if (!(*source.distance >= 0 && *source.distance <= 1))
        xml.fail(node, fmt::format("distance {} is outside 0..1", *source.distance));
    } else {
      xml.fail(node, fmt::format("unknown attribute \"{}\" (expected id, kind, label, subjects, origin, licence, distance)", name));
    }
  }
  if (source.id.empty()) xml.fail(node, "a <source> needs a non-empty id");
  for (const FdtSource& other : earlier)
    if (other.id == source.id) xml.fail(node, fmt::format("source \"{}\" is listed twice", source.id));
  source.detail = element_text(xml, node);
  return source;
}

void set_parameters(pugi::xml_node node, const FdtParameters& values, NumberStyle style) {
  for (int j = 0; j < quadratic_parameter_count; ++j)
    node.append_attribute(quadratic_parameter_names[j].data()).set_value(format_number(values[j], style).c_str());
}

}  // namespace

Fdt parse_fdt_xml(std::string_view text, const std::string& file) {
  const XmlInput xml(text, file);
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "fdt") xml.fail(root, "the root element must be <fdt>");
  const std::string_view version = xml.text(root, "version");
  const std::optional<int> version_number = parse_int(version);
  if (!version_number || *version_number < 1 || *version_number > fdt_format_version)
    xml.fail(root, fmt::format("version \"{}\" is not supported (this build reads versions 1 to {})", version,
                               fdt_format_version));
  // What version 2 added: refused in a version 1 file, whose readers would not know it.
  const auto require_provenance = [&](pugi::xml_node at, std::string_view what) {
    if (*version_number < 2) xml.fail(at, fmt::format("{} needs version 2 (this file says version 1)", what));
  };
  for (pugi::xml_attribute attribute : root.attributes()) {
    const std::string_view name = attribute.name();
    if (name == "points") require_provenance(root, "the attribute points");
    else if (name != "version" && name != "expression" && name != "subjects")
      xml.fail(root, fmt::format("unknown attribute \"{}\"", name));
  }
  std::string expression(xml.text(root, "expression"));
  std::optional<int> subjects;
  if (root.attribute("subjects")) subjects = xml.integer(root, "subjects");
  std::optional<FittedPoints> points;
  if (root.attribute("points")) {
    points = parse_enum<FittedPoints>(root.attribute("points").value());
    if (!points) xml.fail(root, fmt::format("points \"{}\" is neither \"fap\" nor \"dense\"", root.attribute("points").value()));
  }

  FdtBuilder builder(file);
  std::array<RegionReference, region_count> references;
  std::vector<FdtSource> sources;
  std::string licence, note;
  for (pugi::xml_node child : root.children()) {
    if (!is_blank_text(child)) xml.fail(root, fmt::format("unexpected text \"{}\"", trim(child.value())));
    if (child.type() != pugi::node_element) continue;
    const std::string_view name = child.name();
    if (name == "source") {
      require_provenance(child, "<source>");
      sources.push_back(read_source(xml, child, sources));
    } else if (name == "licence" || name == "note") {
      require_provenance(child, fmt::format("<{}>", name));
      std::string& target = name == "licence" ? licence : note;
      if (!target.empty()) xml.fail(child, fmt::format("a second <{}>", name));
      target = element_text(xml, child);
    } else if (name == "region") {
      const int number = xml.integer(child, "number");
      std::optional<FdtParameters> std_dev;
      RegionReference reference;
      const FdtParameters parameters = read_parameters(xml, child, &std_dev, &reference);
      if (!reference.empty() && *version_number < 3)
        xml.fail(child.child("point"), fmt::format("<point> needs version 3 (this file says version {})", *version_number));
      builder.add(number, parameters, std_dev, xml.where(child));
      if (number >= 1 && number <= region_count) references[std::size_t(number - 1)] = std::move(reference);
    } else {
      xml.fail(child, *version_number < 2 ? "unknown element (expected <region>)"
                                          : "unknown element (expected <region>, <source>, <licence> or <note>)");
    }
  }
  Fdt table = builder.finish(std::move(expression), subjects, xml.where(root));
  table.points = points;
  table.sources = std::move(sources);
  table.licence = std::move(licence);
  table.note = std::move(note);
  table.reference = std::move(references);
  return table;
}

std::string format_fdt_xml(const Fdt& table) {
  pugi::xml_document document;
  pugi::xml_node declaration = document.append_child(pugi::node_declaration);
  declaration.append_attribute("version").set_value("1.0");
  declaration.append_attribute("encoding").set_value("UTF-8");
  pugi::xml_node root = document.append_child("fdt");
  root.append_attribute("version").set_value(has_reference(table) ? 3 : has_provenance(table) ? 2 : 1);
  root.append_attribute("expression").set_value(table.expression.c_str());
  if (table.subjects) root.append_attribute("subjects").set_value(*table.subjects);
  if (table.points) root.append_attribute("points").set_value(std::string(to_string(*table.points)).c_str());
  for (const FdtSource& source : table.sources) {
    pugi::xml_node node = root.append_child("source");
    node.append_attribute("id").set_value(source.id.c_str());
    const auto optional_attribute = [&](const char* name, const std::string& value) {
      if (!value.empty()) node.append_attribute(name).set_value(value.c_str());
    };
    optional_attribute("kind", source.kind);
    optional_attribute("label", source.label);
    if (source.subjects) node.append_attribute("subjects").set_value(*source.subjects);
    optional_attribute("origin", source.origin);
    optional_attribute("licence", source.licence);
    if (source.distance) node.append_attribute("distance").set_value(fmt::format("{}", *source.distance).c_str());
    if (!source.detail.empty()) node.text().set(source.detail.c_str());
  }
  if (!table.licence.empty()) root.append_child("licence").text().set(table.licence.c_str());
  if (!table.note.empty()) root.append_child("note").text().set(table.note.c_str());

  const NumberStyle style = lossless_style(all_parameters(table));
  const NumberStyle std_style = lossless_style(all_std(table));
  for (int k = 0; k < region_count; ++k) {
    pugi::xml_node region = root.append_child("region");
    region.append_attribute("number").set_value(k + 1);
    set_parameters(region, table.regions[k].parameters(), style);
    if (table.std_dev) set_parameters(region.append_child("std"), (*table.std_dev)[k], std_style);
    for (const ReferencePoint& point : table.reference[std::size_t(k)]) {
      pugi::xml_node node = region.append_child("point");
      node.append_attribute("name").set_value(point.name.c_str());
      node.append_attribute("x").set_value(format_number(point.position.x, NumberStyle{}).c_str());
      node.append_attribute("y").set_value(format_number(point.position.y, NumberStyle{}).c_str());
    }
  }
  std::ostringstream out;
  document.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace fapkit::detail
