#include "fapkit/landmarks/landmark_pairs.hpp"

#include <fmt/format.h>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/neutral_frame.hpp"
#include "fapkit/landmarks/track_time.hpp"

namespace fapkit {
namespace {

[[noreturn]] void no_usable_set(const std::string& path, const LandmarkReader& reader) {
  throw ParseError({path}, reader.skipped() > 0
                               ? fmt::format("no usable landmark set: all {} rows were skipped", reader.skipped())
                               : std::string("no landmark set"));
}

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

LandmarkFileSet read_landmark_set(const std::string& path, const LandmarkInput& input, std::size_t index) {
  LandmarkReader reader(path, input.read);
  LandmarkFrame frame;
  for (std::size_t n = 0; reader.next(frame); ++n)
    if (n == index) return checked(std::move(frame), reader, input, index);
  if (reader.frames_read() == 0) no_usable_set(path, reader);
  throw InvalidArgument({path}, fmt::format("set {} is past the file's last usable set ({})", index, reader.frames_read() - 1));
}

LandmarkFileSet read_neutral_set(const std::string& path, const LandmarkInput& input) {
  LandmarkReader reader(path, input.read);
  std::vector<LandmarkFrame> first;
  LandmarkFrame frame;
  while (first.size() < timestamp_frames && reader.next(frame)) first.push_back(frame);
  if (first.empty()) no_usable_set(path, reader);
  const LandmarkLayout layout = resolve_layout(input.layout, reader.format(), first.front(), input.regions);
  const std::size_t candidates = frames_in(neutral_search_seconds, track_rate(first).fps, first.size());
  const NeutralChoice choice = choose_neutral(std::span(first).first(candidates), layout);
  return {first[choice.index], layout, reader.format(), choice.index, first.size()};
}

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
    if (reader.frames_read() == 0) no_usable_set(expressive, reader);
    pair.expressive.frames = std::size_t(reader.frames_read());
    pair.apex = pair.expressive.frames > 1;
  }
  if (options.frame) check_same_layout(pair.neutral, pair.expressive);
  pair.fdt = fitter.fit(pair.expressive.frame);
  return pair;
}

}  // namespace fapkit
