#include "fapkit/streams/fap_unmasked.hpp"

namespace fapkit {

void UnmaskedResolver::resolve(FapFrame& frame) {
  for (int fap = 3; fap <= fap_count; ++fap) {
    auto n = static_cast<std::size_t>(fap);
    if (frame.has(fap)) last_[n] = frame.values[n];
    else frame.set(fap, policy_ == UnmaskedPolicy::hold ? last_[n] : 0.0);
  }
}

void resolve_unmasked(FapStream& stream, UnmaskedPolicy policy) {
  UnmaskedResolver resolver(policy);
  for (FapFrame& frame : stream.frames) resolver.resolve(frame);
}

}  // namespace fapkit
