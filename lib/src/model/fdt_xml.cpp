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

// The twelve parameters of `node`, as attributes a1="..." or child elements <a1>...</a1>.
// A region may hold one <std> child with the same layout; `std_dev` receives it.
FdtParameters read_parameters(const XmlInput& xml, pugi::xml_node node, std::optional<FdtParameters>* std_dev) {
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
      *std_dev = read_parameters(xml, child, nullptr);
      continue;
    }
    if (!parameter_index(name)) xml.fail(child, std_dev ? "unknown element (expected a1..b6 or <std>)" : "unknown element (expected a1..b6)");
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

void set_parameters(pugi::xml_node node, const FdtParameters& values, NumberStyle style) {
  for (int j = 0; j < quadratic_parameter_count; ++j)
    node.append_attribute(quadratic_parameter_names[j].data()).set_value(format_number(values[j], style).c_str());
}

}  // namespace

Fdt parse_fdt_xml(std::string_view text, const std::string& file) {
  const XmlInput xml(text, file);
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "fdt") xml.fail(root, "the root element must be <fdt>");
  for (pugi::xml_attribute attribute : root.attributes()) {
    const std::string_view name = attribute.name();
    if (name != "version" && name != "expression" && name != "subjects")
      xml.fail(root, fmt::format("unknown attribute \"{}\"", name));
  }
  const std::string_view version = xml.text(root, "version");
  if (version != std::to_string(fdt_format_version))
    xml.fail(root, fmt::format("version \"{}\" is not supported (this build reads version {})", version,
                               fdt_format_version));
  std::string expression(xml.text(root, "expression"));
  std::optional<int> subjects;
  if (root.attribute("subjects")) subjects = xml.integer(root, "subjects");

  FdtBuilder builder(file);
  for (pugi::xml_node child : root.children()) {
    if (!is_blank_text(child)) xml.fail(root, fmt::format("unexpected text \"{}\"", trim(child.value())));
    if (child.type() != pugi::node_element) continue;
    if (std::string_view(child.name()) != "region") xml.fail(child, "unknown element (expected <region>)");
    const int number = xml.integer(child, "number");
    std::optional<FdtParameters> std_dev;
    const FdtParameters parameters = read_parameters(xml, child, &std_dev);
    builder.add(number, parameters, std_dev, xml.where(child));
  }
  return builder.finish(std::move(expression), subjects, xml.where(root));
}

std::string format_fdt_xml(const Fdt& table) {
  pugi::xml_document document;
  pugi::xml_node declaration = document.append_child(pugi::node_declaration);
  declaration.append_attribute("version").set_value("1.0");
  declaration.append_attribute("encoding").set_value("UTF-8");
  pugi::xml_node root = document.append_child("fdt");
  root.append_attribute("version").set_value(fdt_format_version);
  root.append_attribute("expression").set_value(table.expression.c_str());
  if (table.subjects) root.append_attribute("subjects").set_value(*table.subjects);

  const NumberStyle style = lossless_style(all_parameters(table));
  const NumberStyle std_style = lossless_style(all_std(table));
  for (int k = 0; k < fdt_region_count; ++k) {
    pugi::xml_node region = root.append_child("region");
    region.append_attribute("number").set_value(k + 1);
    set_parameters(region, table.regions[k].parameters(), style);
    if (table.std_dev) set_parameters(region.append_child("std"), (*table.std_dev)[k], std_style);
  }
  std::ostringstream out;
  document.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace fapkit::detail
