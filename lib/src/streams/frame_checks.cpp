#include "streams/frame_checks.hpp"

namespace fapkit::detail {

const FapLimits& fap_limits() {
  static const FapLimits limits = [] {
    FapLimits made;
    for (int fap = 3; fap <= fap_count; ++fap) {
      const FapInfo& info = fap_info(fap);
      const auto n = static_cast<std::size_t>(fap);
      made.rotation[n] = info.motion == Motion::rotation;
      made.unidirectional[n] = !info.bidirectional;
      made.plausible[n] = static_cast<double>(info.range) * info.quant_step;
      if (made.rotation[n]) made.rotations.push_back(fap);
    }
    return made;
  }();
  return limits;
}

}  // namespace fapkit::detail
