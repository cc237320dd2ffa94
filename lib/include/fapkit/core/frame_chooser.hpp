#pragma once
// Which frame of a sequence to use: an index, the apex (the frame of largest displacement, the
// first of equals) or the plateau around the apex. Each is chosen while the sequence is read a
// frame at a time, in memory that does not grow with it, so a sequence of any length (standard
// input too) is read once. Generic over what a frame is: the caller says how large a frame's
// displacement is and what the median of a run of frames is (FAP frames:
// conversion/frame_choice.hpp; landmark sets: landmarks/track_to_fdt.hpp).
#include <algorithm>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/core/error.hpp"

namespace fapkit {

enum class FrameChoice { index, apex, plateau };
inline constexpr EnumName<FrameChoice> frame_choice_names[] = {
    {FrameChoice::index, "index"}, {FrameChoice::apex, "apex"}, {FrameChoice::plateau, "plateau"}};
constexpr std::span<const EnumName<FrameChoice>> enum_names(FrameChoice) { return frame_choice_names; }

struct PlateauOptions {
  double fraction = 0.8;  // frames at least this fraction of the apex's displacement belong to it
  // The run is looked for within this many frames on each side of the apex (60 s at 25 fps):
  // what bounds the memory. A run that reaches the bound is cut there and says so.
  std::size_t half_window = 1500;
};

// The contiguous run [first, last] of frames around the apex whose displacement is at least
// `fraction` of the apex's, and their median as one frame.
template <class Frame>
struct PlateauOf {
  std::size_t apex = 0, first = 0, last = 0;
  Frame median;
  bool cut = false;  // the run reached half_window frames on a side and may go on beyond
};

template <class Frame>
struct ChosenOf {
  Frame frame;                 // for a plateau: its median frame
  std::size_t index = 0;       // in the sequence, from 0 (a plateau's apex)
  std::size_t stream_frames = 0;
  std::optional<PlateauOf<Frame>> plateau;
};

// How far a frame is displaced from the neutral.
template <class Frame>
using FrameSize = std::function<double(const Frame&)>;
// The median of a run of frames (in order), as one frame; `apex` is the run's apex frame.
template <class Frame>
using FrameMedian = std::function<Frame(const std::vector<const Frame*>& run, const Frame& apex)>;

// The frame of largest displacement, the first of equals. Frames are added in order.
template <class Frame>
class ApexFinderOf {
 public:
  explicit ApexFinderOf(FrameSize<Frame> size) : size_(std::move(size)) {}
  void add(const Frame& frame) {
    const double size = size_(frame);
    if (size > largest_) largest_ = size, index_ = frames_, frame_ = frame;
    ++frames_;
  }

  bool empty() const { return frames_ == 0; }
  std::size_t index() const { return index_; }  // of the apex, counted from 0
  const Frame& frame() const { return frame_; }
  double displacement() const { return largest_; }

 private:
  FrameSize<Frame> size_;
  std::size_t frames_ = 0, index_ = 0;
  double largest_ = -1;
  Frame frame_;
};

// One pass in bounded memory: keeps the last 2 x half_window + 1 frames and, once an apex has
// half_window frames after it, the window around it. Frames are added in order.
template <class Frame>
class PlateauFinderOf {
 public:
  // Throws InvalidArgument for a fraction outside 0..1.
  PlateauFinderOf(FrameSize<Frame> size, FrameMedian<Frame> median, PlateauOptions options = {})
      : size_(std::move(size)), median_(std::move(median)), options_(options) {
    if (!(options_.fraction >= 0 && options_.fraction <= 1))
      throw InvalidArgument({}, "the plateau fraction " + std::to_string(options_.fraction) + " is outside 0..1");
  }

  void add(const Frame& frame) {
    const std::size_t capacity = 2 * options_.half_window + 1;
    const double size = size_(frame);
    Entry entry{frames_, size, frame};
    if (recent_.size() < capacity)
      recent_.push_back(std::move(entry));
    else
      recent_[frames_ % capacity] = std::move(entry);
    if (size > largest_) largest_ = size, apex_ = frames_, settled_ = false;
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

  // Throws InvalidArgument when no frame was added.
  PlateauOf<Frame> result() const {
    if (frames_ == 0) throw InvalidArgument({}, "the stream has no frames");
    std::vector<const Entry*> around;
    for (const Entry& kept : settled_ ? window_ : recent_)
      if (kept.index + options_.half_window >= apex_ && kept.index <= apex_ + options_.half_window) around.push_back(&kept);
    std::sort(around.begin(), around.end(), [](const Entry* a, const Entry* b) { return a->index < b->index; });
    const auto apex_at = std::size_t(
        std::find_if(around.begin(), around.end(), [&](const Entry* e) { return e->index == apex_; }) - around.begin());
    const double threshold = options_.fraction * largest_;
    std::size_t first = apex_at, last = apex_at;
    while (first > 0 && around[first - 1]->displacement >= threshold) --first;
    while (last + 1 < around.size() && around[last + 1]->displacement >= threshold) ++last;

    PlateauOf<Frame> plateau{apex_, around[first]->index, around[last]->index, {}, false};
    plateau.cut = (first == 0 && plateau.first > 0) || (last + 1 == around.size() && plateau.last + 1 < frames_);
    std::vector<const Frame*> run;
    for (std::size_t k = first; k <= last; ++k) run.push_back(&around[k]->frame);
    plateau.median = median_(run, around[apex_at]->frame);
    return plateau;
  }

 private:
  struct Entry {
    std::size_t index = 0;
    double displacement = 0;
    Frame frame;
  };
  FrameSize<Frame> size_;
  FrameMedian<Frame> median_;
  PlateauOptions options_;
  std::vector<Entry> recent_;  // ring of the last frames; frame i at [i % capacity]
  std::vector<Entry> window_;  // the frames around a settled apex
  std::size_t frames_ = 0, apex_ = 0;
  double largest_ = -1;
  bool settled_ = false;  // window_ holds the current apex's window
};

// Feeds every frame to the finder the choice needs and keeps the indexed frame.
template <class Frame>
class FrameChooser {
 public:
  FrameChooser(FrameSize<Frame> size, FrameMedian<Frame> median, FrameChoice choice, std::size_t index = 0,
               const PlateauOptions& plateau = {})
      : choice_(choice), index_(index), apex_(size), plateau_(size, std::move(median), plateau) {}

  void add(const Frame& frame) {
    if (choice_ == FrameChoice::apex) apex_.add(frame);
    if (choice_ == FrameChoice::plateau) plateau_.add(frame);
    if (choice_ == FrameChoice::index && frames_ == index_) indexed_ = frame;
    ++frames_;
  }

  // Throws InvalidArgument located at `source` for no frames or an index past the last frame.
  ChosenOf<Frame> result(const std::string& source) const {
    if (frames_ == 0) throw InvalidArgument({source}, "the stream has no frames");
    ChosenOf<Frame> chosen;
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
          throw InvalidArgument({source}, "frame " + std::to_string(index_) + " is past the last frame (" +
                                              std::to_string(frames_ - 1) + ")");
        chosen.frame = indexed_;
        chosen.index = index_;
        break;
    }
    return chosen;
  }

 private:
  FrameChoice choice_;
  std::size_t index_, frames_ = 0;
  ApexFinderOf<Frame> apex_;
  PlateauFinderOf<Frame> plateau_;
  Frame indexed_;
};

}  // namespace fapkit
