#pragma once
// The second-degree "rubber-sheet" map of the quadratic deformation model and its
// least-squares fit from point pairs:
//   x' = a1 x² + a2 xy + a3 y² + a4 x + a5 y + a6
//   y' = b1 x² + b2 xy + b3 y² + b4 x + b5 y + b6
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "fapkit/core/geometry.hpp"
#include "fapkit/model/fit_limits.hpp"

namespace fapkit {

inline constexpr int quadratic_parameter_count = 12;
// The order of QuadraticMap::parameters(): a1..a6, b1..b6.
inline constexpr std::array<std::string_view, quadratic_parameter_count> quadratic_parameter_names{
    "a1", "a2", "a3", "a4", "a5", "a6", "b1", "b2", "b3", "b4", "b5", "b6"};

struct QuadraticMap {
  // Default-constructed, the map is the identity.
  std::array<double, 6> a{0, 0, 0, 1, 0, 0};
  std::array<double, 6> b{0, 0, 0, 0, 1, 0};

  static QuadraticMap identity() { return {}; }
  static QuadraticMap from_parameters(const std::array<double, quadratic_parameter_count>& parameters);
  std::array<double, quadratic_parameter_count> parameters() const;

  Vec2 apply(Vec2 point) const;
  std::vector<Vec2> apply(std::span<const Vec2> points) const;
  // Allocation-free form; out.size() must equal points.size() (InvalidArgument otherwise).
  void apply(std::span<const Vec2> points, std::span<Vec2> out) const;
  // apply(point) - point, computed from P - P_identity so that it stays exact near identity.
  Vec2 displacement(Vec2 point) const;

  // P_identity + t (P - P_identity): every displacement is t times this map's.
  QuadraticMap blend(double t) const;
  // The same deformation seen in a mirror x -> -x (left and right sides of a face swap).
  QuadraticMap mirror() const;
  // Euclidean norm of P - P_identity over the 12 parameters.
  double distance_from_identity() const;

  friend bool operator==(const QuadraticMap&, const QuadraticMap&) = default;
};

// The model a fit settled on, from the number and spread of the source points:
// 0 points identity, 1 translation, 2 similarity, 4+ points along one line (their spread across
// their principal axis below FitOptions::line_spread of the spread along it) line, other 3-5
// affine, 6+ quadratic; where the points cannot determine that model (on one conic),
// minimum_norm: the quadratic least-squares solution nearest the identity.
//
// line: the points fix how the motion varies along the line and nothing across it: d(p) = f(s),
// s = u . (p - c) the position along the line (u its direction, c the centre), f a quadratic
// fitted by least squares. A point off the line moves as the line does at its foot: nothing
// grows across the line.
enum class FitModel { identity, translation, similarity, line, affine, quadratic, minimum_norm };
std::string_view to_string(FitModel model);

struct FitOptions {
  // Singular values below rank_tolerance * largest count as zero (centred, scaled frame).
  double rank_tolerance = 1e-10;
  // When set, singular values below largest / max_condition are dropped as well, which
  // bounds |P - P_identity| on badly conditioned point sets at the cost of some residual.
  std::optional<double> max_condition;
  // A quadratic fit's second-order terms are pulled toward the affine least-squares map by a
  // ridge whose weight leave-one-point-out cross-validation chooses for each fit: the weight
  // whose fits, each made without one of the points, predict the left-out points best
  // (PRESS). Noise-free quadratic motion keeps a zero ridge; noise and too few points for the
  // terms damp them. Six points determine the quadratic exactly and leave nothing to judge
  // by: cross-validation takes seven or more (a FAP frame's six lip points stay exact).
  bool cross_validate = true;
  // See FitModel::line; unset: the ladder goes by point count alone.
  std::optional<double> line_spread = default_line_spread;
  // When set, a fit whose Jacobian determinant falls below this bound somewhere in the convex
  // hull of its source points (it folds, or nearly, between them) is made to keep it: a
  // quadratic map's second-order terms are damped, by the least damping that lifts it to the
  // bound; where even the affine limit stays below (the points themselves turn over), its
  // linear part is blended toward the similarity of the points (or the identity) by the least
  // share that does. The points then move a little less exactly, and the region is not
  // turned inside out.
  std::optional<double> min_jacobian = default_min_jacobian;

  // The paper's plain least squares: models by point count, no ridge, no fold bound (the
  // rank tolerance and condition bound as given).
  FitOptions exact() const;
};

// Throws InvalidArgument for options out of range (what QuadraticFitter refuses), so that a
// user of many fitters can refuse them before making any.
void check_fit_options(const FitOptions& options);

struct FitResult {
  QuadraticMap map;
  FitModel model = FitModel::identity;
  std::size_t points = 0;
  // Numerical rank of the n x 6 quadratic design matrix in the centred, scaled frame
  // (0..6), whatever model was used.
  int rank = 0;
  // Largest over smallest kept singular value of the design the model solved (1 for
  // identity, translation and similarity).
  double condition = 1;
  double rms_residual = 0;    // sqrt((G_x + G_y) / points)
  double sum_of_squares = 0;  // G_x + G_y of the paper, for the returned map
  bool bounded = false;       // max_condition dropped singular values above the rank tolerance
  // Smallest Jacobian determinant of the map over the convex hull of the source points.
  double min_jacobian = 1;
  // The ridge cross-validation chose, relative to the design's mean squared monomial (0: none
  // or plain least squares).
  double ridge = 0;
  // The damping min_jacobian called for beyond the ridge, relative likewise (0: none); for the
  // line model, the share (0..1] of the way from its quadratic to its first-order fit.
  double damping = 0;
  // The share of the linear part min_jacobian moved toward the similarity or the identity,
  // where damping could not keep the bound (0: none).
  double unfolding = 0;
  // True when the fold bound changed the fit (damping or unfolding).
  bool fold_limited() const { return damping > 0 || unfolding > 0; }
};

// Fits many target point sets against one fixed source (neutral) point set. The
// factorisation is done once here; fit() then costs O(n) and allocates nothing.
class QuadraticFitter {
 public:
  // Throws InvalidArgument on non-finite points or options.
  explicit QuadraticFitter(std::span<const Vec2> sources, const FitOptions& options = {});

  // targets[i] is where sources[i] went. Throws InvalidArgument on a size mismatch or
  // non-finite points.
  FitResult fit(std::span<const Vec2> targets) const;

  // The fitted map alone (min_jacobian enforced when set): no residual, no checks of the
  // targets beyond their count (debug builds assert it). For bulk work whose targets are
  // known to be finite.
  QuadraticMap solve(std::span<const Vec2> targets) const;

  std::size_t size() const { return sources_.size(); }
  FitModel model() const { return model_; }
  int rank() const { return rank_; }
  double condition() const { return condition_; }
  bool bounded() const { return bounded_; }

 private:
  // The map of the factorisation, min_jacobian aside.
  QuadraticMap least_squares(std::span<const Vec2> targets) const;
  // The ridge leave-one-point-out cross-validation chooses for these targets: its step on the
  // ladder of ridges tried (-1: none) and its value.
  struct Ridge {
    int step = -1;
    double value = 0;
  };
  Ridge cross_validated_ridge(std::span<const Vec2> targets) const;
  // The damped solves' right-hand side (6 x 2, column-major): the scaled monomials times the
  // displacements; the same for every damping of one target set.
  using RightSide = std::array<double, 12>;
  RightSide right_side(std::span<const Vec2> targets) const;
  // The least-squares map with the second-order terms damped by `damping`; by a ridge of the
  // ladder, with that ridge's factorisation, made once.
  QuadraticMap damped(const RightSide& right, double damping) const;
  QuadraticMap damped(const RightSide& right, const Ridge& ridge) const;
  struct Solution {
    QuadraticMap map;
    double ridge = 0, damping = 0, unfolding = 0;
  };
  // The map with the cross-validated ridge and the fold bound, as the options ask.
  Solution solve_regularised(std::span<const Vec2> targets) const;
  // Lifts a fit that folds to the bound by more damping (from `ridge` on).
  Solution lift_by_damping(std::span<const Vec2> targets, Solution start) const;
  // A line model's map from per-point coefficient weights (line_weights_ or line_linear_weights_).
  QuadraticMap line_fit(std::span<const Vec2> targets, const std::vector<std::array<double, 3>>& weights) const;
  // Lifts a line fit that folds to the bound by blending it toward the line's first-order fit.
  Solution lift_line(std::span<const Vec2> targets, Solution start) const;
  // Blends the linear part toward the points' similarity (or the identity) until the bound holds.
  Solution unfold_linear_part(std::span<const Vec2> targets, Solution start) const;

  std::vector<Vec2> sources_;
  std::vector<Vec2> hull_;  // convex hull of the sources, where folds are looked for
  std::optional<double> min_jacobian_;
  // The sources' monomials in the centred, scaled frame (quadratic and minimum-norm models),
  // and that frame, for the damped solve.
  std::vector<std::array<double, 6>> scaled_monomials_;
  Vec2 centre_;
  double scale_ = 1;
  double mean_square_ = 1;  // the design's mean squared monomial, the unit of ridge and damping
  // Leave-one-point-out cross-validation of the ridge (quadratic models): the affine columns'
  // orthonormal basis and the SVD of the second-order columns projected off them, per point.
  bool cross_validate_ = false;
  std::vector<std::array<double, 3>> affine_basis_, second_order_u_;
  std::array<double, 3> second_order_sigma_{};
  // What the fits of every target set share and depend on the sources alone (the damped
  // solves' normal matrix, each ridge's leverages and factorisation), made once here; shared
  // by copies, never changed. Defined in the source file: it holds Eigen's types.
  struct Shared;
  std::shared_ptr<const Shared> shared_;
  // The line model: the line's direction, the sources' spread along it, and each source's share
  // in the coefficients of d = c0 + c1 s + c2 s^2.
  Vec2 line_direction_;
  double line_scale_ = 1;
  std::vector<std::array<double, 3>> line_weights_, line_linear_weights_;
  // weights_[i][k]: the share of point i's displacement in coefficient k of P - P_identity
  // (the same for x and y). Unused by the similarity model, which mixes x and y.
  std::vector<std::array<double, 6>> weights_;
  FitModel model_ = FitModel::identity;
  int rank_ = 0;
  double condition_ = 1;
  bool bounded_ = false;
};

// One-shot fit: QuadraticFitter(from, options).fit(to).
FitResult fit_quadratic_map(std::span<const Vec2> from, std::span<const Vec2> to, const FitOptions& options = {});

}  // namespace fapkit
