// The file kinds of every layer, registered once when the detector is first used
// (core/file_kind_registry.hpp). The order is the layers' and decides only between kinds that
// the same content shows equally strongly.
#include "core/file_kind_registry.hpp"

namespace fapkit::detail {

void register_file_kinds(FileKindRegistry& registry) {
  register_model_file_kinds(registry);
  register_fdt_sequence_file_kinds(registry);
  register_face_file_kinds(registry);
  register_stream_file_kinds(registry);
  register_landmark_file_kinds(registry);
  register_script_file_kinds(registry);
  register_image_file_kinds(registry);
  register_video_file_kinds(registry);
}

}  // namespace fapkit::detail
