#pragma once
// A landmark set written in each format the landmark readers read, so that a set read from a
// file can be written back in the file's own format (fapkit fdt apply). Read back, the text
// gives the same set (numbers in their shortest exact form).
#include <optional>
#include <span>
#include <string>
#include <string_view>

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

// The file name extensions that say `format` (".pts"; ".csv" for the CSV formats; ".txt" for
// CK+ lines; ".pbtxt" or ".txt" for MediaPipe's text; ".json"), for the output-name check of a command that writes
// a set in the format it read.
std::span<const std::string_view> landmark_format_extensions(LandmarkFormat format);

}  // namespace fapkit
