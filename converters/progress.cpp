#include "progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace fapkit::cli {
namespace {

constexpr auto quiet_start = std::chrono::seconds(1);
constexpr auto redraw_interval = std::chrono::milliseconds(100);
constexpr std::size_t bar_width = 40;

}  // namespace

ProgressBar::ProgressBar(std::size_t total, std::string unit)
    : total_(total), unit_(std::move(unit)), enabled_(isatty(fileno(stderr)) != 0), start_(Clock::now()) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::show(std::size_t done) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < quiet_start || (drawn_ && now - last_drawn_ < redraw_interval && done != total_)) return;
  if (total_ == 0) {
    fmt::print(stderr, "\r{} {}", done, unit_);
  } else {
    const std::size_t filled = std::min(done, total_) * bar_width / total_;
    fmt::print(stderr, "\r[{}{}] {}/{} {}", std::string(filled, '#'), std::string(bar_width - filled, ' '), done, total_,
               unit_);
  }
  std::fflush(stderr);
  drawn_ = true;
  last_drawn_ = now;
}

void ProgressBar::clear() {
  if (!drawn_) return;
  fmt::print(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace fapkit::cli
