#include "fapkit/operations/apply_table_file.hpp"

#include <fmt/format.h>

#include "fapkit/faces/regions.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/core/output_path.hpp"
#include "fapkit/landmarks/landmark_apply.hpp"
#include "fapkit/landmarks/landmark_writer.hpp"

namespace fapkit {

AppliedTable apply_table_to_landmarks(const Fdt& table, const std::string& landmarks, const ApplyTableRequest& request,
                                      const WarningSink& warnings) {
  LandmarkRequest reading = request.landmarks;
  reading.read.frontalise = false;
  AppliedTable applied;
  applied.set = read_landmark_set(landmarks, reading.input(default_regions(), warnings));
  applied.moved = apply_fdt(table, applied.set.frame, applied.set.layout, request.intensity);
  return applied;
}

AppliedTable apply_table_file(const Fdt& table, const std::string& landmarks, const std::string& output,
                              const ApplyTableRequest& request, const WarningSink& warnings) {
  check_output_folder(output);
  AppliedTable applied = apply_table_to_landmarks(table, landmarks, request, warnings);
  check_output_path(output, landmark_format_extensions(applied.set.format),
                    fmt::format("the landmark format it read ({})", to_string(applied.set.format)));
  write_file_atomic(output, format_landmarks(applied.moved, applied.set.format, {request.landmarks.read.image_size}));
  return applied;
}

}  // namespace fapkit
