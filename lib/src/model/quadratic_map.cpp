#include "fapkit/model/quadratic_map.hpp"

#include <cassert>

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "fapkit/core/error.hpp"
#include "fapkit/model/fold.hpp"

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
  const auto m = monomials(point);
  double dx = 0, dy = 0;
  for (int k = 0; k < 6; ++k) {
    dx += (a[k] - identity_a[k]) * m[k];
    dy += (b[k] - identity_b[k]) * m[k];
  }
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
  if (n == 2) {
    model_ = FitModel::similarity;
    return;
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

  if (n < 6) {
    const int affine_rank = numerical_rank(design.rightCols(3), options.rank_tolerance);
    if (affine_rank == 3) {
      adopt(FitModel::affine, solve_by_svd(design, 3, frame, cut_ratio), 3);
      return;
    }
  }
  const FitModel model = rank_ == 6 ? FitModel::quadratic : FitModel::minimum_norm;
  adopt(model, solve_by_svd(design, 0, frame, cut_ratio), 6);
  if (!min_jacobian_) return;
  centre_ = frame.centre, scale_ = frame.scale;
  scaled_monomials_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) scaled_monomials_[i][k] = design(static_cast<Eigen::Index>(i), k);
}

QuadraticMap QuadraticFitter::damped(std::span<const Vec2> targets, double damping) const {
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 2> right = Eigen::Matrix<double, 6, 2>::Zero();
  for (std::size_t i = 0; i < scaled_monomials_.size(); ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> m(scaled_monomials_[i].data());
    const Vec2 d = targets[i] - sources_[i];
    normal += m * m.transpose();
    right.col(0) += d.x * m;
    right.col(1) += d.y * m;
  }
  // The tiny ridge on every term keeps the system solvable where the points leave directions
  // undetermined; the rest of the damping falls on x², xy, y² alone, so that strong damping
  // tends to the affine least-squares fit, not to the identity.
  const double mean = normal.trace() / 6;
  normal.diagonal().array() += 1e-12 * mean;
  normal.diagonal().head<3>().array() += damping * mean;
  const Eigen::Matrix<double, 6, 2> coefficients = expansion({centre_, scale_}) * normal.ldlt().solve(right);
  QuadraticMap map;
  for (int k = 0; k < 6; ++k) {
    map.a[k] = identity_a[k] + coefficients(k, 0);
    map.b[k] = identity_b[k] + coefficients(k, 1);
  }
  return map;
}

QuadraticMap QuadraticFitter::solve_without_folds(std::span<const Vec2> targets, double& damping) const {
  damping = 0;
  const QuadraticMap plain = least_squares(targets);
  const double bound = *min_jacobian_;
  if (scaled_monomials_.empty() || min_jacobian(plain, hull_).value >= bound) return plain;
  // The smallest damping (to 0.1%) that lifts the determinant to the bound: widen by decades,
  // then bisect on a log scale. Where even the affine limit stays below it, the points
  // themselves turn over, and damping would only lose the fit: keep it.
  constexpr double least = 1e-6, most = 1e8;
  double low = 0, high = least;
  QuadraticMap lifted = damped(targets, high);
  while (min_jacobian(lifted, hull_).value < bound) {
    if (high >= most) return plain;
    low = high, high *= 10;
    lifted = damped(targets, high);
  }
  while (low > 0 && high > 1.001 * low) {
    const double middle = std::sqrt(low * high);
    const QuadraticMap candidate = damped(targets, middle);
    if (min_jacobian(candidate, hull_).value >= bound) high = middle, lifted = candidate;
    else low = middle;
  }
  damping = high;
  return lifted;
}

QuadraticMap QuadraticFitter::solve(std::span<const Vec2> targets) const {
  if (!min_jacobian_) return least_squares(targets);
  double damping = 0;
  return solve_without_folds(targets, damping);
}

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
  result.map = min_jacobian_ ? solve_without_folds(targets, result.damping) : least_squares(targets);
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
