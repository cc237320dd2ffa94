#pragma once
// A progress bar for long batches, on stderr only when stderr is a terminal, so that pipes,
// logs and tests never see it. Output printed during the batch goes through clear() first.
#include <cstddef>

namespace fapkit::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::size_t total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void show(std::size_t done);
  // Erases the bar's line, so that other text can be printed; show() draws it again.
  void clear();

 private:
  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace fapkit::cli
