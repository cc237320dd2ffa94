#pragma once
// Rows of an OpenFace FeatureExtraction CSV (landmark_reader.hpp): columns found by name in the
// header, each row decoded into a frame or skipped.
#include <array>
#include <string>
#include <vector>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "landmarks/fields.hpp"

namespace fapkit::detail {

class OpenFaceRows {
 public:
  // Throws ParseError at the header line when the landmark columns are missing or incomplete.
  OpenFaceRows(const std::vector<Field>& header, const std::string& file, int line, const LandmarkReadOptions& options);

  std::size_t fields() const { return fields_; }
  bool three_d() const { return three_d_; }
  // Decodes a row of fields() fields into frame; false when the row is skipped.
  bool decode(const std::vector<Field>& row, int line, LandmarkFrame& frame);
  long long skipped() const { return skipped_failed_ + skipped_confidence_ + skipped_faces_; }
  // The one warning that counts the skipped rows, if any were.
  void finish(long long rows_read) const;

 private:
  static constexpr int none = -1;
  static constexpr std::size_t max_named_faces = 5;
  double number(const std::vector<Field>& row, int column, int line) const;
  void skip(int line, long long& counter);

  const std::string& file_;
  const LandmarkReadOptions& options_;
  std::size_t fields_ = 0;
  std::vector<std::string> names_;  // header fields, for messages
  int frame_ = none, face_id_ = none, timestamp_ = none, confidence_ = none, success_ = none;
  std::array<int, 3> translation_{none, none, none}, rotation_{none, none, none};
  std::array<std::array<int, 3>, 2> gaze_{{{none, none, none}, {none, none, none}}};  // gaze_0, gaze_1
  std::vector<std::array<int, 3>> points_;  // per landmark: x, y (2D) or X, Y, Z (3D) columns
  bool three_d_ = false;
  std::optional<long long> face_;  // the face_id read: options_.face_id, else the first usable row's
  std::vector<long long> other_faces_;  // the first few other face_ids seen, for the message
  long long skipped_failed_ = 0, skipped_confidence_ = 0, skipped_faces_ = 0;
  int first_skipped_ = 0;
};

}  // namespace fapkit::detail
