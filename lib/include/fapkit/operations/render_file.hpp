#pragma once
// `fapkit render` as one operation: the SVG picture of a file, its kind told from its content (a
// face, an FDT on a face, through its dense field with `field`, one frame of a FAP stream on a
// face, or a landmark set, one set of a track), with the legend the command writes. The command
// and Python's fapkit.render_svg (given a path) call it.
#include <cstddef>
#include <optional>
#include <string>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/core/frame_chooser.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/operations/landmark_request.hpp"

namespace fapkit {

struct RenderRequest {
  // The face a table or a frame is drawn on, and the regions drawn: loaded only when the input
  // needs them.
  std::string face{default_face_path};
  std::optional<std::string> regions;  // none: the built-in regions
  LandmarkRequest landmarks;           // how a landmark file (or an image) is read
  // A stream's frame: its apex, its plateau's median, or frame `frame` (0 when none); a landmark
  // track's set `frame`.
  FrameChoice choice = FrameChoice::index;
  std::optional<std::size_t> frame;
  bool labels = false;  // each feature point's id (each landmark's index) beside it
  bool field = false;   // an FDT through its dense field
};

// Throws InvalidRequest for `field` on anything but a table and a stream's apex or plateau asked
// of a landmark track, and what reading the input throws.
std::string render_file_svg(const std::string& input, const RenderRequest& request, const WarningSink& warnings = {});
// The same on a face prepared already (its regions drawn); `face_label` names it in the legend
// (empty: the face's own name). The request's face and regions are not read.
std::string render_file_svg(const std::string& input, const RenderRequest& request, const FaceRig& rig,
                            const std::string& face_label, const WarningSink& warnings = {});

}  // namespace fapkit
