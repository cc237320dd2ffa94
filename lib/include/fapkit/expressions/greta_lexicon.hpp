#pragma once
// Greta's facial lexicons and how Greta chains them into FAP values (docs/greta-lexicons.md).
//
//   AU lexicon (aulibrary.xml): each action unit at full intensity as FAP values,
//     <facelibrary><actiondeclaration name="AU12"><fap num="53" value="150"/>...
//     num is the MPEG-4 FAP number, value an integer FAP value.
//   Expression lexicon (facelibrary.xml): each expression as action units,
//     <facelibrary><expression class="faceexp" instance="joy">
//                    <action name="AU6" intensity="0.8" side="LEFT"/>...
//     intensity 0..1 (default 1), side LEFT, RIGHT or BOTH (default BOTH), class free text.
//
// Chaining follows Greta's SimpleAUPerformer: every action unit contributes, on each side it
// acts on, trunc(value x intensity) to each of its FAPs of that side (midline FAPs count on
// both sides); per FAP the largest contribution wins when all are >= 0, the most negative when
// all are <= 0, and their sum when there are both. FAPs no action unit sets stay 0: an
// expression leaves the rest of the face neutral.
//
// Readers refuse what Greta could not read (a FAP number that is no FAP, a value that is no
// integer, an intensity outside 0..1, an unknown side, a name given twice) with ParseError at
// file:line:column. Elements Greta skips (other children of the root, other children of an
// entry) are skipped with a warning W-LEXICON-SKIPPED.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

struct ActionUnitFap {
  int fap = 0;    // 1..68
  int value = 0;  // at full intensity
};

struct ActionUnit {
  std::string name;  // "AU12"
  std::vector<ActionUnitFap> faps;
  SourceLocation where;
};

struct AuLexicon {
  std::vector<ActionUnit> units;  // in file order
  const ActionUnit* find(std::string_view name) const;
};

enum class LexiconSide { both, left, right };

struct LexiconAction {
  std::string unit;  // an action unit's name
  double intensity = 1;
  LexiconSide side = LexiconSide::both;
  SourceLocation where;
};

struct LexiconExpression {
  std::string instance;  // "joy"
  std::string type;      // the class attribute ("faceexp" when absent)
  std::vector<LexiconAction> actions;
  SourceLocation where;
};

struct FaceLexicon {
  std::vector<LexiconExpression> expressions;  // in file order
  const LexiconExpression* find(std::string_view instance) const;
};

AuLexicon parse_au_lexicon(std::string_view text, const std::string& file, const WarningSink& warnings = {});
AuLexicon read_au_lexicon(const std::string& path, const WarningSink& warnings = {});
FaceLexicon parse_face_lexicon(std::string_view text, const std::string& file, const WarningSink& warnings = {});
FaceLexicon read_face_lexicon(const std::string& path, const WarningSink& warnings = {});

struct ChainedExpression {
  // Every FAP 3..68 set: the chained values, 0 where no action unit moves the FAP.
  FapFrame frame;
  // Action units the expression names that the AU lexicon lacks (Greta skips them too).
  std::vector<std::string> missing_units;
};
ChainedExpression chain_expression(const LexiconExpression& expression, const AuLexicon& units);

}  // namespace fapkit
