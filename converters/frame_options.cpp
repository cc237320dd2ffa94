#include "frame_options.hpp"

#include <fmt/core.h>

namespace fapkit::cli {

std::vector<CLI::Option*> FrameOptions::add_to(CLI::App& command) {
  auto* index = command.add_option("--frame", frame, "Use this frame (0-based index)");
  auto* at_apex = command.add_flag("--apex", apex, "Use the apex: the frame of largest in-plane motion (default)");
  auto* median = command.add_flag("--plateau", plateau, "Use the per-FAP median of the frames near the apex");
  index->excludes(at_apex, median);
  at_apex->excludes(median);
  return {index, at_apex, median};
}

FrameChoice FrameOptions::choice() const {
  return frame ? FrameChoice::index : plateau ? FrameChoice::plateau : FrameChoice::apex;
}

std::string FrameOptions::describe(const ChosenFrame& chosen) const {
  if (frame) return fmt::format("frame index {}", *frame);
  if (chosen.plateau)
    return fmt::format("plateau median of frames {}..{} around frame {}{}", chosen.plateau->first, chosen.plateau->last,
                       chosen.frame.number, chosen.plateau->cut ? " (cut at the search window)" : "");
  return fmt::format("apex, frame {}", chosen.frame.number);
}

}  // namespace fapkit::cli
