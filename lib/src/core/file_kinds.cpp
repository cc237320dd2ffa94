// The file kinds of every layer the program holds, registered once when the detector is first
// used (core/file_kind_registry.hpp). The order is the layers' and decides only between kinds
// that the same content shows equally strongly.
#include "core/file_kind_registry.hpp"

namespace fapkit::detail {

// Weak: a layer the program does not link leaves its function null, and its kinds unknown.
extern "C" {
[[gnu::weak]] void fapkit_register_model_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_fdt_sequence_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_face_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_stream_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_landmark_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_script_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_image_file_kinds(FileKindRegistry& registry);
[[gnu::weak]] void fapkit_register_video_file_kinds(FileKindRegistry& registry);
}

void register_file_kinds(FileKindRegistry& registry) {
  using Registration = void (*)(FileKindRegistry&);
  const Registration layers[] = {
      fapkit_register_model_file_kinds,    fapkit_register_fdt_sequence_file_kinds, fapkit_register_face_file_kinds,
      fapkit_register_stream_file_kinds,   fapkit_register_landmark_file_kinds,     fapkit_register_script_file_kinds,
      fapkit_register_image_file_kinds,    fapkit_register_video_file_kinds};
  for (const Registration registration : layers)
    if (registration) registration(registry);
}

}  // namespace fapkit::detail
