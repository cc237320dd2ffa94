#include "fapkit/streams/fap_resample.hpp"

#include <fmt/format.h>

#include <cmath>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_timing.hpp"
#include "fapkit/streams/fap_unmasked.hpp"

namespace fapkit {

FapStream resample(const FapStream& stream, double fps) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw InvalidArgument({}, fmt::format("frame rate must be a positive number, not {}", fps));
  FapStream out;
  out.header.present = true;
  out.header.name = stream.header.name;
  out.header.fps = fps;
  if (stream.frames.empty()) return out;

  // Every input frame as a whole pose, with the FAPs set so far.
  std::vector<FapFrame> held = stream.frames;
  std::vector<std::bitset<fap_count + 1>> known(held.size());
  UnmaskedResolver resolver(UnmaskedPolicy::hold);
  std::bitset<fap_count + 1> set_so_far;
  for (std::size_t i = 0; i < held.size(); ++i) {
    set_so_far |= held[i].mask;
    known[i] = set_so_far;
    resolver.resolve(held[i]);
  }

  const FapTimeBase time = time_base(stream);
  const double end = time.seconds(stream.frames.back().number);
  std::size_t at = 0;  // the latest input frame at or before t
  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) / fps;
    if (t > end + 1e-9) break;
    while (at + 1 < held.size() && time.seconds(held[at + 1].number) <= t + 1e-9) ++at;
    const FapFrame& before = stream.frames[at];
    FapFrame frame;
    frame.number = k;
    if (before.has(1)) frame.set(1, before.value(1)), frame.viseme = before.viseme;
    if (before.has(2)) frame.set(2, before.value(2)), frame.expression = before.expression;
    const bool between = at + 1 < held.size();
    double weight = 0;
    if (between) {
      double t0 = time.seconds(held[at].number), t1 = time.seconds(held[at + 1].number);
      weight = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
    }
    for (int fap = 3; fap <= fap_count; ++fap) {
      if (!known[at].test(static_cast<std::size_t>(fap))) continue;
      double v0 = held[at].value(fap);
      double v1 = between ? held[at + 1].value(fap) : v0;
      frame.set(fap, std::nearbyint(v0 + weight * (v1 - v0)));
    }
    out.frames.push_back(frame);
  }
  return out;
}

}  // namespace fapkit
