#pragma once
// Landmark files to Facial Deformation Tables (fapkit landmarks2fdt): a subject's neutral and
// expressive files, in any supported format, give one table; several subjects give the mean
// +- std table. A file that holds a sequence gives one set: for the neutral, a frame of the rest
// it opens with (read_neutral_set); for the expressive, a chosen frame or the apex
// (the frame of largest in-plane displacement from the neutral).
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_input.hpp"

namespace fapkit {

struct LandmarkPairOptions {
  LandmarkInput input;
  LandmarkFitOptions fit;
  // The expressive file's set (0-based over its usable sets); empty: the apex of a sequence.
  std::optional<std::size_t> frame;
};

struct LandmarkPair {
  FrameFdt fdt;
  LandmarkFileSet neutral, expressive;
  bool apex = false;  // the expressive set is the sequence's apex
  // "apex, set 41 (frame 42, line 43)", for reports.
  std::string describe() const;
};

// Throws ParseError where a file is malformed or the two files' layouts differ, IoError,
// InvalidArgument for a frame past the file's last.
LandmarkPair fit_landmark_pair(const std::string& neutral, const std::string& expressive, const LandmarkPairOptions& options);

}  // namespace fapkit
