#include "fapkit/landmarks/landmark_input.hpp"

#include <fmt/format.h>

#include "fapkit/landmarks/landmark_set.hpp"

namespace fapkit {

void throw_no_landmark_set(const std::string& path, const LandmarkReader& reader) {
  throw ParseError({path}, reader.skipped() > 0
                               ? fmt::format("no usable landmark set: all {} rows were skipped", reader.skipped())
                               : std::string("no landmark set"));
}

LandmarkFileSet read_landmark_set(const std::string& path, const LandmarkInput& input, std::size_t index) {
  LandmarkReader reader(path, input.read);
  LandmarkFrame frame;
  for (std::size_t n = 0; reader.next(frame); ++n)
    if (n == index) {
      LandmarkLayout layout = resolve_layout(input.layout, reader.format(), frame, input.regions);
      LandmarkFileSet set{std::move(frame), std::move(layout), reader.format(), index, std::size_t(reader.frames_read())};
      check_landmarks(set.frame, set.layout);
      return set;
    }
  if (reader.frames_read() == 0) throw_no_landmark_set(path, reader);
  throw InvalidArgument({path}, fmt::format("set {} is past the file's last usable set ({})", index, reader.frames_read() - 1));
}

}  // namespace fapkit
