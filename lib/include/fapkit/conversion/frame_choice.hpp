#pragma once
// Which frame of a stream to convert: an index, the apex, or the plateau around the apex.
// Each is chosen while the stream is read a frame at a time, in memory that does not grow
// with the stream, so a stream of any length (standard input too) is read once.
#include <cstddef>
#include <optional>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

enum class FrameChoice { index, apex, plateau };
inline constexpr EnumName<FrameChoice> frame_choice_names[] = {
    {FrameChoice::index, "index"}, {FrameChoice::apex, "apex"}, {FrameChoice::plateau, "plateau"}};
constexpr std::span<const EnumName<FrameChoice>> enum_names(FrameChoice) { return frame_choice_names; }

// The frame of largest in-plane displacement (FapToFdtConverter::displacement), the first
// of equals. Frames are added in stream order.
class ApexFinder {
 public:
  explicit ApexFinder(const FapToFdtConverter& converter) : converter_(&converter) {}
  void add(const FapFrame& frame);

  bool empty() const { return frames_ == 0; }
  std::size_t index() const { return index_; }  // of the apex, counted from 0
  const FapFrame& frame() const { return frame_; }
  double displacement() const { return largest_; }

 private:
  const FapToFdtConverter* converter_;
  std::size_t frames_ = 0, index_ = 0;
  double largest_ = -1;
  FapFrame frame_;
};

struct PlateauOptions {
  double fraction = 0.8;  // frames at least this fraction of the apex's displacement belong to it
  // The run is looked for within this many frames on each side of the apex (60 s at 25 fps):
  // what bounds the memory. A run that reaches the bound is cut there and says so.
  std::size_t half_window = 1500;
};

// The contiguous run [first, last] of frames around the apex whose displacement is at least
// `fraction` of the apex's, and their per-FAP median as one frame (each FAP over the frames of
// the run that set it), numbered as the apex.
struct Plateau {
  std::size_t apex = 0, first = 0, last = 0;
  FapFrame median;
  bool cut = false;  // the run reached half_window frames on a side and may go on beyond
};

// One pass in bounded memory: keeps the last 2 x half_window + 1 frames and, once an apex has
// half_window frames after it, the window around it. Frames are added in stream order.
class PlateauFinder {
 public:
  explicit PlateauFinder(const FapToFdtConverter& converter, PlateauOptions options = {});
  void add(const FapFrame& frame);
  // Throws InvalidArgument when no frame was added.
  Plateau result() const;

 private:
  struct Entry {
    std::size_t index = 0;
    double displacement = 0;
    FapFrame frame;
  };
  const FapToFdtConverter* converter_;
  PlateauOptions options_;
  std::vector<Entry> recent_;  // ring of the last frames; frame i at [i % capacity]
  std::vector<Entry> window_;  // the frames around a settled apex
  std::size_t frames_ = 0, apex_ = 0;
  double largest_ = -1;
  bool settled_ = false;  // window_ holds the current apex's window
};

struct ChosenFrame {
  FapFrame frame;              // for a plateau: its median frame
  std::size_t index = 0;       // in the stream, from 0 (a plateau's apex)
  std::size_t stream_frames = 0;
  std::optional<Plateau> plateau;
};

// Reads the reader to the end of its stream (so that an error anywhere in it is reported) and
// returns the chosen frame. Throws InvalidArgument for an empty stream or an index past the
// last frame, located at the reader's file.
ChosenFrame choose_frame(FapReader& reader, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index = 0, const PlateauOptions& plateau = {});
// The same over a stream in memory.
ChosenFrame choose_frame(const FapStream& stream, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index = 0, const PlateauOptions& plateau = {});

}  // namespace fapkit
