#include "landmarks/openface_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/text_input.hpp"

namespace fapkit::detail {
namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

// OpenFace's Euler2RotationMatrix: R = Rx(pitch) Ry(yaw) Rz(roll), standard rotation matrices.
Matrix openface_rotation(double rx, double ry, double rz) {
  const Matrix x{{{1, 0, 0}, {0, std::cos(rx), -std::sin(rx)}, {0, std::sin(rx), std::cos(rx)}}};
  const Matrix y{{{std::cos(ry), 0, std::sin(ry)}, {0, 1, 0}, {-std::sin(ry), 0, std::cos(ry)}}};
  const Matrix z{{{std::cos(rz), -std::sin(rz), 0}, {std::sin(rz), std::cos(rz), 0}, {0, 0, 1}}};
  return multiply(multiply(x, y), z);
}

// R^T v: a camera-frame vector in the head model's frame.
Vec3 unrotate(const Matrix& r, Vec3 v) {
  return {r[0][0] * v.x + r[1][0] * v.y + r[2][0] * v.z, r[0][1] * v.x + r[1][1] * v.y + r[2][1] * v.z,
          r[0][2] * v.x + r[1][2] * v.y + r[2][2] * v.z};
}

// A gaze direction in the head's frame (x image right, y down, z away from the camera; looking
// ahead is -z) as FAP eye angles: yaw toward +x (the subject's left), pitch down.
std::optional<EyeAngles> eye_angles(Vec3 gaze) {
  if (!(norm(gaze) > 1e-9)) return std::nullopt;  // OpenFace writes 0 0 0 where it has no gaze
  return EyeAngles{std::atan2(gaze.y, std::hypot(gaze.x, gaze.z)), std::atan2(gaze.x, -gaze.z)};
}

}  // namespace

OpenFaceRows::OpenFaceRows(const std::vector<Field>& header, const std::string& file, int line,
                           const LandmarkReadOptions& options)
    : file_(file), options_(options), fields_(header.size()) {
  std::unordered_map<std::string_view, int> columns;
  for (std::size_t i = 0; i < header.size(); ++i) {
    names_.emplace_back(header[i].text);
    if (!columns.emplace(header[i].text, int(i)).second)
      throw ParseError({file, line, header[i].column}, fmt::format("column {} is given twice", shown(header[i].text)));
  }
  auto find = [&](const std::string& name) {
    auto at = columns.find(name);
    return at == columns.end() ? none : at->second;
  };
  frame_ = find("frame");
  face_id_ = find("face_id");
  timestamp_ = find("timestamp");
  confidence_ = find("confidence");
  success_ = find("success");
  const char axes[] = {'x', 'y', 'z'};
  for (int a = 0; a < 3; ++a) {
    translation_[a] = find(fmt::format("pose_T{}", axes[a]));
    rotation_[a] = find(fmt::format("pose_R{}", axes[a]));
    for (int eye = 0; eye < 2; ++eye) gaze_[eye][a] = find(fmt::format("gaze_{}_{}", eye, axes[a]));
  }
  if (gaze_[1][2] == none && (gaze_[1][2] = find("gaze_2_z")) != none)
    warn(options.warnings, "W-OPENFACE-GAZE-2-Z", {file, line, header[std::size_t(gaze_[1][2])].column},
         "the header gaze_2_z (a misspelling some writers make) is read as gaze_1_z");
  for (const auto& eye : gaze_)
    if (std::count(eye.begin(), eye.end(), none) % 3 != 0)
      throw ParseError({file, line, 0}, "a gaze vector's columns are incomplete (gaze_0_x..z and gaze_1_x..z)");
  // A pose is read whole or not at all (a fuzz finding: pose_Rx and pose_Ry without pose_Rz).
  for (const auto* pose : {&translation_, &rotation_})
    if (std::count(pose->begin(), pose->end(), none) % 3 != 0)
      throw ParseError({file, line, 0}, "the head pose's columns are incomplete (pose_Tx..z, pose_Rx..z)");

  // Landmark columns: the 3D set with the pose when asked for and present, the 2D set otherwise.
  auto landmark_columns = [&](std::string_view names) {
    std::vector<std::array<int, 3>> found;
    for (int index = 0;; ++index) {
      std::array<int, 3> column{none, none, none};
      for (std::size_t a = 0; a < names.size(); ++a) column[a] = find(fmt::format("{}_{}", names[a], index));
      if (column[0] == none) break;
      for (std::size_t a = 1; a < names.size(); ++a)
        if (column[a] == none)
          throw ParseError({file, line, header[std::size_t(column[0])].column},
                           fmt::format("column {}_{} is missing beside {}_{}", names[a], index, names[0], index));
      found.push_back(column);
    }
    return found;
  };
  const bool pose = std::count(translation_.begin(), translation_.end(), none) == 0 &&
                    std::count(rotation_.begin(), rotation_.end(), none) == 0;
  if (options.frontalise && pose) points_ = landmark_columns("XYZ");
  three_d_ = !points_.empty();
  if (!three_d_) points_ = landmark_columns("xy");
  if (points_.empty())
    throw ParseError({file, line, 0}, "no landmark columns: expected x_0.. and y_0.. (OpenFace -2Dfp), or X_0.., Y_0.., "
                                      "Z_0.. with pose_T*, pose_R* (-3Dfp -pose)");
  for (std::size_t i = 0; i < names_.size(); ++i) {
    // A landmark column past a gap (x_0..x_66, x_68) means a broken header, not fewer points.
    const std::string& name = names_[i];
    if (name.size() > 2 && (name[0] == 'x' || name[0] == 'X') && name[1] == '_')
      if (auto index = parse_int(std::string_view(name).substr(2)); index && std::size_t(*index) > points_.size())
        throw ParseError({file, line, header[i].column},
                         fmt::format("column {} follows a gap: {}_{} is missing", name, name[0], points_.size()));
  }
}

double OpenFaceRows::number(const std::vector<Field>& row, int column, int line) const {
  return number_field(row[std::size_t(column)], file_, line, names_[std::size_t(column)]);
}

void OpenFaceRows::skip(int line, long long& counter) {
  if (skipped() == 0) first_skipped_ = line;
  ++counter;
}

bool OpenFaceRows::decode(const std::vector<Field>& row, int line, LandmarkFrame& frame) {
  if (success_ != none && number(row, success_, line) == 0) return skip(line, skipped_failed_), false;
  const std::optional<double> confidence =
      confidence_ != none ? std::optional<double>(number(row, confidence_, line)) : std::nullopt;
  if (confidence && *confidence < options_.min_confidence) return skip(line, skipped_confidence_), false;
  const long long face =
      face_id_ != none ? count_field(row[std::size_t(face_id_)], file_, line, names_[std::size_t(face_id_)]) : 0;
  if (const std::optional<long long> wanted = options_.face_id ? options_.face_id : face_; wanted && *wanted != face) {
    if (other_faces_.size() < max_named_faces && std::find(other_faces_.begin(), other_faces_.end(), face) == other_faces_.end())
      other_faces_.push_back(face);
    return skip(line, skipped_faces_), false;
  }
  face_ = face;
  frame.where = {file_, line, 0};
  frame.confidence = confidence;
  frame.number = frame_ != none ? count_field(row[std::size_t(frame_)], file_, line, names_[std::size_t(frame_)]) : 0;
  frame.time = timestamp_ != none ? std::optional<double>(number(row, timestamp_, line)) : std::nullopt;
  auto vector = [&](const std::array<int, 3>& columns) {
    return Vec3{number(row, columns[0], line), number(row, columns[1], line), number(row, columns[2], line)};
  };
  std::optional<Matrix> rotation;
  if (rotation_[0] != none) {
    const Vec3 r = vector(rotation_);
    rotation = openface_rotation(r.x, r.y, r.z);
    // OpenFace's frame has y down and z away from the camera; fapkit's is the same turned half a
    // circle about x, which keeps the pitch and flips the yaw and roll: R_f = Rx(rx) Ry(-ry) Rz(-rz).
    frame.head = HeadRotation{r.x, -r.y, -r.z};
  } else {
    frame.head.reset();
  }
  frame.right_eye = gaze_[0][0] != none ? eye_angles(rotation ? unrotate(*rotation, vector(gaze_[0])) : vector(gaze_[0]))
                                        : std::nullopt;
  frame.left_eye = gaze_[1][0] != none ? eye_angles(rotation ? unrotate(*rotation, vector(gaze_[1])) : vector(gaze_[1]))
                                       : std::nullopt;
  frame.points.resize(points_.size());
  if (three_d_) {
    // Frontalised: P' = R^T (P - T), in the head model's frame; then y up.
    const Vec3 t = vector(translation_);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const Vec3 p = unrotate(*rotation, vector(points_[i]) - t);
      frame.points[i] = Vec2{p.x, -p.y};
    }
  } else {
    for (std::size_t i = 0; i < points_.size(); ++i)
      frame.points[i] = Vec2{number(row, points_[i][0], line), -number(row, points_[i][1], line)};
  }
  return true;
}

void OpenFaceRows::finish(long long rows_read) const {
  if (options_.face_id && !face_ && !other_faces_.empty()) {
    std::vector<long long> faces = other_faces_;
    std::sort(faces.begin(), faces.end());
    throw ParseError({file_, 0, 0}, fmt::format("no usable row has face_id {}; the face_ids of its usable rows: {}{}",
                                                *options_.face_id, fmt::join(faces, ", "),
                                                faces.size() == max_named_faces ? ", ..." : ""));
  }
  if (skipped() == 0) return;
  std::vector<std::string> why;
  if (skipped_failed_) why.push_back(fmt::format("{} with success 0", skipped_failed_));
  if (skipped_confidence_) why.push_back(fmt::format("{} with confidence below {}", skipped_confidence_, options_.min_confidence));
  if (skipped_faces_) why.push_back(fmt::format("{} of another face_id", skipped_faces_));
  std::string reasons;
  for (std::size_t i = 0; i < why.size(); ++i) reasons += (i ? ", " : "") + why[i];
  warn(options_.warnings, "W-LANDMARKS-SKIPPED", {file_, first_skipped_, 0},
       fmt::format("{} of {} rows skipped ({}); first here", skipped(), rows_read + skipped(), reasons));
}

}  // namespace fapkit::detail
