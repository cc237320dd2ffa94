#pragma once
// What an unmasked FAP means. A frame records only the FAPs it sets; a renderer needs a
// whole pose. The two readings found in peers:
//   hold: a FAP keeps the last value the stream gave it (0 until then). This is what
//         MPEG-4 decoders and VREng do, and fapkit's default.
//   zero: a FAP not set in a frame is neutral (0) in that frame, as Xface's reader does.
// Only the low-level FAPs 3..68 are resolved; visemes and expressions are events and stay
// as written.
#include <array>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

enum class UnmaskedPolicy { hold, zero };
inline constexpr EnumName<UnmaskedPolicy> unmasked_policy_names[] = {{UnmaskedPolicy::hold, "hold"},
                                                                     {UnmaskedPolicy::zero, "zero"}};
constexpr std::span<const EnumName<UnmaskedPolicy>> enum_names(UnmaskedPolicy) { return unmasked_policy_names; }

inline constexpr UnmaskedPolicy default_unmasked_policy = UnmaskedPolicy::hold;

// Resolves the frames of one stream in order; it remembers the last values for `hold`.
class UnmaskedResolver {
 public:
  explicit UnmaskedResolver(UnmaskedPolicy policy = default_unmasked_policy) : policy_(policy) {}
  // Sets every low-level FAP of frame: the ones it masks keep their values.
  void resolve(FapFrame& frame);

 private:
  UnmaskedPolicy policy_;
  std::array<double, fap_count + 1> last_{};
};

// Every frame of stream, in order.
void resolve_unmasked(FapStream& stream, UnmaskedPolicy policy = default_unmasked_policy);

}  // namespace fapkit
