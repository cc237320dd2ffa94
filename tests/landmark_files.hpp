#pragma once
// Landmark files written the way the trackers and annotation tools write them, from synthetic
// sets: .pts, CK+ text, feature-point CSVs, MediaPipe lists, and OpenFace FeatureExtraction CSVs
// with the 1.x or 2.x column set and, for 3D, camera-frame points under a head pose. Used by the
// reader tests, the sample generator and the malformed-input table.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"

namespace fapkit::test {

// A non-mirrored camera looking at the face: pixels = centre + scale * (x, -y).
struct ImageView {
  Vec2 centre{320, 240};
  double scale = 2.5;  // pixels per model unit
  Vec2 pixel(Vec2 p) const { return {centre.x + scale * p.x, centre.y - scale * p.y}; }
};

// Six decimals, as einstein.pts has them, unless told otherwise.
inline std::string pts_text(const std::vector<Vec2>& points, const ImageView& view = {}, int decimals = 6) {
  std::string text = fmt::format("version: 1\nn_points:  {}\n{{\n", points.size());
  for (Vec2 p : points) text += fmt::format("{:.{}f} {:.{}f}\n", view.pixel(p).x, decimals, view.pixel(p).y, decimals);
  return text + "}";
}

inline std::string ckplus_text(const std::vector<Vec2>& points, const ImageView& view = {}) {
  std::string text;
  for (Vec2 p : points) text += fmt::format("   {:.7e}   {:.7e}\n", view.pixel(p).x, view.pixel(p).y);
  return text;
}

inline std::string mediapipe_text(const std::vector<Vec2>& points, double width, double height, const ImageView& view = {}) {
  std::string text = "# proto-file: mediapipe/framework/formats/landmark.proto\n# proto-message: NormalizedLandmarkList\n";
  for (Vec2 p : points)
    text += fmt::format("landmark {{\n  x: {:.17g}\n  y: {:.17g}\n  z: -0.01\n}}\n", view.pixel(p).x / width,
                        view.pixel(p).y / height);
  return text;
}

inline std::string mediapipe_json(const std::vector<Vec2>& points, double width, double height, const ImageView& view = {}) {
  std::string text = "{\"landmark\": [";
  for (std::size_t i = 0; i < points.size(); ++i)
    text += fmt::format("{}\n  {{\"x\": {:.17g}, \"y\": {:.17g}, \"z\": 0.0, \"visibility\": 0.9}}", i ? "," : "",
                        view.pixel(points[i]).x / width, view.pixel(points[i]).y / height);
  return text + "\n]}\n";
}

inline std::string fp_csv_text(const Face& face) {
  std::string text = "fp,x,y,z\n";
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (const auto& p = face.points[i])
      text += fmt::format("{},{:.9g},{:.9g},{:.9g}\n", feature_point_table()[i].id, p->x, p->y, p->z);
  return text;
}

// --- OpenFace ---

// OpenFace's rotation R = Rx(rx) Ry(ry) Rz(rz): head model frame (x image right, y down, z away
// from the camera) to camera frame.
inline Vec3 openface_rotate(Vec3 rotation, Vec3 p) {
  const double cx = std::cos(rotation.x), sx = std::sin(rotation.x), cy = std::cos(rotation.y), sy = std::sin(rotation.y),
               cz = std::cos(rotation.z), sz = std::sin(rotation.z);
  p = {cz * p.x - sz * p.y, sz * p.x + cz * p.y, p.z};
  p = {cy * p.x + sy * p.z, p.y, -sy * p.x + cy * p.z};
  return {p.x, cx * p.y - sx * p.z, sx * p.y + cx * p.z};
}

struct OpenFaceRow {
  long long frame = 1;
  double timestamp = 0;
  double confidence = 0.98;
  int success = 1;
  Vec3 translation{0, 0, 600};  // pose_T, mm
  Vec3 rotation{};              // pose_Rx, Ry, Rz
  std::vector<Vec3> model;      // fapkit frame (x subject's left, y up, z forward), mm
  std::array<Vec3, 2> gaze{};   // gaze_0 (subject's right eye), gaze_1, camera frame
};

struct OpenFaceColumns {
  int version = 2;         // 1: frame, timestamp, confidence, success, ...; 2: face_id, gaze angles
  bool with_3d = true;     // X_i, Y_i, Z_i
  bool every_block = true; // eye landmarks (2.x), shape parameters and AUs as zeros
  int decimals = 3;
  // OpenFace 2.x's own decimals instead: landmarks and pose_T 0.1, pose_R 0.001, gaze 1e-6.
  bool openface_decimals = false;
  std::size_t points = 68;
};

// The camera-frame point of a model point: the head model frame is fapkit's turned about x.
inline Vec3 openface_camera(const OpenFaceRow& row, Vec3 model) {
  return openface_rotate(row.rotation, {model.x, -model.y, -model.z}) + row.translation;
}

// A pinhole camera with OpenFace's guessed intrinsics for a 640x480 image.
inline Vec2 openface_pixel(Vec3 camera) { return {320 + 500 * camera.x / camera.z, 240 + 500 * camera.y / camera.z}; }

inline std::string openface_header(const OpenFaceColumns& c) {
  std::vector<std::string> names = {"frame"};
  if (c.version == 2) names.push_back("face_id");
  for (const char* name : {"timestamp", "confidence", "success"}) names.push_back(name);
  for (int eye = 0; eye < 2; ++eye)
    for (char axis : {'x', 'y', 'z'}) names.push_back(fmt::format("gaze_{}_{}", eye, axis));
  if (c.version == 2) {
    names.push_back("gaze_angle_x"), names.push_back("gaze_angle_y");
    if (c.every_block)
      for (const char* block : {"x", "y", "X", "Y", "Z"})
        for (int i = 0; i < 56; ++i) names.push_back(fmt::format("eye_lmk_{}_{}", block, i));
  }
  for (const char* pose : {"pose_Tx", "pose_Ty", "pose_Tz", "pose_Rx", "pose_Ry", "pose_Rz"}) names.push_back(pose);
  std::vector<const char*> blocks = {"x", "y"};
  if (c.with_3d) blocks.insert(blocks.end(), {"X", "Y", "Z"});
  for (const char* block : blocks)
    for (std::size_t i = 0; i < c.points; ++i) names.push_back(fmt::format("{}_{}", block, i));
  if (c.every_block) {
    for (const char* shape : {"p_scale", "p_rx", "p_ry", "p_rz", "p_tx", "p_ty"}) names.push_back(shape);
    for (int i = 0; i < 34; ++i) names.push_back(fmt::format("p_{}", i));
    for (const char* au : {"01", "02", "04", "05", "06", "07", "09", "10", "12", "14", "15", "17", "20", "23", "25", "26", "45"})
      names.push_back(fmt::format("AU{}_r", au));
    for (const char* au : {"01", "02", "04", "05", "06", "07", "09", "10", "12", "14", "15", "17", "20", "23", "25", "26", "28", "45"})
      names.push_back(fmt::format("AU{}_c", au));
  }
  std::string line;
  for (std::size_t i = 0; i < names.size(); ++i) line += (i ? ", " : "") + names[i];
  return line + "\n";
}

inline std::string openface_line(const OpenFaceRow& row, const OpenFaceColumns& c) {
  const int angles = c.openface_decimals ? 3 : c.decimals, lengths = c.openface_decimals ? 1 : c.decimals,
            gaze = c.openface_decimals ? 6 : c.decimals;
  // frame, face_id and success are integers, as OpenFace writes them.
  std::string line = fmt::format("{}", row.frame);
  if (c.version == 2) line += ", 0";
  line += fmt::format(", {:.{}f}, {:.{}f}, {}", row.timestamp, angles, row.confidence, angles, row.success);
  auto add = [&](double value, int decimals) { line += fmt::format(", {:.{}f}", value, decimals); };
  for (const Vec3& g : row.gaze)
    for (double v : {g.x, g.y, g.z}) add(v, gaze);
  if (c.version == 2) {
    add(0, angles), add(0, angles);
    if (c.every_block)
      for (int i = 0; i < 280; ++i) add(0, lengths);
  }
  for (double v : {row.translation.x, row.translation.y, row.translation.z}) add(v, lengths);
  for (double v : {row.rotation.x, row.rotation.y, row.rotation.z}) add(v, angles);
  std::vector<Vec3> camera;
  for (const Vec3& p : row.model) camera.push_back(openface_camera(row, p));
  for (const Vec3& p : camera) add(openface_pixel(p).x, lengths);
  for (const Vec3& p : camera) add(openface_pixel(p).y, lengths);
  if (c.with_3d)
    for (int axis = 0; axis < 3; ++axis)
      for (const Vec3& p : camera) add(axis == 0 ? p.x : axis == 1 ? p.y : p.z, lengths);
  if (c.every_block)
    for (int i = 0; i < 6 + 34 + 17 + 18; ++i) add(0, angles);
  return line + "\n";
}

}  // namespace fapkit::test
