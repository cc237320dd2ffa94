#include "fapkit/tracking/head_pose.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "fapkit/core/error.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {
namespace {

constexpr std::size_t landmark_count = 68;

// The default face's 3D feature points under the ibug68 landmarks that are feature points.
struct HeadModel {
  std::vector<std::size_t> landmarks;  // the landmarks with a model point
  std::vector<Eigen::Index> own;       // by landmark: its model point, -1 for none
  Eigen::Matrix3Xd points;             // their model points, centred
};

const HeadModel& head_model() {
  static const HeadModel model = [] {
    HeadModel m;
    m.own.assign(landmark_count, -1);
    const LandmarkLayout& layout = builtin_layout("ibug68");
    const Face& face = default_face();
    std::vector<Vec3> points;
    for (std::size_t i = 0; i < landmark_count && i < layout.landmarks.size(); ++i) {
      const int fp = layout.landmarks[i].feature_point;
      if (fp < 0 || !face.points[std::size_t(fp)]) continue;
      m.own[i] = Eigen::Index(m.landmarks.size());
      m.landmarks.push_back(i);
      points.push_back(*face.points[std::size_t(fp)]);
    }
    m.points.resize(3, Eigen::Index(points.size()));
    for (std::size_t k = 0; k < points.size(); ++k) m.points.col(Eigen::Index(k)) << points[k].x, points[k].y, points[k].z;
    m.points.colwise() -= m.points.rowwise().mean();
    return m;
  }();
  return model;
}

}  // namespace

HeadPose estimate_head_pose(const std::vector<Vec2>& pixels) {
  if (pixels.size() != landmark_count)
    throw InvalidArgument({}, fmt::format("a head pose from {} landmarks, not {}", pixels.size(), landmark_count));
  const HeadModel& model = head_model();
  const Eigen::Index n = model.points.cols();
  // The landmarks in fapkit's frame (y up), centred.
  Eigen::Matrix2Xd seen(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Vec2 p = pixels[model.landmarks[std::size_t(k)]];
    seen.col(k) << p.x, -p.y;
  }
  const Eigen::Vector2d centre = seen.rowwise().mean();
  seen.colwise() -= centre;
  // seen = M points with M a 2x3 scaled orthographic projection: M by least squares, then the
  // nearest scaled pair of orthonormal rows.
  const Eigen::Matrix<double, 2, 3> m =
      seen * model.points.transpose() * (model.points * model.points.transpose()).inverse();
  // The polar decomposition M = S^(1/2) Q, S = M M^T: Q has orthonormal rows, and the mean of
  // the singular values, the trace of S^(1/2) over 2, is the scale. A 2x2 square root in closed
  // form: sqrt(S) = (S + sqrt(det S) I) / sqrt(trace S + 2 sqrt(det S)).
  const Eigen::Matrix2d gram = m * m.transpose();
  const double root_det = std::sqrt(std::max(gram.determinant(), 0.0));
  const Eigen::Matrix2d root = (gram + root_det * Eigen::Matrix2d::Identity()) / std::sqrt(gram.trace() + 2 * root_det);
  const double scale = root.trace() / 2;
  const Eigen::Matrix<double, 2, 3> rows = root.inverse() * m;
  Eigen::Matrix3d r;
  r.row(0) = rows.row(0);
  r.row(1) = rows.row(1);
  r.row(2) = rows.row(0).cross(rows.row(1));
  HeadPose pose;
  // R = Rx(pitch) Ry(yaw) Rz(roll) in fapkit's frame, the decomposition OpenFace's pose uses.
  pose.rotation.yaw = std::asin(std::clamp(r(0, 2), -1.0, 1.0));
  pose.rotation.pitch = std::atan2(-r(1, 2), r(2, 2));
  pose.rotation.roll = std::atan2(-r(0, 1), r(0, 0));
  pose.centre = {centre.x(), -centre.y()};
  // Each landmark's depth in the camera's frame such that, turned back, it has the model's depth.
  const Eigen::Matrix3Xd turned = scale * r * model.points;  // the model as the camera sees it
  pose.frontal.resize(landmark_count);
  for (std::size_t i = 0; i < landmark_count; ++i) {
    const Eigen::Vector2d q = Eigen::Vector2d(pixels[i].x, -pixels[i].y) - centre;
    // A landmark that is no feature point takes the depth of the nearest that is.
    Eigen::Index nearest = model.own[i];
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index k = 0; model.own[i] < 0 && k < n; ++k)
      if (const double d = (turned.col(k).head<2>() - q).squaredNorm(); d < best) best = d, nearest = k;
    const double depth = scale * model.points(2, nearest);
    const double w = std::abs(r(2, 2)) > 1e-6 ? (depth - r(0, 2) * q.x() - r(1, 2) * q.y()) / r(2, 2) : 0;
    const Eigen::Vector3d head = r.transpose() * Eigen::Vector3d(q.x(), q.y(), w);
    pose.frontal[i] = {head.x(), head.y(), head.z()};
  }
  return pose;
}

}  // namespace fapkit
