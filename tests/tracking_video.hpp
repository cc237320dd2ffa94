#pragma once
// The project's own test video: samples/face.png warped through the smile of samples/smile.fdt
// (fapkit warp --animate) along an intensity curve (rest, a rise, a hold, a fall, rest), encoded
// as H.264 in MP4 (moov first) by Debian's ffmpeg command. Tests that need it are skipped where
// ffmpeg is not installed.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "support.hpp"

namespace fapkit::test {

inline bool have_ffmpeg() { return std::system("ffmpeg -version >/dev/null 2>&1") == 0; }

// The intensity steps of the warped pictures, 0..steps.
inline constexpr int smile_steps = 8;

// Per frame, the smile's intensity step (0 = neutral): `rest` frames at rest, a rise and a fall
// of smile_steps frames, `hold` frames at the full smile (0.9 of the table: beyond, the table
// folds this face), rest again.
inline std::vector<int> smile_curve(int rest = 12, int hold = 12, int rest_after = 11) {
  std::vector<int> steps(std::size_t(rest), 0);
  for (int k = 1; k <= smile_steps; ++k) steps.push_back(k);
  steps.insert(steps.end(), std::size_t(hold), smile_steps);
  for (int k = smile_steps - 1; k > 0; --k) steps.push_back(k);
  steps.insert(steps.end(), std::size_t(rest_after), 0);
  return steps;
}

inline constexpr double smile_intensity = 0.9;
inline constexpr int smile_fps = 25;

// Writes the video of `curve` (a step per frame; -1: a blank grey frame, no face) as dir/name,
// with the warped pictures dir/step-000.png ... beside it.
inline std::string make_smile_video(const TempDir& dir, const std::vector<int>& curve, const std::string& name = "smile.mp4") {
  const std::string steps = (dir / "step.png").string();
  if (!fs::exists(dir / "step-000.png")) {
    const auto warped = run_fapkit({"warp", (source_dir() / "samples/face.png").string(), "--landmarks",
                                    (source_dir() / "samples/face.pts").string(), "--layout", "fp",
                                    (source_dir() / "samples/smile.fdt").string(), "--intensity",
                                    fmt::format("{}", smile_intensity), "--animate", std::to_string(smile_steps + 1), "-o",
                                    steps, "-q"});
    REQUIRE_MESSAGE(warped.exit_code == 0, warped.err);
  }
  const fs::path frames = dir / (name + ".frames");
  fs::create_directories(frames);
  // A blank frame is the neutral picture, painted over by ffmpeg's drawbox below.
  for (std::size_t i = 0; i < curve.size(); ++i)
    fs::copy_file(dir / fmt::format("step-{:03d}.png", std::max(curve[i], 0)), frames / fmt::format("{:04d}.png", i));
  const std::string video = (dir / name).string();
  // Blank frames: ffmpeg's drawbox over every frame whose index is listed.
  std::string blank;
  for (std::size_t i = 0; i < curve.size(); ++i)
    if (curve[i] < 0) blank += fmt::format("{}eq(n\\,{})", blank.empty() ? "" : "+", i);
  const std::string filter = blank.empty() ? "" : fmt::format(" -vf \"drawbox=c=gray:t=fill:enable='{}'\"", blank);
  const std::string command =
      fmt::format("ffmpeg -v error -y -framerate {} -i '{}/%04d.png'{} -c:v libx264 -pix_fmt yuv420p -movflags +faststart '{}'",
                  smile_fps, frames.string(), filter, video);
  REQUIRE_MESSAGE(std::system(command.c_str()) == 0, command);
  return video;
}

}  // namespace fapkit::test
