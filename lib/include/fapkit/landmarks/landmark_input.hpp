#pragma once
// How landmark files are read for the commands (reader options and layout), and one checked set
// of a file.
#include <optional>
#include <string>

#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/layout.hpp"

namespace fapkit {

struct LandmarkInput {
  LandmarkReadOptions read;
  std::optional<std::string> layout;      // empty: from the file (resolve_layout)
  RegionSet regions = default_regions();  // the owners the fp layout takes
};

// One set of a file, checked against its layout.
struct LandmarkFileSet {
  LandmarkFrame frame;
  LandmarkLayout layout;
  LandmarkFormat format = LandmarkFormat::pts;
  std::size_t index = 0;   // of the file's usable sets, 0-based
  std::size_t frames = 0;  // usable sets of the file that were read to find it
};

// The set `index` of a file (0-based over its usable sets). Throws ParseError (also for a file
// without a usable set), IoError, or InvalidArgument when the file has fewer sets.
LandmarkFileSet read_landmark_set(const std::string& path, const LandmarkInput& input, std::size_t index = 0);

// ParseError at the file: it gave no set (the reader's rows were all skipped, or it had none).
[[noreturn]] void throw_no_landmark_set(const std::string& path, const LandmarkReader& reader);

}  // namespace fapkit
