#pragma once
// A landmark set written in each format the landmark readers read, so that a set read from a
// file can be written back in the file's own format (fapkit fdt apply). Read back, the text
// gives the same set (numbers in their shortest exact form).
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"

namespace fapkit {

struct LandmarkWriteOptions {
  // MediaPipe: the image size whose fractions its coordinates are (as LandmarkReadOptions
  // takes it); unset: a square image of side 1, as the reader then assumes.
  std::optional<ImageSize> image_size;
};

// The set as `format` holds it:
//   pts (and landmarks detected in a picture), xy (CK+ "x y" lines), openface (one row: frame, face_id, timestamp, confidence, success
//   and the 2D columns x_0.., y_0..): image pixels, y down;
//   fp-csv ("fp,x,y"), fp-sequence ("frame,fp,x,y"): fapkit's frame, y up, present points only;
//   mediapipe-json, mediapipe-text: fractions of the image size, y down.
// A 3D OpenFace set, which the reader frontalises, is written as its frontal 2D points. Throws
// InvalidArgument when a format that holds every point (all but the fp ones) meets an absent
// point, or a point is not finite.
std::string format_landmarks(const LandmarkFrame& frame, LandmarkFormat format, const LandmarkWriteOptions& options = {});

// One frame of an OpenFace-compatible CSV, under FeatureExtraction's column names (those the
// OpenFace reader takes): what fdt apply writes for an OpenFace set and fapkit track for each
// frame of a video.
struct OpenFaceCsvRow {
  long long frame = 1;  // OpenFace counts frames from 1
  int face_id = 0;
  double time = 0;      // seconds
  double confidence = 1;
  int success = 1;
  std::optional<std::array<double, 6>> pose;  // pose_Tx, _Ty, _Tz, _Rx, _Ry, _Rz (OpenFace's camera frame)
  std::vector<Vec2> points;     // x_i, y_i: image pixels, y down
  std::vector<Vec3> points_3d;  // X_i, Y_i, Z_i when the header has them (one per point)
};
// The header of a file of rows with `points` landmarks; with_pose: the pose and 3D columns too.
std::string openface_csv_header(std::size_t points, bool with_pose);
// One row under that header (its pose and 3D columns zero where the row has none). decimals:
// the landmarks, pose and confidence with that many digits after the point; unset, every number
// in its shortest exact form. The time is always exact: a long video's seconds keep their frames.
std::string openface_csv_row(const OpenFaceCsvRow& row, bool with_pose, std::optional<int> decimals = std::nullopt);

// The file name extensions that say `format` (".pts"; ".csv" for the CSV formats; ".txt" for
// CK+ lines; ".pbtxt" or ".txt" for MediaPipe's text; ".json"), for the output-name check of a command that writes
// a set in the format it read.
std::span<const std::string_view> landmark_format_extensions(LandmarkFormat format);

}  // namespace fapkit
