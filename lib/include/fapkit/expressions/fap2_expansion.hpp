#pragma once
// FAP 2 (expression) as low-level FAPs, from an expression library (docs/expressions.md).
//
// A frame that carries FAP 2 gets, in place of it, the FAP values of
//   (intensity1 / 63) x table(select1) + (intensity2 / 63) x table(select2)
// on the face, with the MPEG-4 numbering 1 joy, 2 sadness, 3 anger, 4 fear, 5 disgust,
// 6 surprise (0 neutral: no table). Each table is blended toward identity by its weight and the
// two add, as Xface renders FAP 2 (neutral + e1 x i1/63 + e2 x i2/63); the FAP values are exactly
// the blend's (fdt_to_fap.hpp). Every FAP the tables give is then set, 0 where they do not move
// it, so that a frame of FAP 2 neutral returns the face to neutral under "hold" players.
// FAP 2 as one value v (Greta writes one integer; the standard gives no one-value form) is read
// as select1 = v at full intensity 63, with no second expression.
//
// Where the frame also sets a low-level FAP that the expression sets, `combine` decides:
//   add (default): the two add. Both are displacements from the neutral face, so their sum is
//     the expression with the frame's own motion on top, which is what a speech track over an
//     expression needs (a lip-sync track sets every lip FAP in every frame, even at 0: letting
//     it win would take the expression off the mouth; letting the expression win, as Xface
//     does, would silence the speech).
//   frame: the frame's own value wins.   expression: the expression's value wins.
// Values the expression set are rounded as a .fap file carries them (negative values of
// unidirectional FAPs become 0); the frame's other values stay as written. FAP 1 (viseme)
// stays: no viseme table exists.
#include <array>
#include <optional>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/enum_names.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/library.hpp"

namespace fapkit {

enum class ExpressionCombine { add, frame, expression };
inline constexpr EnumName<ExpressionCombine> expression_combine_names[] = {
    {ExpressionCombine::add, "add"}, {ExpressionCombine::frame, "frame"}, {ExpressionCombine::expression, "expression"}};
constexpr std::span<const EnumName<ExpressionCombine>> enum_names(ExpressionCombine) { return expression_combine_names; }

class Fap2Expander {
 public:
  // The FAP values of each of the six the library has are computed here; a library needs only
  // the expressions a stream selects. Thread-safe (nothing changes after construction).
  Fap2Expander(const ExpressionLibrary& library, const FdtToFapConverter& converter,
               ExpressionCombine combine = ExpressionCombine::add);

  // True when the frame carries FAP 2 (the record or one value).
  static bool carries_fap2(const FapFrame& frame) { return frame.has(2); }

  // The frame with FAP 2 replaced; a frame without FAP 2 is returned as it is. Throws
  // ParseError at `where` for a record out of range (select 0..6, intensity 0..63, init_face
  // and def 0/1, a one-value FAP 2 that is no whole number 0..6) and InvalidArgument at `where`
  // when the library has no table for a selected expression.
  FapFrame expand(const FapFrame& frame, const SourceLocation& where) const;

 private:
  const FapFrame& apex(int select, const SourceLocation& where) const;

  std::string library_origin_, library_names_;  // for messages
  ExpressionCombine combine_;
  FapFrame zero_;  // every FAP the converter gives, at 0
  std::array<std::optional<FapFrame>, 7> apex_;  // by expression_select; empty: not in the library
};

}  // namespace fapkit
