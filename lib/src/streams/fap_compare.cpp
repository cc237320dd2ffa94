#include "fapkit/streams/fap_compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace fapkit {

FapComparison compare_fap_streams(const FapStream& a, const FapStream& b, UnmaskedPolicy policy) {
  FapComparison result;
  result.frames_a = static_cast<long long>(a.frames.size());
  result.frames_b = static_cast<long long>(b.frames.size());

  std::unordered_map<long long, std::size_t> index_b;
  for (std::size_t i = 0; i < b.frames.size(); ++i) index_b.emplace(b.frames[i].number, i);

  // Resolve both in their own order, so that `hold` sees every earlier frame.
  FapStream held_a = a, held_b = b;
  resolve_unmasked(held_a, policy);
  resolve_unmasked(held_b, policy);

  std::array<double, fap_count + 1> squares{};
  std::array<FapDifference, fap_count + 1> per_fap{};
  std::bitset<fap_count + 1> set_in_either;
  std::vector<FrameDifference> frames;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    auto match = index_b.find(a.frames[i].number);
    if (match == index_b.end()) continue;
    const FapFrame& fa = held_a.frames[i];
    const FapFrame& fb = held_b.frames[match->second];
    ++result.common_frames;
    set_in_either |= a.frames[i].mask | b.frames[match->second].mask;
    if (fa.viseme != fb.viseme || fa.expression != fb.expression) ++result.record_mismatches;
    FrameDifference worst{fa.number, 0, 0};
    for (int fap = 1; fap <= fap_count; ++fap) {
      auto n = static_cast<std::size_t>(fap);
      double d = std::abs(fa.values[n] - fb.values[n]);
      squares[n] += d * d;
      if (d > per_fap[n].max) per_fap[n].max = d, per_fap[n].worst_frame = fa.number;
      if (d > worst.difference) worst.difference = d, worst.fap = fap;
    }
    if (worst.difference > 0) frames.push_back(worst);
  }

  for (int fap = 1; fap <= fap_count; ++fap) {
    auto n = static_cast<std::size_t>(fap);
    if (!set_in_either.test(n)) continue;
    FapDifference d = per_fap[n];
    d.fap = fap;
    d.rms = result.common_frames ? std::sqrt(squares[n] / static_cast<double>(result.common_frames)) : 0;
    result.max_difference = std::max(result.max_difference, d.max);
    result.faps.push_back(d);
  }
  std::size_t keep = std::min(worst_frame_count, frames.size());
  std::partial_sort(frames.begin(), frames.begin() + static_cast<long>(keep), frames.end(),
                    [](const FrameDifference& x, const FrameDifference& y) { return x.difference > y.difference; });
  frames.resize(keep);
  result.worst_frames = std::move(frames);
  return result;
}

}  // namespace fapkit
