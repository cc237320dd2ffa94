#pragma once
// A face located in an image by its landmarks: their pixels, regions and names, and the pupil
// frame in which a table's maps act on them.
#include <optional>
#include <string>
#include <vector>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/deformation_field.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/model/normalize.hpp"

namespace fapkit {

// A face located in an image of width x height pixels by a set of landmarks. Pixels are y down;
// the pupil frame is that of the landmarks in fapkit's frame (x, -y).
struct ImageFace {
  int width = 0, height = 0;
  PupilFrame pupils;
  std::vector<std::optional<Vec2>> pixels;  // by landmark index, in pixels
  std::vector<int> regions;                 // by landmark index: the layout's region, 0 for none
  std::vector<std::string> names;           // by landmark index: landmark_name

  Vec2 to_normalised(Vec2 pixel) const { return pupils.forward({pixel.x, -pixel.y}); }
  Vec2 to_pixel(Vec2 normalised) const {
    const Vec2 p = pupils.inverse(normalised);
    return {p.x, -p.y};
  }
  // A displacement in the pupil frame as pixels: the linear part of the frame's inverse, y
  // flipped. Zero stays exactly zero.
  Vec2 to_pixel_offset(Vec2 displacement) const;
  // The landmarks that are in a region, in the pupil frame: what shapes the field.
  std::vector<FieldAnchor> anchors() const;
  // The same for `table`'s field: the feature points its fit did not see (known_points on the
  // default rig: a table fitted from FAP streams knows only the points FAPs move) are unknown
  // anchors, which its maps reach only by extrapolation.
  std::vector<FieldAnchor> anchors(const Fdt& table) const;
};

// The set's face in an image (the set as the landmark readers give it: check_landmarks passed).
// Throws ParseError at frame.where when a landmark lies outside the image by more than half a
// pixel: the file belongs to another image, or to this one at another size.
ImageFace locate_face(const LandmarkFrame& frame, const LandmarkLayout& layout, int width, int height);

// The first set of a landmark file in image pixels, as a face in an image of width x height:
// .pts, CK+ text, OpenFace CSV (its 2D landmarks) or MediaPipe (fractions of this image's size).
// `layout` as resolve_layout takes it. Feature-point CSVs, in fapkit's frame rather than pixels,
// are refused. With a detector, the path may be the image itself (LandmarkReadOptions::detector).
// Throws ParseError or IoError.
ImageFace read_image_face(const std::string& path, int width, int height, const std::optional<std::string>& layout = {},
                          const WarningSink& warnings = {}, const LandmarkDetector& detector = {});

// Where a table moves the face's landmarks, in pixels: each region landmark the table knows by
// its region's motion (region_transfer.hpp, with the face's anchors as the target; scaled by
// `intensity`), the unknown ones as the field moves them, the others not at all. The field moves
// them all the same way.
std::vector<std::optional<Vec2>> moved_landmarks(const ImageFace& face, const Fdt& table, double intensity = 1);

}  // namespace fapkit
