#pragma once
// Still pictures as SVG: the frontal view of a face's feature points (x right = the subject's
// left, y up, so the subject's right is the image's left), the 16 regions as numbered
// outlines around their owned points, and for a deformation (an FDT, a FAP frame) the
// neutral and the deformed face over each other with an arrow per moved point and each
// region's map as a warped grid (the paper's Fig. 8). The SVG is self-contained (no fonts, images or scripts).
//
// Element classes, for tests and style sheets: "fp" (a neutral feature-point marker, one per
// point present, id "fp-<point>"), "fp-deformed" (one per point present, deformations only),
// "region" (one outline per region that has points, id "region-<n>"), "region-number",
// "grid" (one warped grid per region with a map, id "grid-<n>"; for a scene with a field one
// grid over the face, id "field-grid"), "arrow" (one per moved
// point, id "arrow-<point>"), "label" (with labels on), "contour"; the legend is the group
// with id "legend".
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/model/quadratic_map.hpp"
#include "fapkit/model/region_transfer.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

// A face before and, for a deformation, after it.
struct Scene {
  Face neutral;
  std::optional<Face> deformed;
  // The neutral face's pupil frame, for a deformation: the frame its maps work in.
  std::optional<PupilFrame> pupils;
  // Per region ([k - 1] is region k), the region's motion in the pupil frame (the table through
  // RigMotion) that the picture shows as a warped grid; empty: no grid for that region.
  std::array<std::optional<RegionTransfer>, region_count> maps;
  // Set (fdt_field_scene): the table's dense field in the pupil frame. The picture then shows a
  // grid over the whole face and the deformed contours carried by the field, instead of each
  // region's grid and straight lines between moved points.
  std::optional<DeformationField> field;
};

struct Legend {
  std::string input;       // what is drawn: a file name
  std::string frame;       // which frame of a stream; empty when none
  std::string expression;  // empty when none
  std::string face;        // the face's name or file
};

struct RenderOptions {
  bool labels = false;  // write each feature point's id beside its marker
};

// The neutral face alone.
Scene face_scene(const Face& face);
// An FDT on a face: each region's map moves the region's owned points (deformed_face).
Scene fdt_scene(const FaceRig& rig, const Fdt& table);
// The same drawn through the table's dense field (deformation_field.hpp), its anchors the rig's
// owned points: smooth deformations of the contours and of a grid over the face.
Scene fdt_field_scene(const FaceRig& rig, const Fdt& table);
// A FAP frame on a face (apply_faps); each region's grid is the map FapToFdtConverter fits
// (fap_to_fdt.hpp), for the regions where an owned point moved.
Scene frame_scene(const FaceRig& rig, const FapFrame& frame);

std::string render_svg(const Scene& scene, const Legend& legend, const RenderOptions& options = {},
                       const RegionSet& regions = default_regions());

// Polylines through feature points that outline eyes, brows, nose, lips, jaw and hairline,
// by point id; a polyline that ends where it starts is closed. Drawn where the points exist.
const std::vector<std::vector<std::string>>& face_contours();

}  // namespace fapkit
