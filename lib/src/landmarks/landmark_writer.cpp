#include "fapkit/landmarks/landmark_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/landmarks/pts_writer.hpp"

namespace fapkit {
namespace {

// Every point, in image pixels (y down); throws for an absent or non-finite one.
std::vector<Vec2> image_points(const LandmarkFrame& frame, std::string_view format) {
  std::vector<Vec2> out;
  out.reserve(frame.points.size());
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const auto& p = frame.points[i];
    if (!p) throw InvalidArgument({}, fmt::format("landmark {} is absent: a {} file holds every point", i, format));
    if (!std::isfinite(p->x) || !std::isfinite(p->y)) throw InvalidArgument({}, fmt::format("landmark {} is not finite", i));
    out.push_back({p->x, -p->y});
  }
  return out;
}

std::string feature_point_rows(const LandmarkFrame& frame, bool with_frame) {
  std::string text = with_frame ? "frame,fp,x,y\n" : "fp,x,y\n";
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const auto& p = frame.points[i];
    if (!p) continue;
    if (!std::isfinite(p->x) || !std::isfinite(p->y)) throw InvalidArgument({}, fmt::format("landmark {} is not finite", i));
    if (i >= std::size_t(feature_point_count))
      throw InvalidArgument({}, fmt::format("landmark {} is no feature point: a feature-point file holds 84", i));
    const std::string& id = feature_point_table()[i].id;
    text += with_frame ? fmt::format("{},{},{},{}\n", frame.number, id, p->x, p->y) : fmt::format("{},{},{}\n", id, p->x, p->y);
  }
  return text;
}

std::string openface_row(const LandmarkFrame& frame) {
  OpenFaceCsvRow row;
  row.frame = frame.number;
  row.time = frame.time.value_or(0.0);
  // A set that was given or computed (fdt apply's) is as sure as its source: 1 unless it says.
  row.confidence = frame.confidence.value_or(1.0);
  row.points = image_points(frame, "OpenFace");
  return openface_csv_header(row.points.size(), false) + openface_csv_row(row, false);
}

std::string mediapipe(const LandmarkFrame& frame, const LandmarkWriteOptions& options, bool json) {
  const std::vector<Vec2> points = image_points(frame, "MediaPipe");
  const double width = options.image_size ? options.image_size->width : 1;
  const double height = options.image_size ? options.image_size->height : 1;
  std::string text = json ? "[\n" : "";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i].x / width, y = points[i].y / height;
    if (json) text += fmt::format("  {{\"x\": {}, \"y\": {}}}{}\n", x, y, i + 1 < points.size() ? "," : "");
    else text += fmt::format("landmark {{\n  x: {}\n  y: {}\n}}\n", x, y);
  }
  return json ? text + "]\n" : text;
}

}  // namespace

std::string openface_csv_header(std::size_t points, bool with_pose) {
  std::string text = "frame, face_id, timestamp, confidence, success";
  if (with_pose) text += ", pose_Tx, pose_Ty, pose_Tz, pose_Rx, pose_Ry, pose_Rz";
  for (const char axis : with_pose ? std::string_view("xyXYZ") : std::string_view("xy"))
    for (std::size_t i = 0; i < points; ++i) text += fmt::format(", {}_{}", axis, i);
  return text + '\n';
}

std::string openface_csv_row(const OpenFaceCsvRow& row, bool with_pose, std::optional<int> decimals) {
  if (!row.points_3d.empty() && row.points_3d.size() != row.points.size())
    throw InvalidArgument({}, fmt::format("{} 3D points for {} landmarks", row.points_3d.size(), row.points.size()));
  const auto number = [&](double value) {
    value += 0.0;  // -0 (a yaw of 0 flipped into OpenFace's axes) as 0
    return decimals ? fmt::format("{:.{}f}", value, *decimals) : fmt::format("{}", value);
  };
  std::string text = fmt::format("{}, {}, {}, {}, {}", row.frame, row.face_id, row.time, number(row.confidence), row.success);
  if (with_pose)
    for (double value : row.pose.value_or(std::array<double, 6>{})) text += ", " + number(value);
  for (Vec2 p : row.points) text += ", " + number(p.x);
  for (Vec2 p : row.points) text += ", " + number(p.y);
  if (with_pose) {
    const auto column = [&](double Vec3::*axis) {
      for (std::size_t i = 0; i < row.points.size(); ++i)
        text += ", " + number(row.points_3d.empty() ? 0.0 : row.points_3d[i].*axis);
    };
    column(&Vec3::x), column(&Vec3::y), column(&Vec3::z);
  }
  return text + '\n';
}

std::string format_landmarks(const LandmarkFrame& frame, LandmarkFormat format, const LandmarkWriteOptions& options) {
  switch (format) {
    case LandmarkFormat::pts:
    case LandmarkFormat::detected: {  // found in a picture: its pixels, as fapkit landmarks writes them
      const std::vector<Vec2> points = image_points(frame, ".pts");
      return format_pts(std::vector<std::optional<Vec2>>(points.begin(), points.end()));
    }
    case LandmarkFormat::xy: {
      std::string text;
      for (Vec2 p : image_points(frame, "CK+ landmark")) text += fmt::format("   {}   {}\n", p.x, p.y);
      return text;
    }
    case LandmarkFormat::fp_csv: return feature_point_rows(frame, false);
    case LandmarkFormat::fp_sequence: return feature_point_rows(frame, true);
    case LandmarkFormat::openface: return openface_row(frame);
    case LandmarkFormat::mediapipe_text: return mediapipe(frame, options, false);
    case LandmarkFormat::mediapipe_json: return mediapipe(frame, options, true);
  }
  throw InvalidArgument({}, "unknown landmark format");
}

std::span<const std::string_view> landmark_format_extensions(LandmarkFormat format) {
  static constexpr std::string_view pts[] = {".pts"}, csv[] = {".csv"}, txt[] = {".txt"}, json[] = {".json"},
                                    protobuf_text[] = {".pbtxt", ".txt"};
  switch (format) {
    case LandmarkFormat::pts:
    case LandmarkFormat::detected: return pts;
    case LandmarkFormat::fp_csv:
    case LandmarkFormat::fp_sequence:
    case LandmarkFormat::openface: return csv;
    case LandmarkFormat::xy: return txt;
    case LandmarkFormat::mediapipe_text: return protobuf_text;
    case LandmarkFormat::mediapipe_json: return json;
  }
  return pts;
}

}  // namespace fapkit
