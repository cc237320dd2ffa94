#include "fapkit/expressions/greta_lexicon.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/text_input.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit {

namespace {

using detail::XmlInput;

constexpr int first_low_level_fap = 3;

void skipped(const XmlInput& xml, pugi::xml_node node, const WarningSink& warnings) {
  if (warnings)
    warnings({"W-LEXICON-SKIPPED", xml.where(node), fmt::format("<{}> skipped: Greta reads no such element here", node.name())});
}

// The root's elements named `entry`; others are skipped as Greta skips them.
template <class Read>
void for_each_entry(const XmlInput& xml, const char* entry, const WarningSink& warnings, Read&& read) {
  const pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) != "facelibrary") xml.fail(root, "the root element must be <facelibrary>");
  for (pugi::xml_node child : root.children()) {
    if (child.type() != pugi::node_element) continue;
    if (std::string_view(child.name()) == entry) read(child);
    else skipped(xml, child, warnings);
  }
}

template <class Entries>
void require_new_name(const XmlInput& xml, pugi::xml_node node, const Entries& earlier, std::string_view name,
                      auto name_of) {
  for (const auto& other : earlier)
    if (name_of(other) == name)
      xml.fail(node, fmt::format("\"{}\" is defined twice (first at {})", name, to_string(other.where)));
}

LexiconSide parse_side(const XmlInput& xml, pugi::xml_node node) {
  std::string side(xml.text(node, "side"));
  std::transform(side.begin(), side.end(), side.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  if (side == "LEFT") return LexiconSide::left;
  if (side == "RIGHT") return LexiconSide::right;
  if (side == "BOTH") return LexiconSide::both;
  xml.fail(node, fmt::format("side=\"{}\" is not LEFT, RIGHT or BOTH", node.attribute("side").value()));
}

bool acts_on(LexiconSide action, Side side) {
  return action == LexiconSide::both || (action == LexiconSide::left) == (side == Side::left);
}

// Does a FAP of this side take part when an action unit acts on `side`? Midline FAPs do on
// both sides.
bool fap_on(const FapInfo& fap, Side side) { return fap.side == Side::center || fap.side == side; }

}  // namespace

const ActionUnit* AuLexicon::find(std::string_view name) const {
  for (const ActionUnit& unit : units)
    if (unit.name == name) return &unit;
  return nullptr;
}

const LexiconExpression* FaceLexicon::find(std::string_view instance) const {
  for (const LexiconExpression& expression : expressions)
    if (expression.instance == instance) return &expression;
  return nullptr;
}

AuLexicon parse_au_lexicon(std::string_view text, const std::string& file, const WarningSink& warnings) {
  const XmlInput xml(text, file);
  AuLexicon lexicon;
  for_each_entry(xml, "actiondeclaration", warnings, [&](pugi::xml_node node) {
    ActionUnit unit{std::string(xml.text(node, "name")), {}, xml.where(node)};
    require_new_name(xml, node, lexicon.units, unit.name, [](const ActionUnit& u) -> std::string_view { return u.name; });
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      if (std::string_view(child.name()) != "fap") {
        skipped(xml, child, warnings);
        continue;
      }
      const int number = xml.integer(child, "num");
      if (number < 1 || number > fap_count) xml.fail(child, fmt::format("num={} is no FAP (1..{})", number, fap_count));
      unit.faps.push_back({number, xml.integer(child, "value")});
    }
    lexicon.units.push_back(std::move(unit));
  });
  return lexicon;
}

AuLexicon read_au_lexicon(const std::string& path, const WarningSink& warnings) {
  return parse_au_lexicon(read_file(path), path, warnings);
}

FaceLexicon parse_face_lexicon(std::string_view text, const std::string& file, const WarningSink& warnings) {
  const XmlInput xml(text, file);
  FaceLexicon lexicon;
  for_each_entry(xml, "expression", warnings, [&](pugi::xml_node node) {
    LexiconExpression expression{std::string(xml.text(node, "instance")),
                                 node.attribute("class") ? node.attribute("class").value() : "faceexp",
                                 {},
                                 xml.where(node)};
    require_new_name(xml, node, lexicon.expressions, expression.instance,
                     [](const LexiconExpression& e) -> std::string_view { return e.instance; });
    for (pugi::xml_node child : node.children()) {
      if (child.type() != pugi::node_element) continue;
      if (std::string_view(child.name()) != "action") {
        skipped(xml, child, warnings);
        continue;
      }
      LexiconAction action{std::string(xml.text(child, "name")), 1, LexiconSide::both, xml.where(child)};
      if (child.attribute("intensity")) {
        action.intensity = xml.number(child, "intensity");
        if (action.intensity < 0 || action.intensity > 1)
          xml.fail(child, fmt::format("intensity={} is outside 0..1", action.intensity));
      }
      if (child.attribute("side")) action.side = parse_side(xml, child);
      expression.actions.push_back(std::move(action));
    }
    lexicon.expressions.push_back(std::move(expression));
  });
  return lexicon;
}

FaceLexicon read_face_lexicon(const std::string& path, const WarningSink& warnings) {
  return parse_face_lexicon(read_file(path), path, warnings);
}

ChainedExpression chain_expression(const LexiconExpression& expression, const AuLexicon& units) {
  // Per FAP, the largest and the smallest contribution seen.
  std::array<std::optional<int>, fap_count + 1> largest, smallest;
  ChainedExpression chained;
  for (const LexiconAction& action : expression.actions) {
    const ActionUnit* unit = units.find(action.unit);
    if (!unit) {
      if (std::find(chained.missing_units.begin(), chained.missing_units.end(), action.unit) == chained.missing_units.end())
        chained.missing_units.push_back(action.unit);
      continue;
    }
    for (Side side : {Side::right, Side::left}) {
      if (!acts_on(action.side, side)) continue;
      for (const ActionUnitFap& item : unit->faps) {
        if (!fap_on(fap_info(item.fap), side)) continue;
        const int value = static_cast<int>(std::trunc(item.value * action.intensity));
        auto& high = largest[std::size_t(item.fap)];
        auto& low = smallest[std::size_t(item.fap)];
        if (!high || *high < value) high = value;
        if (!low || *low > value) low = value;
      }
    }
  }
  FapFrame& frame = chained.frame;
  for (int fap = first_low_level_fap; fap <= fap_count; ++fap) {
    const auto& high = largest[std::size_t(fap)];
    const auto& low = smallest[std::size_t(fap)];
    int value = 0;
    if (high) value = *low >= 0 ? *high : *high <= 0 ? *low : *high + *low;
    frame.set(fap, value);
  }
  return chained;
}

}  // namespace fapkit
