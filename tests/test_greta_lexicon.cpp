// Greta's AU and expression lexicons, and the chaining rule of Greta's SimpleAUPerformer.
#include <string>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/expressions/greta_lexicon.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

const std::string units_xml = R"(<?xml version="1.0"?>
<facelibrary>
  <actiondeclaration name="AU1">
    <fap num="31" value="370"/>
    <fap num="32" value="370"/>
  </actiondeclaration>
  <actiondeclaration name="AU4">
    <fap num="31" value="-195"/>
    <fap num="32" value="-195"/>
    <fap num="37" value="150"/>
  </actiondeclaration>
  <actiondeclaration name="AU12">
    <fap num="59" value="301"/>
    <fap num="60" value="300"/>
    <fap num="3" value="-10"/>
  </actiondeclaration>
  <actiondeclaration name="AU26">
    <fap num="3" value="220"/>
    <fap num="59" value="100"/>
  </actiondeclaration>
</facelibrary>
)";

const std::string expressions_xml = R"(<facelibrary>
  <expression class="faceexp" instance="sad-ish">
    <action name="AU1"/>
    <action name="AU4" intensity="0.5"/>
  </expression>
  <expression instance="half-smile">
    <action name="AU12" intensity="0.5" side="LEFT"/>
    <action name="AU26" intensity="0.25"/>
    <action name="AU9"/>
  </expression>
</facelibrary>
)";

}  // namespace

TEST_CASE("Greta's chaining: largest positive, most negative, their sum when both, trunc(value x intensity)") {
  const AuLexicon units = parse_au_lexicon(units_xml, "aulibrary.xml");
  const FaceLexicon lexicon = parse_face_lexicon(expressions_xml, "facelibrary.xml");
  REQUIRE(units.units.size() == 4);
  REQUIRE(lexicon.expressions.size() == 2);
  CHECK(lexicon.expressions[1].type == "faceexp");  // class defaults as Greta's reader does
  CHECK(lexicon.expressions[0].actions[0].intensity == 1.0);
  CHECK(lexicon.expressions[1].actions[0].side == LexiconSide::left);
  CHECK(units.find("AU12")->faps.size() == 3);
  CHECK(units.find("AU9") == nullptr);

  // AU1 raises the inner brows by 370, AU4 at 0.5 lowers them by trunc(-97.5) = -97: both signs, so
  // the sum 273; squeeze 37 only from AU4: trunc(75) = 75.
  const ChainedExpression sad = chain_expression(lexicon.expressions[0], units);
  CHECK(sad.missing_units.empty());
  CHECK(sad.frame.value(31) == 273);
  CHECK(sad.frame.value(32) == 273);
  CHECK(sad.frame.value(37) == 75);
  for (int fap = 3; fap <= fap_count; ++fap) CHECK(sad.frame.has(fap));  // the rest of the face neutral: 0
  CHECK(sad.frame.value(59) == 0);
  CHECK_FALSE(sad.frame.has(1));
  CHECK_FALSE(sad.frame.has(2));

  // AU12 on the left side only: 59 (raise_l_cornerlip_o) gets trunc(150.5) = 150 and AU26's
  // trunc(25) = 25: the larger, 150; 60 is the right side: only... nothing (AU26 has no 60).
  // open_jaw (3) is on the midline, so the left-only AU12 still gives trunc(-5) = -5 there, and
  // AU26 gives trunc(55) = 55: the sum 50. AU9 is not in the AU lexicon.
  const ChainedExpression smile = chain_expression(lexicon.expressions[1], units);
  CHECK(smile.frame.value(59) == 150);
  CHECK(smile.frame.value(60) == 0);
  CHECK(smile.frame.value(3) == 50);
  CHECK(smile.missing_units == std::vector<std::string>{"AU9"});
}

TEST_CASE("lexicon errors name the file, line and element, elements Greta skips are warned about") {
  struct Case {
    std::string text, where, message;
  };
  const std::vector<Case> unit_cases{
      {"<facelibrary>\n<actiondeclaration name=\"AU1\">\n<fap num=\"69\" value=\"1\"/></actiondeclaration></facelibrary>",
       "aulibrary.xml:3:1", "num=69 is no FAP (1..68)"},
      {"<facelibrary>\n<actiondeclaration name=\"AU1\"><fap num=\"3\" value=\"1.5\"/></actiondeclaration></facelibrary>",
       "aulibrary.xml:2:31", "value=\"1.5\" is not an integer"},
      {"<facelibrary><actiondeclaration name=\"AU1\"/>\n<actiondeclaration name=\"AU1\"/></facelibrary>",
       "aulibrary.xml:2:1", "\"AU1\" is defined twice (first at aulibrary.xml:1:14)"},
      {"<library/>", "aulibrary.xml:1:1", "the root element must be <facelibrary>"},
      {"<facelibrary><actiondeclaration/></facelibrary>", "aulibrary.xml:1:14", "attribute name is missing"},
  };
  // Each case is refused with one ParseError located where the case says.
  const auto check_refused = [](const std::vector<Case>& cases, auto parse) {
    for (const Case& c : cases) {
      CAPTURE(c.text);
      try {
        parse(c.text);
        FAIL("accepted");
      } catch (const ParseError& error) {
        CHECK(std::string(error.what()).starts_with(c.where));
        CHECK(std::string(error.what()).find(c.message) != std::string::npos);
      }
    }
  };
  check_refused(unit_cases, [](const std::string& text) { parse_au_lexicon(text, "aulibrary.xml"); });
  const std::vector<Case> expression_cases{
      {"<facelibrary>\n<expression instance=\"x\"><action name=\"AU1\" intensity=\"1.5\"/></expression></facelibrary>",
       "facelibrary.xml:2:26", "intensity=1.5 is outside 0..1"},
      {"<facelibrary>\n<expression instance=\"x\"><action name=\"AU1\" side=\"UP\"/></expression></facelibrary>",
       "facelibrary.xml:2:26", "side=\"UP\" is not LEFT, RIGHT or BOTH"},
      {"<facelibrary><expression instance=\"x\"/><expression instance=\"x\"/></facelibrary>", "facelibrary.xml:1:40",
       "\"x\" is defined twice"},
      {"<facelibrary><expression instance=\"x\"><action intensity=\"0.5\"/></expression></facelibrary>",
       "facelibrary.xml:1:39", "attribute name is missing"},
      {"<facelibrary><expression", "facelibrary.xml:1:", "malformed XML"},
  };
  check_refused(expression_cases, [](const std::string& text) { parse_face_lexicon(text, "facelibrary.xml"); });
  std::vector<Warning> warnings;
  const FaceLexicon lexicon = parse_face_lexicon(
      "<facelibrary><comment/><expression instance=\"x\"><gaze/><action name=\"AU1\" side=\"right\"/></expression></facelibrary>",
      "facelibrary.xml", [&](const Warning& w) { warnings.push_back(w); });
  REQUIRE(warnings.size() == 2);
  CHECK(warnings[0].code == "W-LEXICON-SKIPPED");
  CHECK(to_string(warnings[1].where) == "facelibrary.xml:1:49");
  CHECK(lexicon.expressions.at(0).actions.at(0).side == LexiconSide::right);  // case-insensitive, as Greta's valueOf(upper)
}

TEST_CASE("Greta's lexicons in the corpus: 40 action units, 192 expressions, joy = AU6 + AU12, disgust lacks AU9") {
  FAPKIT_REQUIRE_CORPUS();
  const std::string folder = (corpus_dir() / "greta/extra/bin/BehaviorRealizer/BehaviorLexicon").string();
  std::vector<Warning> warnings;
  const auto sink = [&](const Warning& w) { warnings.push_back(w); };
  const AuLexicon units = read_au_lexicon(folder + "/aulibrary.xml", sink);
  const FaceLexicon lexicon = read_face_lexicon(folder + "/facelibrary.xml", sink);
  CHECK(warnings.empty());
  CHECK(units.units.size() == 40);
  CHECK(lexicon.expressions.size() == 192);
  const ChainedExpression joy = chain_expression(*lexicon.find("joy"), units);
  CHECK(joy.missing_units.empty());
  CHECK(joy.frame.value(59) == 300);  // AU12: raise_l_cornerlip_o
  CHECK(joy.frame.value(53) == 150);  // AU12: stretch_l_cornerlip_o
  CHECK(joy.frame.value(41) == 400);  // AU6: lift_l_cheek
  CHECK(joy.frame.value(39) == -50);  // AU12 +50, AU6 -100: both signs, the sum
  const ChainedExpression disgust = chain_expression(*lexicon.find("disgust"), units);
  CHECK(disgust.missing_units == std::vector<std::string>{"AU9"});
  CHECK(disgust.frame.value(59) == -350);  // AU15
}
