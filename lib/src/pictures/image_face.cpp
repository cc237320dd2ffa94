#include "fapkit/pictures/image_face.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/landmarks/landmark_pairs.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/model/region_transfer.hpp"

namespace fapkit {

Vec2 ImageFace::to_pixel_offset(Vec2 displacement) const {
  const Vec2 axis = pupils.axis();
  const Vec2 model = pupils.scale() * (displacement.x * axis + displacement.y * Vec2{-axis.y, axis.x});
  return {model.x, -model.y};
}

std::vector<FieldAnchor> ImageFace::anchors() const {
  std::vector<FieldAnchor> out;
  for (std::size_t i = 0; i < pixels.size(); ++i)
    if (pixels[i] && regions[i] > 0) out.push_back({to_normalised(*pixels[i]), regions[i], names[i]});
  return out;
}

std::vector<FieldAnchor> ImageFace::anchors(const Fdt& table) const {
  const FaceRig& rig = default_rig();
  const auto known = known_points(rig, table);
  std::vector<FieldAnchor> out = anchors();
  for (FieldAnchor& anchor : out) {
    const int point = feature_point_index(anchor.name);
    anchor.known = point < 0 || rig.regions().owner(point) < 1 || known[std::size_t(point)];
  }
  return out;
}

ImageFace locate_face(const LandmarkFrame& frame, const LandmarkLayout& layout, int width, int height) {
  ImageFace face{width, height, landmark_pupil_frame(frame, layout), {}, {}, {}};
  std::size_t outside = 0, first = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    face.regions.push_back(i < layout.landmarks.size() ? layout.landmarks[i].region : 0);
    face.names.push_back(landmark_name(layout, i));
    face.pixels.push_back(std::nullopt);
    const auto& p = frame.points[i];
    if (!p) continue;
    const Vec2 pixel{p->x, -p->y};
    face.pixels.back() = pixel;
    if (pixel.x < -0.5 || pixel.y < -0.5 || pixel.x > width - 0.5 || pixel.y > height - 0.5)
      if (outside++ == 0) first = i;
  }
  if (outside > 0) {
    const Vec2 p = *face.pixels[first];
    throw ParseError(frame.where, fmt::format("{} of {} landmarks lie outside the {}x{} image (landmark {} at ({:.1f}, {:.1f})): "
                                              "the landmarks are of another image, or of this one at another size",
                                              outside, frame.count(), width, height, first, p.x, p.y));
  }
  return face;
}

ImageFace read_image_face(const std::string& path, int width, int height, const std::optional<std::string>& layout,
                          const WarningSink& warnings, const LandmarkDetector& detector) {
  LandmarkInput input;
  input.read.warnings = warnings;
  input.read.detector = detector;
  input.read.frontalise = false;
  input.read.image_size = ImageSize{double(width), double(height)};
  input.layout = layout;
  const LandmarkFileSet set = read_landmark_set(path, input);
  if (set.format == LandmarkFormat::fp_csv || set.format == LandmarkFormat::fp_sequence)
    throw ParseError({path}, fmt::format("a {} file holds points in fapkit's frame, not in image pixels: give the image's "
                                         "landmarks as .pts, CK+ text, OpenFace CSV or MediaPipe",
                                         to_string(set.format)));
  return locate_face(set.frame, set.layout, width, height);
}

std::vector<std::optional<Vec2>> moved_landmarks(const ImageFace& face, const Fdt& table, double intensity) {
  const std::vector<FieldAnchor> anchors = face.anchors(table);
  const TableTransfer transfer = transfer_table(table, anchor_points(anchors));
  // Only the unknown anchors need the field (a table fitted on every point has none).
  std::optional<DeformationField> field;
  if (std::any_of(anchors.begin(), anchors.end(), [](const FieldAnchor& a) { return !a.known; }))
    field.emplace(anchors, table, intensity);
  std::vector<std::optional<Vec2>> out = face.pixels;
  std::size_t anchor = 0;  // anchors() lists the region landmarks in order
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] && face.regions[i] > 0) {
      const Vec2 q = face.to_normalised(*out[i]);
      const Vec2 d = anchors[anchor++].known
                         ? intensity * transfer.regions[std::size_t(face.regions[i] - 1)].displacement(q)
                         : field->displacement(q);
      *out[i] = *out[i] + face.to_pixel_offset(d);
    }
  return out;
}

}  // namespace fapkit
