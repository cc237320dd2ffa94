#include "fapkit/conversion/frame_choice.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/median.hpp"

namespace fapkit {
namespace {

using detail::median;

// Feeds every frame to the finder that the choice needs and keeps the indexed frame.
class Chooser {
 public:
  Chooser(const FapToFdtConverter& converter, FrameChoice choice, std::size_t index, const PlateauOptions& plateau)
      : choice_(choice), index_(index), apex_(converter), plateau_(converter, plateau) {}

  void add(const FapFrame& frame) {
    if (choice_ == FrameChoice::apex) apex_.add(frame);
    if (choice_ == FrameChoice::plateau) plateau_.add(frame);
    if (choice_ == FrameChoice::index && frames_ == index_) indexed_ = frame;
    ++frames_;
  }

  ChosenFrame result(const std::string& source) const {
    if (frames_ == 0) throw InvalidArgument({source}, "the stream has no frames");
    ChosenFrame chosen;
    chosen.stream_frames = frames_;
    switch (choice_) {
      case FrameChoice::apex:
        chosen.frame = apex_.frame();
        chosen.index = apex_.index();
        break;
      case FrameChoice::plateau:
        chosen.plateau = plateau_.result();
        chosen.frame = chosen.plateau->median;
        chosen.index = chosen.plateau->apex;
        break;
      case FrameChoice::index:
        if (index_ >= frames_)
          throw InvalidArgument({source},
                                fmt::format("frame {} is past the last frame ({})", index_, frames_ - 1));
        chosen.frame = indexed_;
        chosen.index = index_;
        break;
    }
    return chosen;
  }

 private:
  FrameChoice choice_;
  std::size_t index_, frames_ = 0;
  ApexFinder apex_;
  PlateauFinder plateau_;
  FapFrame indexed_;
};

}  // namespace

void ApexFinder::add(const FapFrame& frame) {
  const double size = converter_->displacement(frame);
  if (size > largest_) {
    largest_ = size;
    index_ = frames_;
    frame_ = frame;
  }
  ++frames_;
}

PlateauFinder::PlateauFinder(const FapToFdtConverter& converter, PlateauOptions options)
    : converter_(&converter), options_(options) {
  if (!(options_.fraction >= 0 && options_.fraction <= 1))
    throw InvalidArgument({}, fmt::format("the plateau fraction {} is outside 0..1", options_.fraction));
}

void PlateauFinder::add(const FapFrame& frame) {
  const std::size_t capacity = 2 * options_.half_window + 1;
  const double size = converter_->displacement(frame);
  Entry entry{frames_, size, frame};
  if (recent_.size() < capacity)
    recent_.push_back(std::move(entry));
  else
    recent_[frames_ % capacity] = std::move(entry);
  if (size > largest_) {
    largest_ = size;
    apex_ = frames_;
    settled_ = false;
  }
  if (!settled_ && frames_ == apex_ + options_.half_window) {
    // The apex has all the frames after it that its window can hold: keep the window, so that
    // later frames may pass through the ring.
    window_.clear();
    for (const Entry& kept : recent_)
      if (kept.index + options_.half_window >= apex_) window_.push_back(kept);
    std::sort(window_.begin(), window_.end(), [](const Entry& a, const Entry& b) { return a.index < b.index; });
    settled_ = true;
  }
  ++frames_;
}

Plateau PlateauFinder::result() const {
  if (frames_ == 0) throw InvalidArgument({}, "the stream has no frames");
  std::vector<const Entry*> around;
  for (const Entry& kept : settled_ ? window_ : recent_)
    if (kept.index + options_.half_window >= apex_ && kept.index <= apex_ + options_.half_window)
      around.push_back(&kept);
  std::sort(around.begin(), around.end(), [](const Entry* a, const Entry* b) { return a->index < b->index; });
  const auto apex_at = std::size_t(std::find_if(around.begin(), around.end(),
                                                [&](const Entry* e) { return e->index == apex_; }) -
                                   around.begin());
  const double threshold = options_.fraction * largest_;
  std::size_t first = apex_at, last = apex_at;
  while (first > 0 && around[first - 1]->displacement >= threshold) --first;
  while (last + 1 < around.size() && around[last + 1]->displacement >= threshold) ++last;

  Plateau plateau{apex_, around[first]->index, around[last]->index, {}, false};
  plateau.cut = (first == 0 && plateau.first > 0) || (last + 1 == around.size() && plateau.last + 1 < frames_);
  plateau.median.number = around[apex_at]->frame.number;
  std::vector<double> values;
  for (int fap = 3; fap <= fap_count; ++fap) {
    values.clear();
    for (std::size_t k = first; k <= last; ++k)
      if (around[k]->frame.has(fap)) values.push_back(around[k]->frame.value(fap));
    if (!values.empty()) plateau.median.set(fap, median(values));
  }
  return plateau;
}

ChosenFrame choose_frame(FapReader& reader, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index, const PlateauOptions& plateau) {
  Chooser chooser(converter, choice, index, plateau);
  FapFrame frame;
  while (reader.next(frame)) chooser.add(frame);
  return chooser.result(reader.name());
}

ChosenFrame choose_frame(const FapStream& stream, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index, const PlateauOptions& plateau) {
  Chooser chooser(converter, choice, index, plateau);
  for (const FapFrame& frame : stream.frames) chooser.add(frame);
  return chooser.result(stream.header.name);
}

}  // namespace fapkit
