#pragma once
// Animation scripts: a text timeline of expression events (docs/animation-scripts.md).
//
//   # a smile, then a surprise over its end
//   0.0 joy intensity 0.8 onset 0.4 hold 1.0 offset 0.6
//   1.5 surprise intensity 0.5 onset 0.3 hold 0.5 offset 0.3
//   2.0 tables/wink.fdt hold 0.2
//
// One event per line: its start in seconds, an expression of the library or the path of an
// FDT file (relative to the script's folder), then keyword values in any order, each at most
// once: intensity (>= 0), onset, hold, offset (seconds >= 0); omitted ones take fdt2fap's
// defaults (AnimationOptions). `#` starts a comment; blank lines are skipped. The stream runs
// from 0 to the end of the last event; at time t every event contributes its table blended
// toward identity by envelope(t - start) x intensity, and the contributions add, as the two
// expressions of FAP 2 do, so one event alone is exactly animate_fdt.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/library.hpp"

namespace fapkit {

struct ScriptEvent {
  double start = 0;
  std::string target;  // an expression name, or an FDT path as written
  bool is_path = false;  // target holds a '/' or ends in .fdt, .csv or .txt
  AnimationOptions timing;  // onset, hold, offset, intensity (fps unused)
  SourceLocation where;     // of the target
  double end() const { return start + timing.onset + timing.hold + timing.offset; }
};

struct AnimationScript {
  std::string file;  // as given; FDT paths are relative to its folder
  std::vector<ScriptEvent> events;  // in file order
  double duration() const;          // the end of the last event
};

// Throws ParseError at file:line:column for anything the grammar does not take, for a
// script without events, and (at the file) for a file that is of another kind.
AnimationScript parse_animation_script(std::string_view text, const std::string& file);
AnimationScript read_animation_script(const std::string& path);

// The frames of a script, one at a time in constant memory (the events and one FAP frame per
// distinct table are held). Tables are resolved when it is made: a name from the library, a path
// read as an FDT; a name the library lacks or an unreadable table is a ParseError at the event.
class ScriptAnimator {
 public:
  ScriptAnimator(const AnimationScript& script, const ExpressionLibrary& library, const FdtToFapConverter& converter,
                 double fps);

  // round(duration x fps) + 1 frames numbered from 0.
  long long frame_count() const { return frames_; }
  // The next frame: every FAP the converter gives, rounded as a .fap file carries it (negative
  // values of unidirectional FAPs become 0); false after the last. Frames come in order.
  bool next(FapFrame& frame);
  // The weights of the events at time t (seconds), in the script's order: envelope x intensity.
  std::vector<double> weights(double t) const;

 private:
  struct Active {
    const ScriptEvent* event;
    const FapFrame* faps;
  };
  std::vector<ScriptEvent> events_;  // in the script's order
  std::vector<std::unique_ptr<FapFrame>> tables_;  // one per distinct target
  std::vector<std::size_t> order_;     // event indices by start
  std::vector<const FapFrame*> faps_;  // the table of events_[order_[k]]
  FapFrame zero_;
  double fps_;
  long long frames_ = 0, index_ = 0;
  std::size_t pending_ = 0;  // the first event not yet started
  std::vector<Active> active_;
};

}  // namespace fapkit
