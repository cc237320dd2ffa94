#include "fapkit/operations/landmark_request.hpp"

#include "fapkit/tracking/media_landmarks.hpp"

namespace fapkit {

LandmarkInput LandmarkRequest::input(const RegionSet& regions, const WarningSink& warnings) const {
  LandmarkInput input;
  input.read = read;
  input.read.warnings = warnings;
  input.read.detector = face_tracker_detector(tracker);
  input.layout = layout;
  input.regions = regions;
  return input;
}

LandmarkPairOptions LandmarkRequest::pair_options(const RegionSet& regions, const WarningSink& warnings) const {
  return {input(regions, warnings), fit, {}};
}

}  // namespace fapkit
