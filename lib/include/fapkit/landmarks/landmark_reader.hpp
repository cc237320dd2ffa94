#pragma once
// Reading landmark files, the format told by the content:
//   pts         300-W / menpo .pts: "version: 1", "n_points: 68" (or OpenFace's "npoints:"),
//               then "{", one "x y" line per point, "}"; image pixels, y down. Blocks after the
//               points (OpenFace's "pose:", "gaze:") are skipped.
//   xy          one "x y" line per point and nothing else (CK+ landmark files; scientific
//               notation as CK+ writes it); image pixels, y down.
//   fp_csv      "fp,x,y[,z]": one row per MPEG-4 feature point, in fapkit's frame (y up), the
//               same as a face CSV; z is not used.
//   fp_sequence "frame,fp,x,y[,z]": the same per frame; a frame's rows are consecutive and frame
//               numbers increase.
//   openface    OpenFace FeatureExtraction CSV, 1.x and 2.x column sets, fields split on ","
//               and trimmed, columns found by name. With X_i, Y_i, Z_i and pose_T*, pose_R*
//               the 3D points are frontalised (the head rotation undone, OpenFace's
//               R = Rx(pose_Rx) Ry(pose_Ry) Rz(pose_Rz)) before they are projected; otherwise
//               x_i, y_i are used (pixels, y down). pose_R* gives the head rotation, gaze_0 /
//               gaze_1 (subject's right / left eye) the eye rotations relative to the head. Rows
//               with success 0, a confidence below min_confidence, or another face_id than the
//               one read (LandmarkReadOptions::face_id, else the first usable row's; a file
//               without the column is face 0) are skipped; one warning at the end counts them.
//   mediapipe_text / mediapipe_json
//               a NormalizedLandmarkList: "landmark { x: .. y: .. z: .. }" blocks in protobuf
//               text format, or its JSON form {"landmark": [{"x": .., "y": ..}, ...]} (or the
//               bare array); x, y are fractions of the image's width and height, y down.
//   detected    an image or a video whose landmarks a detector finds (LandmarkReadOptions::
//               detector; fapkit/tracking/media_landmarks.hpp gives the built-in face tracker's).
// Points come out frontal, in fapkit's frame (landmark_frame.hpp). Malformed input raises
// ParseError with file, line, column and what was expected; a warning names each tolerated
// quirk once. Warning codes:
//   W-LANDMARKS-SKIPPED  OpenFace rows left out (failed tracking, low confidence, other faces)
//   W-MEDIAPIPE-ASPECT   no image size given for normalised coordinates: a square image assumed
//   W-PTS-3D             .pts points with three coordinates: z is not used
//   W-PTS-BLOCK          .pts blocks after the points (OpenFace pose, gaze) skipped
//   W-OPENFACE-GAZE-2-Z  the misspelt header gaze_2_z read as gaze_1_z
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"

namespace fapkit {

enum class LandmarkFormat { pts, xy, fp_csv, fp_sequence, openface, mediapipe_text, mediapipe_json, detected };
inline constexpr EnumName<LandmarkFormat> landmark_format_names[] = {
    {LandmarkFormat::pts, "pts"},
    {LandmarkFormat::xy, "xy"},
    {LandmarkFormat::fp_csv, "fp-csv"},
    {LandmarkFormat::fp_sequence, "fp-sequence"},
    {LandmarkFormat::openface, "openface"},
    {LandmarkFormat::mediapipe_text, "mediapipe-text"},
    {LandmarkFormat::mediapipe_json, "mediapipe-json"},
    {LandmarkFormat::detected, "detected"}};
constexpr std::span<const EnumName<LandmarkFormat>> enum_names(LandmarkFormat) { return landmark_format_names; }

// The sets a detector finds in an image or a video, a set at a time.
class DetectedLandmarks {
 public:
  virtual ~DetectedLandmarks() = default;
  // The next set found; false at the end.
  virtual bool next(LandmarkFrame& frame) = 0;
  // Frames (of a video) where no face was found, so far.
  virtual long long skipped() const = 0;
};

struct LandmarkReadOptions;
// Makes the detector's sets of an image or video file (family image or video).
using LandmarkDetector =
    std::function<std::unique_ptr<DetectedLandmarks>(const std::string& path, const LandmarkReadOptions& options)>;

struct ImageSize {
  double width = 0, height = 0;  // pixels
};

struct LandmarkReadOptions {
  WarningSink warnings;  // empty: warnings are dropped
  // OpenFace rows with a lower confidence are skipped. OpenFace's author reads confidence
  // below 0.7 as a failed landmark detection (OpenFace issue 270).
  double min_confidence = 0.7;
  // OpenFace: frontalise the 3D landmarks when the file has them with the pose; false: take the
  // 2D image landmarks x_i, y_i.
  bool frontalise = true;
  // OpenFace tracks of several faces (fapkit track --all-faces, FaceLandmarkVidMulti): the rows
  // of this face_id; empty: those of the first usable row's. A face_id no usable row has is a
  // ParseError naming the ones the file has.
  std::optional<long long> face_id;
  // MediaPipe: the image's size, which normalised coordinates are fractions of.
  std::optional<ImageSize> image_size;
  // Set: the input is read as this format, not told from its content.
  std::optional<LandmarkFormat> format;
  // Set: images and videos are read through it (format detected); empty: they are refused as
  // files of another kind.
  LandmarkDetector detector;
};

// The longest line accepted (an OpenFace row with every block is about 10 KB).
inline constexpr std::size_t max_landmark_line_length = 1 << 20;

// The format of a file from its first lines; throws ParseError (at the first line that decides)
// naming the formats it expected.
LandmarkFormat detect_landmark_format(std::string_view start, const std::string& name);

// Frame-at-a-time reading: a sequence (OpenFace, frame,fp CSV) is read a row at a time in
// constant memory; the other formats hold one set and give one frame.
class LandmarkReader {
 public:
  LandmarkReader(std::istream& in, std::string name, LandmarkReadOptions options = {});
  // Opens path ("-" = standard input); throws IoError.
  explicit LandmarkReader(const std::string& path, LandmarkReadOptions options = {});
  ~LandmarkReader();
  LandmarkReader(const LandmarkReader&) = delete;
  LandmarkReader& operator=(const LandmarkReader&) = delete;

  LandmarkFormat format() const;
  // The next usable set; false at the end (after the warning that counts skipped rows).
  bool next(LandmarkFrame& frame);
  long long frames_read() const;  // sets given so far
  long long skipped() const;      // rows left out so far
  const std::string& name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Every set of a text in memory.
std::vector<LandmarkFrame> parse_landmarks(std::string_view text, const std::string& name,
                                           const LandmarkReadOptions& options = {});

}  // namespace fapkit
