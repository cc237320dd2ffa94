#include "progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace fapkit::cli {
namespace {

constexpr auto default_quiet_start = std::chrono::seconds(1);
constexpr auto redraw_interval = std::chrono::milliseconds(100);
constexpr std::size_t bar_width = 40;

// FAPKIT_PROGRESS_DELAY (seconds, >= 0) moves the moment the bar appears: 0 shows it from
// the first unit, which is how a test sees it on a machine fast enough to finish in a second.
// A value that is not a number of seconds leaves the default.
std::chrono::steady_clock::duration quiet_start() {
  const char* text = std::getenv("FAPKIT_PROGRESS_DELAY");
  if (text == nullptr || *text == '\0') return default_quiet_start;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (*end != '\0' || !(seconds >= 0.0) || seconds > 1e6) return default_quiet_start;
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

ProgressBar::ProgressBar(std::size_t total, std::string unit)
    : total_(total),
      unit_(std::move(unit)),
      enabled_(isatty(fileno(stderr)) != 0),
      quiet_start_(quiet_start()),
      start_(Clock::now()) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::show(std::size_t done) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < quiet_start_ || (drawn_ && now - last_drawn_ < redraw_interval && done != total_)) return;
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
