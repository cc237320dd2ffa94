#pragma once
// Landmark layouts: what each landmark of a tracker's or annotator's point set is on the face.
// Per landmark index: the MPEG-4 feature point it is (where it is one) and the region whose
// quadratic map it follows (every landmark with a region enters that region's fit); feature
// points computed as means of landmarks; and how the layout gives the pupils. Built in:
// specs/layouts/ibug68.xml (iBUG 300-W 68 points: dlib, OpenFace, CK+), specs/layouts/
// mediapipe478.xml (MediaPipe's 468 / 478), and "fp": the points already are feature points.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/faces/regions.hpp"

namespace fapkit {

struct LayoutLandmark {
  int feature_point = -1;  // dense feature-point index; -1: the landmark is none
  int region = 0;          // 1..16; 0: in no region (read, drawn, not fitted)
};

// A feature point placed at the mean of some landmarks.
struct DerivedPoint {
  int feature_point = -1;
  std::vector<int> from;  // landmark indices
};

// A pupil (feature point 3.6 or 3.5) at the mean of some landmarks: one landmark (an iris
// centre), or the two eye corners. A layout may give several rules for one pupil: the first
// whose landmarks a point set has is used (MediaPipe: iris centres with 478 points, corners with
// 468).
struct PupilRule {
  int feature_point = -1;
  std::vector<int> from;
};

struct LandmarkLayout {
  std::string name;    // "ibug68", "mediapipe478", "fp", or the name a user's file gives
  std::string source;  // the file it was read from, for messages
  // The point counts a set of this layout may have, ascending; for "fp" empty: any subset of
  // the 84 feature points, indexed by dense feature-point index.
  std::vector<std::size_t> counts;
  std::vector<LayoutLandmark> landmarks;  // by index; size = the largest count (84 for "fp")
  std::vector<DerivedPoint> derived;
  std::vector<PupilRule> pupils;
  // Landmarks that expressions move least (eye corners, nose bridge, the outline at eye level):
  // a pair's sets are aligned on them (PupilSource::aligned). Empty: the layout names none.
  std::vector<int> rigid;

  bool by_feature_point() const { return counts.empty(); }
  bool accepts(std::size_t count) const;
  // "68", "468 or 478": for messages.
  std::string count_text() const;
};

// How a landmark is named in a table's reference neutral (Fdt::reference): its feature point
// ("8.4") where it is one, else "layout:index" ("ibug68:12", 0-based).
std::string landmark_name(const LandmarkLayout& layout, std::size_t index);

// The layouts of the library: "ibug68" and "mediapipe478" (embedded from specs/layouts/, parsed
// once). Throws InvalidArgument for another name.
const LandmarkLayout& builtin_layout(std::string_view name);
// The names of the built-in layouts, "fp" included, for help texts.
std::vector<std::string> layout_names();

// "fp": each point is the feature point of its index, in the region that owns it.
LandmarkLayout feature_point_layout(const RegionSet& regions = default_regions());

// A layout by name ("ibug68", "mediapipe478", "fp") or from a file of the same schema as
// specs/layouts/*.xml. Throws ParseError (file:line:column) or IoError.
LandmarkLayout load_layout(const std::string& name_or_path, const RegionSet& regions = default_regions());
// Checks: root <layout version="1" name=".." points="N [N...]">; landmark indices below the
// largest count, each given once; regions 1..16; known feature points, each given by at most one
// landmark or derived point; derived, pupil and rigid landmarks that exist; a rule for each
// pupil that every allowed count can use; at most one <rigid from="..">, of two landmarks or more.
LandmarkLayout parse_layout(std::string_view text, const std::string& source = {});

// The built-in layout for a point count: 68 -> ibug68, 468 or 478 -> mediapipe478; nullptr
// for any other count.
const LandmarkLayout* layout_for_count(std::size_t count);
// "68 (ibug68), 468 or 478 (mediapipe478), 84 (fp)": the counts a file's layout is told by
// (layout_for_count's, and every feature point's), for messages.
std::string known_layout_counts();

}  // namespace fapkit
