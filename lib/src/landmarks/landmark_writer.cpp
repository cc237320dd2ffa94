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
  const std::vector<Vec2> points = image_points(frame, "OpenFace");
  std::string text = "frame, face_id, timestamp, confidence, success";
  for (std::size_t i = 0; i < points.size(); ++i) text += fmt::format(", x_{}", i);
  for (std::size_t i = 0; i < points.size(); ++i) text += fmt::format(", y_{}", i);
  // A set that was given or computed (fdt apply's) is as sure as its source: 1.
  text += fmt::format("\n{}, 0, {}, {}, 1", frame.number, frame.time.value_or(0.0), frame.confidence.value_or(1.0));
  for (Vec2 p : points) text += fmt::format(", {}", p.x);
  for (Vec2 p : points) text += fmt::format(", {}", p.y);
  return text + "\n";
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
