#pragma once
// A progress bar for long jobs (many files, the frames of a long animation, a video), on
// stderr only when stderr is a terminal, so that pipes, logs and tests never see it. It
// appears once the job has run a second (shorter jobs finish before it would be worth seeing;
// FAPKIT_PROGRESS_DELAY=SECONDS changes that) and is redrawn at most ten times a second. Output printed during the job goes through
// clear() first.
#include <chrono>
#include <cstddef>
#include <string>

namespace fapkit::cli {

class ProgressBar {
 public:
  // total: the units of work (0: unknown, a count alone is shown); unit: what they are ("frames").
  explicit ProgressBar(std::size_t total, std::string unit = "files");
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void show(std::size_t done);
  // Erases the bar's line, so that other text can be printed; show() draws it again.
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  std::string unit_;
  bool enabled_;
  bool drawn_ = false;
  Clock::duration quiet_start_;
  Clock::time_point start_, last_drawn_;
};

}  // namespace fapkit::cli
