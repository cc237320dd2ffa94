#pragma once
// The bounds that keep deformations plausible, in one place. They differ because what they bound
// differs: one fitted map, a shipped table, a whole warp field; the model of a fit, the
// alignment of one face onto another.

namespace fapkit {

// Folding: the least Jacobian determinant a map or field keeps over where it acts (1 keeps every
// area, 0 turns skin over).

// Every fit, unless told otherwise (FitOptions::min_jacobian): a tenth keeps strong compressions,
// such as pressed lips, while refusing folds.
inline constexpr double default_min_jacobian = 0.1;
// The shipped tables on the built-in face (expressions/table_unfold.hpp): a region may shrink an
// area of the face to a quarter, not turn it over. au2fap keeps the sum of its units to it.
inline constexpr double library_min_jacobian = 0.25;
// The warp field of a shipped table on the built-in face's portrait (lib/tools/library_build):
// above the maps' own bound, because other faces place the maps otherwise (a wider mouth, a
// turned head) and the field there needs room to fold less. 0.4 is the least of 0.25, 0.4 and
// 0.5 at which every table is fold-free at intensity 1 on the built-in face and the corpus
// photograph (docs/expressions.md).
inline constexpr double field_min_jacobian = 0.4;

// Lines: when points spread too little across their principal axis (model/point_alignment.hpp)
// to say how motion varies across it.

// A fit's points whose RMS spread across the axis is below this share of their spread along it
// are a line (FitOptions::line_spread; the 68 layout's jaw-line cheeks).
inline constexpr double default_line_spread = 0.12;
// An alignment of a region onto another face's (model/region_transfer.hpp) takes an affine map
// only above this share: it fixes four parameters from a handful of points, and a badly fixed
// alignment is applied twice (there and back), so it asks for a wider spread than a fit does.
inline constexpr double least_affine_spread = 0.2;

}  // namespace fapkit
