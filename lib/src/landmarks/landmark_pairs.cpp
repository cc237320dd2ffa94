#include "fapkit/landmarks/landmark_pairs.hpp"

#include <fmt/format.h>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/track_source.hpp"

namespace fapkit {
namespace {

LandmarkFileSet checked(LandmarkFrame frame, const LandmarkReader& reader, const LandmarkInput& input, std::size_t index) {
  LandmarkFileSet set{std::move(frame), {}, reader.format(), index, std::size_t(reader.frames_read())};
  set.layout = resolve_layout(input.layout, reader.format(), set.frame, input.regions);
  check_landmarks(set.frame, set.layout);
  return set;
}

// The same layout for both files of a pair, when each was told from its file.
void check_same_layout(const LandmarkFileSet& neutral, const LandmarkFileSet& expressive) {
  if (neutral.layout.name != expressive.layout.name || neutral.layout.landmarks.size() != expressive.layout.landmarks.size())
    throw ParseError(expressive.frame.where, fmt::format("the set has layout {}, the neutral ({}) {}",
                                                         expressive.layout.name, neutral.frame.where.file,
                                                         neutral.layout.name));
}

}  // namespace

std::string LandmarkPair::describe() const {
  const auto& where = expressive.frame.where;
  if (expressive.frames <= 1 && !apex) return where.file;
  return fmt::format("{}: {}set {} (frame {}, line {})", where.file, apex ? "apex, " : "", expressive.index,
                     expressive.frame.number, where.line);
}

LandmarkPair fit_landmark_pair(const std::string& neutral, const std::string& expressive, const LandmarkPairOptions& options) {
  LandmarkPair pair;
  pair.neutral = read_neutral_set(neutral, options.input);
  const LandmarkFdtFitter fitter(pair.neutral.frame, pair.neutral.layout, options.fit);
  if (options.frame) {
    pair.expressive = read_landmark_set(expressive, options.input, *options.frame);
  } else {
    // The apex: the set of largest in-plane displacement, read a set at a time.
    LandmarkReader reader(expressive, options.input.read);
    LandmarkFrame frame;
    double largest = -1;
    for (std::size_t n = 0; reader.next(frame); ++n) {
      if (n == 0) {
        pair.expressive = checked(frame, reader, options.input, 0);
        check_same_layout(pair.neutral, pair.expressive);
      }
      if (const double size = fitter.displacement(frame); size > largest) {
        largest = size;
        pair.expressive.frame = frame;
        pair.expressive.index = n;
      }
    }
    if (reader.frames_read() == 0) throw_no_landmark_set(expressive, reader);
    pair.expressive.frames = std::size_t(reader.frames_read());
    pair.apex = pair.expressive.frames > 1;
  }
  if (options.frame) check_same_layout(pair.neutral, pair.expressive);
  pair.fdt = fitter.fit(pair.expressive.frame);
  return pair;
}

}  // namespace fapkit
