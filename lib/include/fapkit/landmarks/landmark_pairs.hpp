#pragma once
// Landmark files to Facial Deformation Tables (fapkit landmarks2fdt): a subject's neutral and
// expressive files, in any supported format, give one table; several subjects give the mean
// +- std table. A file that holds a sequence gives one set: for the neutral, the least deformed
// frame of its first seconds (neutral_frame.hpp); for the expressive, a chosen frame or the apex
// (the frame of largest in-plane displacement from the neutral).
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

// How landmark files are read: reader options, and the layout (empty: from the file).
struct LandmarkInput {
  LandmarkReadOptions read;
  std::optional<std::string> layout;
  RegionSet regions = default_regions();  // the owners the fp layout takes
};

// One set of a file, checked against its layout.
struct LandmarkFileSet {
  LandmarkFrame frame;
  LandmarkLayout layout;
  LandmarkFormat format = LandmarkFormat::pts;
  std::size_t index = 0;   // of the file's usable sets, 0-based
  std::size_t frames = 0;  // usable sets the file holds (counted as far as it was read)
};

// The set `index` of a file (0-based over its usable sets). Throws ParseError, IoError, or
// InvalidArgument when the file has fewer sets.
LandmarkFileSet read_landmark_set(const std::string& path, const LandmarkInput& input, std::size_t index = 0);
// The neutral of a file: its only set, or the least deformed of a sequence's first seconds.
LandmarkFileSet read_neutral_set(const std::string& path, const LandmarkInput& input);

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
