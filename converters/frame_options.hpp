#pragma once
// Which frame of a stream a command works on.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/frame_choice.hpp"

namespace fapkit::cli {

// --frame N | --apex | --plateau: which frame of a stream a command works on (default apex).
struct FrameOptions {
  std::optional<std::size_t> frame;
  bool apex = false, plateau = false;

  // Adds the three options, mutually exclusive; returns them so that a command can exclude
  // its own options from them too.
  std::vector<CLI::Option*> add_to(CLI::App& command);
  FrameChoice choice() const;
  std::size_t index() const { return frame.value_or(0); }
  // How the chosen frame (of a stream or a track) is described in reports.
  template <class Frame>
  std::string describe(const ChosenOf<Frame>& chosen) const {
    if (!chosen.plateau) return describe_frame(chosen.frame.number);
    return describe_plateau(chosen.plateau->first, chosen.plateau->last, chosen.frame.number, chosen.plateau->cut);
  }
  std::string describe_frame(long long number) const;
  std::string describe_plateau(std::size_t first, std::size_t last, long long number, bool cut) const;
};

}  // namespace fapkit::cli
