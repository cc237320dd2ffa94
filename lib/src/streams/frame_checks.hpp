#pragma once
// The checks of a frame's values, shared by the reader (which refuses a stream with an
// error) and validate (which reports every problem). Each problem goes to
//   report(StreamCode code, int fap, Detail detail)
// where detail() builds the message's detail: only the first occurrence of a code needs it,
// so a stream with millions of problems does not format millions of messages.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "fapkit/faces/spec.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/streams/stream_codes.hpp"

namespace fapkit::detail {

// What the checks need of each FAP, looked up once rather than per value.
struct FapLimits {
  std::array<bool, fap_count + 1> rotation{}, unidirectional{};
  std::array<double, fap_count + 1> plausible{};  // range x quant step; 0: none
  std::vector<int> rotations;  // the FAPs whose motion is a rotation (head, eyeballs, ...)
};
const FapLimits& fap_limits();

inline constexpr double half_turn_au = 314159;  // pi rad in AU (1e-5 rad)

inline bool in(int value, int low, int high) { return value >= low && value <= high; }

// The errors of a stream, frame by frame: numbers that do not increase (previous: the
// number of the frame before), FAP 1 / FAP 2 record fields out of range, rotations beyond
// +-pi.
template <class Report>
void check_errors(const FapFrame& frame, const std::optional<long long>& previous, Report&& report) {
  if (previous && frame.number <= *previous)
    report(StreamCode::frame_order, 0, [&] { return fmt::format("frame {} after frame {}", frame.number, *previous); });
  if (frame.viseme && frame.has(1)) {
    const Viseme& v = *frame.viseme;
    if (!in(v.select1, 0, 14) || !in(v.select2, 0, 14) || !in(v.blend, 0, 63) || !in(v.def, 0, 1))
      report(StreamCode::viseme, 1, [&] {
        return fmt::format("frame {}: viseme {} {} {} {}", frame.number, v.select1, v.select2, v.blend, v.def);
      });
  }
  if (frame.expression && frame.has(2)) {
    const Expression& e = *frame.expression;
    if (!in(e.select1, 0, 6) || !in(e.select2, 0, 6) || !in(e.intensity1, 0, 63) || !in(e.intensity2, 0, 63) ||
        !in(e.init_face, 0, 1) || !in(e.def, 0, 1))
      report(StreamCode::expression, 2, [&] {
        return fmt::format("frame {}: expression {} {} {} {} {} {}", frame.number, e.select1, e.intensity1, e.select2,
                           e.intensity2, e.init_face, e.def);
      });
  }
  for (int fap : fap_limits().rotations) {
    const double value = frame.value(fap);
    if (std::abs(value) > half_turn_au && frame.has(fap))
      report(StreamCode::rotation, fap, [&, fap, value] {
        return fmt::format("frame {}: {} (FAP {}) = {} AU", frame.number, fap_info(fap).name, fap, value);
      });
  }
}

// The warnings of a frame's values: unidirectional FAPs below 0, values beyond the FAP's
// coding range. A rotation beyond +-pi is an error already, and not also out of range.
template <class Report>
void check_value_warnings(const FapFrame& frame, Report&& report) {
  const FapLimits& limits = fap_limits();
  for (int fap = 3; fap <= fap_count; ++fap) {
    const auto n = static_cast<std::size_t>(fap);
    const double value = frame.values[n];
    if (value == 0 || !frame.has(fap)) continue;
    if (limits.rotation[n] && std::abs(value) > half_turn_au) continue;
    if (limits.unidirectional[n] && value < 0)
      report(StreamCode::unidirectional, fap,
             [&] { return fmt::format("frame {}: {} (FAP {}) = {}", frame.number, fap_info(fap).name, fap, value); });
    if (limits.plausible[n] > 0 && std::abs(value) > limits.plausible[n])
      report(StreamCode::range, fap, [&] {
        return fmt::format("frame {}: {} (FAP {}) = {}, range +-{}", frame.number, fap_info(fap).name, fap, value,
                           limits.plausible[n]);
      });
  }
}

}  // namespace fapkit::detail
