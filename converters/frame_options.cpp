#include "frame_options.hpp"

#include <fmt/core.h>

#include "number_checks.hpp"

namespace fapkit::cli {

std::vector<CLI::Option*> FrameOptions::add_to(CLI::App& command) {
  auto* index = command.add_option("--frame", frame, "Use this frame (0-based index)")->check(whole_number_from(0));
  auto* at_apex = command.add_flag("--apex", apex, "Use the apex: the frame of largest in-plane motion (default)");
  auto* median = command.add_flag("--plateau", plateau, "Use the median of the frames near the apex (per FAP; per landmark of a track)");
  index->excludes(at_apex, median);
  at_apex->excludes(median);
  return {index, at_apex, median};
}

FrameChoice FrameOptions::choice() const {
  return frame ? FrameChoice::index : plateau ? FrameChoice::plateau : FrameChoice::apex;
}

std::string FrameOptions::describe_frame(long long number) const {
  if (frame) return fmt::format("frame index {}", *frame);
  return fmt::format("apex, frame {}", number);
}

std::string FrameOptions::describe_plateau(std::size_t first, std::size_t last, long long number, bool cut) const {
  return fmt::format("plateau median of frames {}..{} around frame {}{}", first, last, number,
                     cut ? " (cut at the search window)" : "");
}

}  // namespace fapkit::cli
