#pragma once
// The readers of the formats that hold one landmark set (landmark_reader.hpp describes each).
// Each takes the whole text and gives one frame in fapkit's frame (y up), located at the line
// where the set ends.
#include <array>
#include <string>
#include <vector>
#include <string_view>

#include "fapkit/faces/spec.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "landmarks/fields.hpp"

namespace fapkit::detail {

LandmarkFrame parse_pts(std::string_view text, const std::string& file, const LandmarkReadOptions& options);
LandmarkFrame parse_xy(std::string_view text, const std::string& file);
LandmarkFrame parse_fp_csv(std::string_view text, const std::string& file);
LandmarkFrame parse_mediapipe_text(std::string_view text, const std::string& file, const LandmarkReadOptions& options);
LandmarkFrame parse_mediapipe_json(std::string_view text, const std::string& file, const LandmarkReadOptions& options);

// Feature-point CSV rows ("fp,x,y[,z]", after a frame column for sequences): the header
// checked, each row's point checked (a known id, numbers) and stored, a point given twice in one
// set refused.
class FeaturePointRows {
 public:
  // Throws ParseError at the header line when it is not [frame,]fp,x,y[,z].
  FeaturePointRows(const std::vector<Field>& header, const std::string& file, int line, bool with_frame);
  std::size_t fields() const { return fields_; }
  // Starts a set: frame gets feature_point_count empty points.
  void begin(LandmarkFrame& frame);
  // Adds a row's point (the row has fields() fields) to the set begun last.
  void add(const std::vector<Field>& row, int line, LandmarkFrame& frame);

 private:
  const std::string& file_;
  std::size_t first_ = 0;  // the fp column
  std::size_t fields_ = 0;
  std::array<int, feature_point_count> lines_{};  // where each point of the set was given
};

}  // namespace fapkit::detail
