#include "progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace fapkit::cli {
namespace {

// A handful of files finish before a bar would be worth seeing.
constexpr std::size_t min_files_for_bar = 8;
constexpr std::size_t bar_width = 40;

}  // namespace

ProgressBar::ProgressBar(std::size_t total)
    : total_(total), enabled_(total > min_files_for_bar && isatty(fileno(stderr))) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::show(std::size_t done) {
  if (!enabled_) return;
  std::size_t filled = total_ ? done * bar_width / total_ : bar_width;
  fmt::print(stderr, "\r[{}{}] {}/{}", std::string(filled, '#'), std::string(bar_width - filled, ' '), done, total_);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::clear() {
  if (!drawn_) return;
  fmt::print(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace fapkit::cli
