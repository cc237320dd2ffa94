#pragma once
// How an operation reads landmark files, images and videos among them: the reader's options,
// the layout, how the tables are fitted and how the face tracker finds a face. The command line's
// landmark options and Python's keyword arguments fill one of these; the defaults are here once.
#include <optional>
#include <string>

#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/tracking/face_tracker.hpp"

namespace fapkit {

struct LandmarkRequest {
  std::optional<std::string> layout;  // empty: from the file's point count
  LandmarkReadOptions read;           // its detector is set from `tracker` by input()
  LandmarkFitOptions fit;
  FaceTrackerOptions tracker;         // for images and videos

  // The reader's input on these regions: images and videos are read through the face tracker,
  // warnings go to `warnings`.
  LandmarkInput input(const RegionSet& regions, const WarningSink& warnings) const;
  LandmarkPairOptions pair_options(const RegionSet& regions, const WarningSink& warnings) const;
};

}  // namespace fapkit
