#include "fapkit/landmarks/track_source.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/neutral_frame.hpp"

namespace fapkit {

struct TrackSource::Impl {
  Impl(const std::string& path, const TrackSourceOptions& options) : reader(path, options.input.read) {
    LandmarkFrame frame;
    while (first.size() < timestamp_frames && reader.next(frame)) first.push_back(frame);
    if (first.empty()) throw_no_landmark_set(path, reader);
    layout = resolve_layout(options.input.layout, reader.format(), first.front(), options.input.regions);
    rate = track_rate(first);
    if (options.fps) {
      if (!(*options.fps > 0) || !std::isfinite(*options.fps))
        throw InvalidArgument({}, fmt::format("fps must be positive, not {}", *options.fps));
      rate = {*options.fps, false, {}};
    }
    if (options.neutral_file) {
      const LandmarkFileSet set = read_neutral_set(*options.neutral_file, options.input);
      if (set.layout.name != layout.name)
        throw ParseError(set.frame.where,
                         fmt::format("the neutral has layout {}, the track ({}) {}", set.layout.name, path, layout.name));
      neutral = {set.frame, *options.neutral_file, set.index, set.frames > 1, 0, set.frames};
    } else if (options.neutral_frame) {
      const std::size_t index = *options.neutral_frame;
      const LandmarkFrame chosen =
          index < first.size() ? first[index] : read_landmark_set(path, options.input, index).frame;
      neutral = {chosen, path, index, false, 0, 1};
    } else {
      const std::size_t candidates = frames_in(neutral_search_seconds, rate.fps, first.size());
      const NeutralChoice choice = choose_neutral(std::span(first).first(candidates), layout);
      neutral = {first[choice.index], path, choice.index, true, choice.deformation, candidates, choice.resting};
    }
    check_landmarks(neutral.frame, layout);
  }

  LandmarkReader reader;
  std::vector<LandmarkFrame> first;  // read ahead; given from first[given] while given < first.size()
  LandmarkLayout layout;
  TrackRate rate;
  TrackNeutral neutral;
  std::size_t given = 0;
};

TrackSource::TrackSource(const std::string& path, const TrackSourceOptions& options)
    : impl_(std::make_unique<Impl>(path, options)) {}
TrackSource::~TrackSource() = default;

const LandmarkLayout& TrackSource::layout() const { return impl_->layout; }
LandmarkFormat TrackSource::format() const { return impl_->reader.format(); }
const TrackNeutral& TrackSource::neutral() const { return impl_->neutral; }
const TrackRate& TrackSource::rate() const { return impl_->rate; }
const std::string& TrackSource::name() const { return impl_->reader.name(); }

bool TrackSource::next(LandmarkFrame& frame) {
  if (impl_->given < impl_->first.size()) {
    frame = std::move(impl_->first[impl_->given]);
  } else {
    if (!impl_->first.empty()) std::vector<LandmarkFrame>().swap(impl_->first);
    if (!impl_->reader.next(frame)) return false;
  }
  ++impl_->given;
  return true;
}

std::size_t TrackSource::frames_read() const { return impl_->given; }
long long TrackSource::skipped() const { return impl_->reader.skipped(); }
TrackInfo TrackSource::info() const { return {layout().name, neutral(), rate(), frames_read(), skipped()}; }

LandmarkFileSet read_neutral_set(const std::string& path, const LandmarkInput& input) {
  TrackSourceOptions options;
  options.input = input;
  const TrackSource source(path, options);
  return {source.neutral().frame, source.layout(), source.format(), source.neutral().index, source.neutral().candidates};
}

}  // namespace fapkit
