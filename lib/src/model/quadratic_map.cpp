#include "fapkit/model/quadratic_map.hpp"

#include <cassert>

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/model/point_alignment.hpp"

namespace fapkit {

namespace {

constexpr std::array<double, 6> identity_a{0, 0, 0, 1, 0, 0};
constexpr std::array<double, 6> identity_b{0, 0, 0, 0, 1, 0};

// The monomials x², xy, y², x, y, 1 in the order of the parameters.
std::array<double, 6> monomials(Vec2 p) { return {p.x * p.x, p.x * p.y, p.y * p.y, p.x, p.y, 1.0}; }

double dot(const std::array<double, 6>& c, const std::array<double, 6>& m) {
  double sum = 0;
  for (int k = 0; k < 6; ++k) sum += c[k] * m[k];
  return sum;
}

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void require_finite(std::span<const Vec2> points, const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i])) throw InvalidArgument({}, fmt::format("{} point {} is not finite", what, i));
}

// Spread below this fraction of the points' distance from the origin is rounding noise
// after centring, so the points count as one.
constexpr double coincidence_tolerance = 1e-12;
// A line's points determine its s^2 term when the third singular value of [1 s s^2] is at least
// this share of the first (s in units of the points' spread along the line): three or more
// distinct places along it, not two clusters.
constexpr double line_curvature_tolerance = 1e-2;

struct Frame {
  Vec2 centre;
  double scale = 0;  // RMS distance from the centre
};

Frame centre_and_scale(std::span<const Vec2> points) {
  Frame frame;
  for (Vec2 p : points) frame.centre = frame.centre + p;
  frame.centre = (1.0 / static_cast<double>(points.size())) * frame.centre;
  double sum = 0;
  for (Vec2 p : points) {
    Vec2 d = p - frame.centre;
    sum += d.x * d.x + d.y * d.y;
  }
  frame.scale = std::sqrt(sum / static_cast<double>(points.size()));
  return frame;
}

bool all_coincide(const Frame& frame) {
  return frame.scale == 0 || frame.scale <= coincidence_tolerance * norm(frame.centre);
}

// Coefficients in the pupil frame from coefficients in the frame u = (x - cx) / s,
// v = (y - cy) / s, by expanding the polynomial.
Eigen::Matrix<double, 6, 6> expansion(const Frame& frame) {
  const double p = frame.centre.x, q = frame.centre.y, k = 1.0 / frame.scale, k2 = k * k;
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Zero();
  t(0, 0) = k2;
  t(1, 1) = k2;
  t(2, 2) = k2;
  t(3, 0) = -2 * p * k2, t(3, 1) = -q * k2, t(3, 3) = k;
  t(4, 1) = -p * k2, t(4, 2) = -2 * q * k2, t(4, 4) = k;
  t(5, 0) = p * p * k2, t(5, 1) = p * q * k2, t(5, 2) = q * q * k2, t(5, 3) = -p * k, t(5, 4) = -q * k, t(5, 5) = 1;
  return t;
}

struct LinearSolve {
  Eigen::MatrixXd weights;  // 6 x n: P - P_identity = weights * displacements
  int kept = 0;
  double condition = 1;
};

// Least squares for the design columns `first_column`..5 (3: affine, 0: quadratic), by SVD
// in the scaled frame, expanded to the pupil frame. Directions whose singular values fall
// below the cut are left to the pupil-frame projection that makes the answer the one
// nearest the identity.
LinearSolve solve_by_svd(const Eigen::MatrixXd& design, int first_column, const Frame& frame, double cut_ratio) {
  const int columns = 6 - first_column;
  // Full V: with fewer points than columns, the directions the points miss are needed too.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(design.rightCols(columns), Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double cut = cut_ratio * sigma(0);
  LinearSolve solve;
  while (solve.kept < sigma.size() && sigma(solve.kept) > cut) ++solve.kept;
  solve.condition = solve.kept > 0 ? sigma(0) / sigma(solve.kept - 1) : 1;

  // V embedded in the six coefficient slots, so that affine and quadratic share one path.
  Eigen::Matrix<double, 6, Eigen::Dynamic> v = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, columns);
  v.bottomRows(columns) = svd.matrixV();
  const int k = solve.kept;
  Eigen::MatrixXd scaled =
      v.leftCols(k) * sigma.head(k).cwiseInverse().asDiagonal() * svd.matrixU().leftCols(k).transpose();
  const Eigen::Matrix<double, 6, 6> t = expansion(frame);
  solve.weights = t * scaled;

  const int dropped = columns - k;
  if (dropped > 0) {
    Eigen::MatrixXd null_space = t * v.rightCols(dropped);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(null_space);
    Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(6, dropped);
    solve.weights -= basis * (basis.transpose() * solve.weights);
  }
  return solve;
}

int numerical_rank(const Eigen::MatrixXd& design, double tolerance) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(design);
  const Eigen::VectorXd& sigma = svd.singularValues();
  int rank = 0;
  while (rank < sigma.size() && sigma(rank) > tolerance * sigma(0)) ++rank;
  return rank;
}

}  // namespace

struct QuadraticFitter::Shared {
  using Normal = Eigen::Matrix<double, 6, 6>;
  // The scaled monomials' normal matrix with the tiny ridge on every term, and the expansion
  // from the scaled frame to the pupil frame.
  Normal normal = Normal::Zero(), expansion = Normal::Identity();
  // A step of the ladder of ridges cross-validation tries (the first: none).
  struct Step {
    double lambda = 0;
    bool defined = true;                          // every point's leverage stays below 1
    std::vector<double> free_squared;             // (1 - h_i)^2
    std::vector<std::array<double, 3>> shrunk_u;  // U_ik f_k
    // The damped normal matrix at this ridge, factorised when a fit first chooses it: most
    // fitters use a few of the ridges, and one-shot fits none twice.
    mutable std::once_flag factorised_once;
    mutable Eigen::LDLT<Normal> factorised;
  };
  std::deque<Step> steps;  // a deque: the once_flag does not move
  // The damped normal matrix [A + d I, B; B^T C] (A the second-order block) solved by
  // eliminating the affine block: (S + d I) x2 = r2 - B C^-1 r1 with S = A - B C^-1 B^T = Q L Q^T,
  // x1 = C^-1 r1 - C^-1 B^T x2, so that the coefficients are E [0; C^-1 r1] + W g with
  // W = E [Q; -C^-1 B^T Q] (E the expansion) and g_k = (Q^T (r2 - B C^-1 r1))_k / (L_k + d):
  // a damping costs a few products instead of a factorisation. Its rounding differs from the
  // factorisation's, so it only decides comparisons that are clear by far (lift_by_damping).
  Eigen::Matrix3d affine_inverse, second_from_affine, schur_vectors;
  Eigen::Vector3d schur_values;
  Eigen::Matrix<double, 6, 3> weights;
};

QuadraticMap QuadraticMap::from_parameters(const std::array<double, quadratic_parameter_count>& parameters) {
  QuadraticMap map;
  std::copy_n(parameters.begin(), 6, map.a.begin());
  std::copy_n(parameters.begin() + 6, 6, map.b.begin());
  return map;
}

std::array<double, quadratic_parameter_count> QuadraticMap::parameters() const {
  std::array<double, quadratic_parameter_count> parameters;
  std::copy(a.begin(), a.end(), parameters.begin());
  std::copy(b.begin(), b.end(), parameters.begin() + 6);
  return parameters;
}

Vec2 QuadraticMap::apply(Vec2 point) const {
  const auto m = monomials(point);
  return {dot(a, m), dot(b, m)};
}

std::vector<Vec2> QuadraticMap::apply(std::span<const Vec2> points) const {
  std::vector<Vec2> out(points.size());
  apply(points, out);
  return out;
}

void QuadraticMap::apply(std::span<const Vec2> points, std::span<Vec2> out) const {
  if (out.size() != points.size())
    throw InvalidArgument({}, fmt::format("apply: {} points but room for {}", points.size(), out.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = apply(points[i]);
}

Vec2 QuadraticMap::displacement(Vec2 point) const {
  // The sums over monomials() term by term, in the same order, without the array: GCC built it
  // in memory from the point's two halves and read it back in pairs, a store-to-load forwarding
  // stall that cost more than the arithmetic (half of converting a table to FAPs).
  const double x = point.x, y = point.y, xx = x * x, xy = x * y, yy = y * y;
  double dx = 0, dy = 0;
  dx += (a[0] - identity_a[0]) * xx, dy += (b[0] - identity_b[0]) * xx;
  dx += (a[1] - identity_a[1]) * xy, dy += (b[1] - identity_b[1]) * xy;
  dx += (a[2] - identity_a[2]) * yy, dy += (b[2] - identity_b[2]) * yy;
  dx += (a[3] - identity_a[3]) * x, dy += (b[3] - identity_b[3]) * x;
  dx += (a[4] - identity_a[4]) * y, dy += (b[4] - identity_b[4]) * y;
  dx += (a[5] - identity_a[5]) * 1.0, dy += (b[5] - identity_b[5]) * 1.0;
  return {dx, dy};
}

QuadraticMap QuadraticMap::blend(double t) const {
  QuadraticMap blended;
  for (int k = 0; k < 6; ++k) {
    blended.a[k] = identity_a[k] + t * (a[k] - identity_a[k]);
    blended.b[k] = identity_b[k] + t * (b[k] - identity_b[k]);
  }
  return blended;
}

QuadraticMap QuadraticMap::mirror() const {
  // x' -> -x'(-x, y): the terms odd in x keep their sign, the rest flip; y' the other way.
  constexpr std::array<double, 6> sign_a{-1, +1, -1, +1, -1, -1};
  QuadraticMap mirrored;
  for (int k = 0; k < 6; ++k) {
    mirrored.a[k] = sign_a[k] * a[k];
    mirrored.b[k] = -sign_a[k] * b[k];
  }
  return mirrored;
}

double QuadraticMap::distance_from_identity() const {
  double sum = 0;
  for (int k = 0; k < 6; ++k) {
    sum += (a[k] - identity_a[k]) * (a[k] - identity_a[k]);
    sum += (b[k] - identity_b[k]) * (b[k] - identity_b[k]);
  }
  return std::sqrt(sum);
}

std::string_view to_string(FitModel model) {
  switch (model) {
    case FitModel::identity: return "identity";
    case FitModel::translation: return "translation";
    case FitModel::similarity: return "similarity";
    case FitModel::line: return "line";
    case FitModel::affine: return "affine";
    case FitModel::quadratic: return "quadratic";
    case FitModel::minimum_norm: return "minimum_norm";
  }
  return "unknown";
}

void check_fit_options(const FitOptions& options) {
  if (!(options.rank_tolerance > 0 && options.rank_tolerance < 1))
    throw InvalidArgument({}, fmt::format("rank tolerance {} is not in (0, 1)", options.rank_tolerance));
  if (options.max_condition && !(*options.max_condition >= 1))
    throw InvalidArgument({}, fmt::format("max condition {} is below 1", *options.max_condition));
  if (options.min_jacobian && !(*options.min_jacobian >= 0 && *options.min_jacobian < 1))
    throw InvalidArgument({}, fmt::format("minimum Jacobian determinant {} is not in [0, 1)", *options.min_jacobian));
  if (options.line_spread && !(*options.line_spread >= 0 && *options.line_spread < 1))
    throw InvalidArgument({}, fmt::format("line spread {} is not in [0, 1)", *options.line_spread));
}

FitOptions FitOptions::exact() const {
  FitOptions plain = *this;
  plain.cross_validate = false;
  plain.line_spread.reset();
  plain.min_jacobian.reset();
  return plain;
}

QuadraticFitter::QuadraticFitter(std::span<const Vec2> sources, const FitOptions& options)
    : sources_(sources.begin(), sources.end()) {
  require_finite(sources, "source");
  check_fit_options(options);
  min_jacobian_ = options.min_jacobian;
  hull_ = convex_hull(sources);

  const std::size_t n = sources.size();
  if (n == 0) return;
  const Frame frame = centre_and_scale(sources);
  if (n == 1 || all_coincide(frame)) {
    model_ = FitModel::translation;
    rank_ = 1;
    weights_.assign(n, {0, 0, 0, 0, 0, 1.0 / static_cast<double>(n)});
    return;
  }

  Eigen::MatrixXd design(static_cast<Eigen::Index>(n), 6);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 scaled = (1.0 / frame.scale) * (sources[i] - frame.centre);
    const auto m = monomials(scaled);
    for (int k = 0; k < 6; ++k) design(static_cast<Eigen::Index>(i), k) = m[k];
  }
  rank_ = numerical_rank(design, options.rank_tolerance);
  centre_ = frame.centre, scale_ = frame.scale;
  if (n == 2) {
    model_ = FitModel::similarity;
    return;
  }
  // Three points fix an affine map exactly (a FAP frame's cheek: no motion is lost); from four
  // on, points along a line fix nothing across it.
  if (options.line_spread && n >= 4) {
    const auto line = principal_axis(sources, frame.centre);
    if (line.across <= *options.line_spread * line.along) {
      // Least squares of d = c0 + c1 s + c2 s^2 (s: the position along the line, in units of
      // the spread along it).
      model_ = FitModel::line;
      line_direction_ = line.direction;
      line_scale_ = line.along;
      Eigen::MatrixXd basis(static_cast<Eigen::Index>(n), 3);
      for (std::size_t i = 0; i < n; ++i) {
        const double along = dot(line_direction_, sources[i] - frame.centre) / line_scale_;
        basis(static_cast<Eigen::Index>(i), 0) = 1, basis(static_cast<Eigen::Index>(i), 1) = along;
        basis(static_cast<Eigen::Index>(i), 2) = along * along;
      }
      // Points in two clusters along the line (two brow ends) leave the s^2 term undetermined;
      // it would take huge, cancelling coefficients. The line is then fitted to first order.
      const Eigen::JacobiSVD<Eigen::MatrixXd> spread(basis);
      const bool curved = spread.singularValues()(2) > line_curvature_tolerance * spread.singularValues()(0);
      const auto weights_of = [&](int degree) {
        const Eigen::MatrixXd pseudo_inverse =
            basis.leftCols(degree + 1).completeOrthogonalDecomposition().pseudoInverse();
        std::vector<std::array<double, 3>> weights(n, {0, 0, 0});
        for (std::size_t i = 0; i < n; ++i)
          for (int k = 0; k <= degree; ++k) weights[i][std::size_t(k)] = pseudo_inverse(k, static_cast<Eigen::Index>(i));
        return weights;
      };
      line_linear_weights_ = weights_of(1);
      line_weights_ = curved ? weights_of(2) : line_linear_weights_;
      return;
    }
  }

  const double truncation = options.max_condition ? 1.0 / *options.max_condition : 0.0;
  const double cut_ratio = std::max(options.rank_tolerance, truncation);
  const auto adopt = [&](FitModel model, const LinearSolve& solve, int columns) {
    model_ = model;
    condition_ = solve.condition;
    bounded_ = solve.kept < std::min(columns, numerical_rank(design.rightCols(columns), options.rank_tolerance));
    weights_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k) weights_[i][k] = solve.weights(k, static_cast<Eigen::Index>(i));
  };

  const int affine_rank = numerical_rank(design.rightCols(3), options.rank_tolerance);
  if (n < 6 && affine_rank == 3) {
    adopt(FitModel::affine, solve_by_svd(design, 3, frame, cut_ratio), 3);
    return;
  }
  const FitModel model = rank_ == 6 ? FitModel::quadratic : FitModel::minimum_norm;
  adopt(model, solve_by_svd(design, 0, frame, cut_ratio), 6);
  mean_square_ = (design.transpose() * design).trace() / 6;
  scaled_monomials_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) scaled_monomials_[i][k] = design(static_cast<Eigen::Index>(i), k);
  auto shared = std::make_shared<Shared>();
  for (const auto& monomial : scaled_monomials_) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> m(monomial.data());
    shared->normal += m * m.transpose();
  }
  // The tiny ridge on every term keeps the system solvable where the points leave directions
  // undetermined.
  shared->normal.diagonal().array() += 1e-12 * mean_square_;
  shared->expansion = expansion(frame);
  {
    const Eigen::Matrix3d second = shared->normal.topLeftCorner<3, 3>(), mixed = shared->normal.topRightCorner<3, 3>();
    shared->affine_inverse = shared->normal.bottomRightCorner<3, 3>().inverse();
    shared->second_from_affine = mixed * shared->affine_inverse;
    const Eigen::Matrix3d schur = second - shared->second_from_affine * mixed.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (schur + schur.transpose()));
    shared->schur_vectors = eigen.eigenvectors();
    shared->schur_values = eigen.eigenvalues();
    Eigen::Matrix<double, 6, 3> stacked;
    stacked.topRows<3>() = eigen.eigenvectors();
    stacked.bottomRows<3>() = -(shared->affine_inverse * mixed.transpose()) * eigen.eigenvectors();
    shared->weights = shared->expansion * stacked;
  }
  shared_ = shared;
  // Leaving a point out of six leaves the quadratic undetermined: the points must leave a
  // residual to judge the ridge by.
  if (!options.cross_validate || affine_rank < 3 || n <= 6) return;

  // The ridge on the second-order coefficients c alone: min |D - A b - Q c|^2 + lambda |c|^2.
  // With b eliminated it is a plain ridge on Q projected off A's columns, Q_perp = U S V^T, so
  // fitted values, leverages and leave-one-out residuals are closed forms in lambda.
  cross_validate_ = true;
  const Eigen::MatrixXd affine = design.rightCols(3), second = design.leftCols(3);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(affine);
  const Eigen::MatrixXd basis = qr.householderQ() * Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(n), 3);
  const Eigen::MatrixXd projected = second - basis * (basis.transpose() * second);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(projected, Eigen::ComputeThinU);
  affine_basis_.resize(n);
  second_order_u_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      affine_basis_[i][std::size_t(k)] = basis(static_cast<Eigen::Index>(i), k);
      second_order_u_[i][std::size_t(k)] = svd.matrixU()(static_cast<Eigen::Index>(i), k);
    }
  for (int k = 0; k < 3; ++k) {
    const double sigma = svd.singularValues()(k);
    // Directions the points do not determine stay out of the fit at every ridge, as they do
    // in the plain least squares.
    second_order_sigma_[std::size_t(k)] = sigma > options.rank_tolerance * svd.singularValues()(0) ? sigma : 0;
  }
  // Leverages depend on the sources and the ridge alone: each step's are computed here once.
  // At ridge lambda, f_k = s_k^2 / (s_k^2 + lambda) and h_i = sum_k B_ik^2 + sum_k U_ik^2 f_k.
  const double top = second_order_sigma_[0] * second_order_sigma_[0];
  if (!(top > 0)) return;
  // lambda = 0, then 10^-8 .. 10^4 times the largest s^2, four steps a decade.
  constexpr int steps = 49;
  for (int index = -1; index < steps; ++index) {
    Shared::Step& step = shared->steps.emplace_back();
    step.lambda = index < 0 ? 0 : top * std::pow(10.0, -8.0 + 0.25 * index);
    std::array<double, 3> f{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double s2 = second_order_sigma_[k] * second_order_sigma_[k];
      f[k] = s2 > 0 ? s2 / (s2 + step.lambda) : 0;
    }
    step.free_squared.resize(n);
    step.shrunk_u.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double leverage = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        step.shrunk_u[i][k] = second_order_u_[i][k] * f[k];
        leverage += affine_basis_[i][k] * affine_basis_[i][k] + second_order_u_[i][k] * second_order_u_[i][k] * f[k];
      }
      const double free = 1 - leverage;
      step.defined = step.defined && free > 1e-9;
      step.free_squared[i] = free * free;
    }
  }
}

QuadraticFitter::Ridge QuadraticFitter::cross_validated_ridge(std::span<const Vec2> targets) const {
  // Per point i: D_i, its affine fit's residual e_i = D_i - sum_k B_ik w_k (w = B^T D), and
  // z = U^T D. At each ridge the fit's residual is e_i - sum_k U_ik f_k z_k, and the left-out
  // residual is the residual over 1 - h_i (the leverages: see the constructor).
  std::array<Vec2, 3> w{}, z{};
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Vec2 d = targets[i] - sources_[i];
    for (std::size_t k = 0; k < 3; ++k) {
      w[k] = w[k] + affine_basis_[i][k] * d;
      z[k] = z[k] + second_order_u_[i][k] * d;
    }
  }
  Ridge best;
  double best_lambda = 0, best_press = std::numeric_limits<double>::infinity();
  for (std::size_t index = 0; index < shared_->steps.size(); ++index) {
    const Shared::Step& step = shared_->steps[index];
    if (!step.defined) continue;
    // Ties (noise-free points) go to the smaller ridge: the plain fit where it predicts as well.
    const double to_beat = best_press * (1 - 1e-9);
    double press = 0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      Vec2 r = targets[i] - sources_[i];
      for (std::size_t k = 0; k < 3; ++k) r = r - affine_basis_[i][k] * w[k] - step.shrunk_u[i][k] * z[k];
      press += dot(r, r) / step.free_squared[i];
      // The sum only grows: once it reaches the best so far, this ridge cannot win.
      if (!(press < to_beat)) break;
    }
    if (press < to_beat) best_press = press, best_lambda = step.lambda, best.step = int(index) - 1;
  }
  best.value = best_lambda / mean_square_;
  return best;
}

QuadraticFitter::RightSide QuadraticFitter::right_side(std::span<const Vec2> targets) const {
  Eigen::Matrix<double, 6, 2> right = Eigen::Matrix<double, 6, 2>::Zero();
  for (std::size_t i = 0; i < scaled_monomials_.size(); ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> m(scaled_monomials_[i].data());
    const Vec2 d = targets[i] - sources_[i];
    right.col(0) += d.x * m;
    right.col(1) += d.y * m;
  }
  RightSide out;
  Eigen::Map<Eigen::Matrix<double, 6, 2>>(out.data()) = right;
  return out;
}

namespace {

using Normal = Eigen::Matrix<double, 6, 6>;
using Coefficients = Eigen::Matrix<double, 6, 2>;

QuadraticMap map_of(const Normal& expansion, const Coefficients& solution) {
  const Coefficients coefficients = expansion * solution;
  QuadraticMap map;
  for (int k = 0; k < 6; ++k) {
    map.a[k] = identity_a[k] + coefficients(k, 0);
    map.b[k] = identity_b[k] + coefficients(k, 1);
  }
  return map;
}

QuadraticMap damped_map(const Normal& expansion, const Eigen::LDLT<Normal>& normal, const std::array<double, 12>& right) {
  const Coefficients rhs = Eigen::Map<const Coefficients>(right.data());
  return map_of(expansion, normal.solve(rhs));
}

// normal.ldlt().solve(rhs) as Eigen 3.4 computes it (SSE2, no fused multiply-adds: this build's
// flags), operation for operation in the same order, so the same bits, without its general
// blocked kernels (which cost ten times the arithmetic at this size): the pivoted factorisation of Cholesky/LDLT.h (ldlt_inplace<Lower>::unblocked: its
// dot products summed from the first term on), then the permuted unit-lower, diagonal and
// unit-upper solves of LDLT::_solve_impl, the triangular ones as triangular_solve_matrix does
// them for 6 rows (panels of 4 and 2 rows: within a panel row by row, below it the panel's
// terms summed from 0 and subtracted at once). False, nothing solved, where a pivot is 0 or not
// finite: Eigen's own path handles those. tests/test_fit_golden.cpp pins the fits it gives.
bool eigen_ldlt_solve(Normal m, const Coefficients& rhs, Coefficients& x) {
  constexpr int n = 6;
  std::array<int, n> transpositions;
  std::array<double, n> temp;
  for (int k = 0; k < n; ++k) {
    // The largest diagonal entry of the corner, the first of equals.
    int biggest = k;
    double largest = std::abs(m(k, k));
    for (int i = k + 1; i < n; ++i)
      if (std::abs(m(i, i)) > largest) largest = std::abs(m(i, i)), biggest = i;
    transpositions[std::size_t(k)] = biggest;
    if (biggest != k) {  // the swap within the lower triangle
      for (int j = 0; j < k; ++j) std::swap(m(k, j), m(biggest, j));
      for (int i = biggest + 1; i < n; ++i) std::swap(m(i, k), m(i, biggest));
      std::swap(m(k, k), m(biggest, biggest));
      for (int i = k + 1; i < biggest; ++i) {
        const double swapped = m(i, k);
        m(i, k) = m(biggest, i);
        m(biggest, i) = swapped;
      }
    }
    if (k > 0) {
      for (int j = 0; j < k; ++j) temp[std::size_t(j)] = m(j, j) * m(k, j);
      double sum = m(k, 0) * temp[0];
      for (int j = 1; j < k; ++j) sum += m(k, j) * temp[std::size_t(j)];
      m(k, k) -= sum;
      for (int i = k + 1; i < n; ++i) {
        double row = m(i, 0) * temp[0];
        for (int j = 1; j < k; ++j) row += m(i, j) * temp[std::size_t(j)];
        m(i, k) -= row;
      }
    }
    const double pivot = m(k, k);
    if (!(std::abs(pivot) > 0) || !std::isfinite(pivot)) return false;
    for (int i = k + 1; i < n; ++i) m(i, k) /= pivot;
  }
  x = rhs;
  for (int k = 0; k < n; ++k)
    if (const int j = transpositions[std::size_t(k)]; j != k) x.row(k).swap(x.row(j));
  for (int c = 0; c < 2; ++c) {
    // L: rows 0..3, each subtracted from the later rows of the panel; rows 4 and 5 less the
    // panel's sum; then row 5 less row 4's term.
    for (int i = 0; i < 4; ++i)
      for (int r = i + 1; r < 4; ++r) x(r, c) -= x(i, c) * m(r, i);
    for (int r = 4; r < 6; ++r) {
      double sum = 0;
      for (int i = 0; i < 4; ++i) sum += m(r, i) * x(i, c);
      x(r, c) -= sum;
    }
    x(5, c) -= x(4, c) * m(5, 4);
  }
  for (int i = 0; i < n; ++i) {
    if (std::abs(m(i, i)) > std::numeric_limits<double>::min())
      x.row(i) /= m(i, i);
    else
      x.row(i).setZero();
  }
  for (int c = 0; c < 2; ++c) {
    // L^T (U(i, j) = m(j, i)): rows 5..2, each less the sum of the panel's later rows' terms;
    // rows 1 and 0 less the sum over rows 2..5; then row 0 less row 1's term (row 1 has none).
    for (int i = 5; i >= 2; --i) {
      double sum = 0;
      for (int j = i + 1; j < 6; ++j) sum += m(j, i) * x(j, c);
      x(i, c) -= sum;
    }
    for (int r = 0; r < 2; ++r) {
      double sum = 0;
      for (int j = 2; j < 6; ++j) sum += m(j, r) * x(j, c);
      x(r, c) -= sum;
    }
    // Eigen sums row 0's last panel term from 0.0, which turns a -0 product into +0.
    x(0, c) = x(0, c) - (0.0 + m(1, 0) * x(1, c));
  }
  for (int k = n - 1; k >= 0; --k)
    if (const int j = transpositions[std::size_t(k)]; j != k) x.row(k).swap(x.row(j));
  return true;
}

}  // namespace

QuadraticMap QuadraticFitter::damped(const RightSide& right, double damping) const {
  // The damping falls on x², xy, y² alone, so that strong damping tends to the affine
  // least-squares fit, not to the identity.
  Shared::Normal normal = shared_->normal;
  normal.diagonal().head<3>().array() += damping * mean_square_;
  Coefficients solution;
  if (eigen_ldlt_solve(normal, Eigen::Map<const Coefficients>(right.data()), solution))
    return map_of(shared_->expansion, solution);
  return damped_map(shared_->expansion, normal.ldlt(), right);
}

QuadraticMap QuadraticFitter::damped(const RightSide& right, const Ridge& ridge) const {
  const Shared::Step& step = shared_->steps[std::size_t(ridge.step + 1)];
  std::call_once(step.factorised_once, [&] {
    // As damped(right, ridge.value) makes it.
    Shared::Normal normal = shared_->normal;
    normal.diagonal().head<3>().array() += step.lambda / mean_square_ * mean_square_;
    step.factorised.compute(normal);
  });
  return damped_map(shared_->expansion, step.factorised, right);
}

QuadraticFitter::Solution QuadraticFitter::solve_regularised(std::span<const Vec2> targets) const {
  Solution solution;
  const Ridge ridge = cross_validate_ && !shared_->steps.empty() ? cross_validated_ridge(targets) : Ridge{};
  solution.ridge = ridge.value;
  solution.map = solution.ridge > 0 ? damped(right_side(targets), ridge) : least_squares(targets);
  if (!min_jacobian_ || sources_.size() < 2 || min_jacobian(solution.map, hull_).value >= *min_jacobian_)
    return solution;
  if (model_ == FitModel::line || !scaled_monomials_.empty()) {
    const Solution lifted = model_ == FitModel::line ? lift_line(targets, solution) : lift_by_damping(targets, solution);
    if (lifted.damping > 0) return lifted;
  }
  return unfold_linear_part(targets, solution);
}

QuadraticFitter::Solution QuadraticFitter::lift_by_damping(std::span<const Vec2> targets, Solution start) const {
  // The smallest damping (to 0.1%) above the ridge that lifts the determinant to the bound:
  // widen by decades, then bisect on a log scale. Where even the affine limit stays below it,
  // the points themselves turn over: start comes back undamped.
  const double bound = *min_jacobian_;
  constexpr double least = 1e-6, most = 1e8;
  const RightSide right = right_side(targets);
  // Whether a damping keeps the bound: by the elimination (Shared) where its determinant is
  // clear of the bound by far more than the two solves' rounding differs, otherwise (and for
  // the map returned) by the factorisation, so that the answer is the factorisation's.
  const Shared& shared = *shared_;
  const Eigen::Map<const Eigen::Matrix<double, 6, 2>> rhs(right.data());
  Eigen::Matrix<double, 6, 2> undamped = Eigen::Matrix<double, 6, 2>::Zero();
  undamped.bottomRows<3>() = shared.affine_inverse * rhs.bottomRows<3>();
  undamped = shared.expansion * undamped;
  const Eigen::Matrix<double, 3, 2> rotated =
      shared.schur_vectors.transpose() * (rhs.topRows<3>() - shared.second_from_affine * rhs.bottomRows<3>());
  constexpr double clear_by = 1e-6;
  const auto clearly_below = [&](double value) { return value < bound && std::abs(value - bound) > clear_by; };
  // The elimination's Jacobian at a point is affine in the shrink factors: written out for the
  // point that last showed a fold clearly, it shows the next damping's fold there, where there is
  // one, from a dozen products, before the map is made and the hull searched (most dampings
  // looked at fold, mostly at the same point).
  struct FoldWitness {
    bool known = false;
    // dx'/dx, dx'/dy, dy'/dx, dy'/dy at the point: the constant part, then one per shrink factor.
    std::array<std::array<double, 4>, 4> entries;
  } witness;
  const auto watch = [&](Vec2 p) {
    // The monomials' derivatives at p along x and along y (rows 0..4: x², xy, y², x, y).
    const std::array<std::array<double, 5>, 2> along{{{2 * p.x, p.y, 0, 1, 0}, {0, p.x, 2 * p.y, 0, 1}}};
    for (int column = 0; column < 2; ++column)
      for (std::size_t axis = 0; axis < 2; ++axis) {
        std::array<double, 4>& entry = witness.entries[2 * std::size_t(column) + axis];
        entry.fill(0);
        for (int row = 0; row < 5; ++row) {
          const double d = along[axis][std::size_t(row)];
          entry[0] += d * ((column == 0 ? identity_a : identity_b)[std::size_t(row)] + undamped(row, column));
          for (int k = 0; k < 3; ++k) entry[std::size_t(k) + 1] += d * shared.weights(row, k) * rotated(k, column);
        }
      }
    witness.known = true;
  };
  const auto witness_determinant = [&](const std::array<double, 3>& shrink) {
    std::array<double, 4> jacobian;
    for (std::size_t e = 0; e < 4; ++e) {
      const std::array<double, 4>& entry = witness.entries[e];
      jacobian[e] = entry[0] + entry[1] * shrink[0] + entry[2] * shrink[1] + entry[3] * shrink[2];
    }
    return jacobian[0] * jacobian[3] - jacobian[1] * jacobian[2];
  };
  std::size_t hint = 0;
  const auto holds = [&](double damping) {
    std::array<double, 3> shrink;
    for (int k = 0; k < 3; ++k) shrink[std::size_t(k)] = 1 / (shared.schur_values(k) + damping * mean_square_);
    if (witness.known && clearly_below(witness_determinant(shrink))) return false;
    // The constant terms (row 5) do not enter the Jacobian: left as the identity's.
    QuadraticMap map;
    for (int row = 0; row < 5; ++row) {
      double x = undamped(row, 0), y = undamped(row, 1);
      for (int k = 0; k < 3; ++k) {
        const double w = shared.weights(row, k) * shrink[std::size_t(k)];
        x += w * rotated(k, 0), y += w * rotated(k, 1);
      }
      map.a[std::size_t(row)] = identity_a[std::size_t(row)] + x;
      map.b[std::size_t(row)] = identity_b[std::size_t(row)] + y;
    }
    // Elsewhere, a fold clearly below the bound is usually found at the first point looked at.
    const JacobianMinimum fast = min_jacobian_unless_below(map, hull_, bound, clear_by, hint);
    if (std::abs(fast.value - bound) > clear_by) {
      if (fast.value < bound) watch(fast.where);
      return fast.value > bound;
    }
    return min_jacobian(damped(right, damping), hull_).value >= bound;
  };
  double low = start.ridge, high = std::max(least, 10 * start.ridge);
  while (!holds(high)) {
    if (high >= most) return start;
    low = high, high *= 10;
  }
  while (low > 0 && high > 1.001 * low) {
    const double middle = std::sqrt(low * high);
    (holds(middle) ? high : low) = middle;
  }
  start.map = damped(right, high);
  start.damping = high - start.ridge;
  return start;
}

QuadraticFitter::Solution QuadraticFitter::unfold_linear_part(std::span<const Vec2> targets, Solution start) const {
  const double bound = *min_jacobian_;
  // The affine limit of the fit (second-order terms dropped; a line's first-order fit): its
  // determinant is constant.
  QuadraticMap affine = model_ == FitModel::line          ? line_fit(targets, line_linear_weights_)
                        : scaled_monomials_.empty() ? start.map
                                                    : damped(right_side(targets), 1e8);
  affine.a[0] = affine.a[1] = affine.a[2] = affine.b[0] = affine.b[1] = affine.b[2] = 0;
  // The points' least-squares similarity z' = s z + h (complex numbers), about their centroid.
  const double n = static_cast<double>(sources_.size());
  Vec2 centroid, moved;
  for (std::size_t i = 0; i < sources_.size(); ++i) centroid = centroid + sources_[i], moved = moved + targets[i];
  centroid = (1 / n) * centroid, moved = (1 / n) * moved;
  const auto determinant = [](const std::array<double, 4>& m) { return m[0] * m[3] - m[1] * m[2]; };
  std::array<double, 4> goal{1, 0, 0, 1};  // the identity's linear part, row-major
  if (const auto similarity = least_squares_similarity(sources_, centroid, targets, moved);
      similarity && determinant(*similarity) >= bound)
    goal = *similarity;
  const std::array<double, 4> linear{affine.a[3], affine.a[4], affine.b[3], affine.b[4]};
  const auto blended = [&](double share) {
    std::array<double, 4> m;
    for (std::size_t k = 0; k < 4; ++k) m[k] = linear[k] + share * (goal[k] - linear[k]);
    return m;
  };
  // To the last bit: 60 halvings, as far as a double's bracket narrows.
  const double share =
      determinant(blended(0)) < bound
          ? blend_boundary([&](double middle) { return determinant(blended(middle)) >= bound; }, false, 0, 60)
          : 0;
  const auto m = blended(share);
  // The centroid keeps its least-squares motion.
  QuadraticMap map;
  map.a[3] = m[0], map.a[4] = m[1], map.b[3] = m[2], map.b[4] = m[3];
  map.a[5] = moved.x - (m[0] * centroid.x + m[1] * centroid.y);
  map.b[5] = moved.y - (m[2] * centroid.x + m[3] * centroid.y);
  start.map = map;
  start.damping = 0;
  start.unfolding = share;
  return start;
}

QuadraticMap QuadraticFitter::line_fit(std::span<const Vec2> targets,
                                       const std::vector<std::array<double, 3>>& weights) const {
  // d(p) = c0 + c1 s + c2 s^2 with s = u . (p - centre) / scale = ux' x + uy' y + s0, expanded.
  std::array<Vec2, 3> c{};
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    const Vec2 d = targets[i] - sources_[i];
    for (std::size_t k = 0; k < 3; ++k) c[k] = c[k] + weights[i][k] * d;
  }
  const Vec2 u = (1 / line_scale_) * line_direction_;
  const double s0 = -dot(u, centre_);
  const auto expand = [&](double c0, double c1, double c2, std::array<double, 6>& out) {
    out[0] += c2 * u.x * u.x, out[1] += 2 * c2 * u.x * u.y, out[2] += c2 * u.y * u.y;
    out[3] += c1 * u.x + 2 * c2 * u.x * s0, out[4] += c1 * u.y + 2 * c2 * u.y * s0;
    out[5] += c0 + c1 * s0 + c2 * s0 * s0;
  };
  QuadraticMap map;
  expand(c[0].x, c[1].x, c[2].x, map.a);
  expand(c[0].y, c[1].y, c[2].y, map.b);
  return map;
}

QuadraticFitter::Solution QuadraticFitter::lift_line(std::span<const Vec2> targets, Solution start) const {
  // The line's s^2 term blended toward its first-order fit, by the least share (to 0.1%) that
  // keeps the bound; where the first-order fit folds too, start comes back as it was.
  const double bound = *min_jacobian_;
  const QuadraticMap curved = start.map, straight = line_fit(targets, line_linear_weights_);
  const auto at = [&](double share) {
    const auto p = curved.parameters(), q = straight.parameters();
    std::array<double, quadratic_parameter_count> blended;
    for (std::size_t k = 0; k < blended.size(); ++k) blended[k] = p[k] + share * (q[k] - p[k]);
    return QuadraticMap::from_parameters(blended);
  };
  if (min_jacobian(straight, hull_).value < bound) return start;
  const double share =
      blend_boundary([&](double middle) { return min_jacobian(at(middle), hull_).value >= bound; }, false, 1e-3);
  start.map = at(share);
  start.damping = share;
  return start;
}

QuadraticMap QuadraticFitter::solve(std::span<const Vec2> targets) const { return solve_regularised(targets).map; }

QuadraticMap QuadraticFitter::least_squares(std::span<const Vec2> targets) const {
  assert(targets.size() == sources_.size());
  QuadraticMap map;
  if (model_ == FitModel::similarity) {
    // z' = s z + h as complex numbers; with displacements d = z' - z, s - 1 = (d1 - d0) / (z1 - z0).
    const Vec2 z0 = sources_[0], e = sources_[1] - sources_[0];
    const Vec2 d0 = targets[0] - sources_[0], d1 = targets[1] - sources_[1];
    const Vec2 f = d1 - d0;
    const double e2 = e.x * e.x + e.y * e.y;
    const double gx = (f.x * e.x + f.y * e.y) / e2, gy = (f.y * e.x - f.x * e.y) / e2;
    map.a[3] = 1 + gx, map.a[4] = -gy, map.a[5] = d0.x - (gx * z0.x - gy * z0.y);
    map.b[3] = gy, map.b[4] = 1 + gx, map.b[5] = d0.y - (gy * z0.x + gx * z0.y);
    return map;
  }
  if (model_ == FitModel::line) return line_fit(targets, line_weights_);
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    const Vec2 d = targets[i] - sources_[i];
    for (int k = 0; k < 6; ++k) {
      map.a[k] += weights_[i][k] * d.x;
      map.b[k] += weights_[i][k] * d.y;
    }
  }
  return map;
}

FitResult QuadraticFitter::fit(std::span<const Vec2> targets) const {
  if (targets.size() != sources_.size())
    throw InvalidArgument({}, fmt::format("fit: {} source points but {} targets", sources_.size(), targets.size()));
  require_finite(targets, "target");
  FitResult result;
  const Solution solution = solve_regularised(targets);
  result.map = solution.map;
  result.ridge = solution.ridge, result.damping = solution.damping, result.unfolding = solution.unfolding;
  result.min_jacobian = min_jacobian(result.map, hull_).value;
  result.model = model_;
  result.points = sources_.size();
  result.rank = rank_;
  result.condition = condition_;
  result.bounded = bounded_;
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    const Vec2 r = targets[i] - result.map.apply(sources_[i]);
    result.sum_of_squares += r.x * r.x + r.y * r.y;
  }
  if (!sources_.empty()) result.rms_residual = std::sqrt(result.sum_of_squares / static_cast<double>(sources_.size()));
  return result;
}

FitResult fit_quadratic_map(std::span<const Vec2> from, std::span<const Vec2> to, const FitOptions& options) {
  return QuadraticFitter(from, options).fit(to);
}

}  // namespace fapkit
