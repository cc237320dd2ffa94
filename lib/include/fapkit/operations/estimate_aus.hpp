#pragma once
// `fapkit aus` as one operation: the action-unit intensities FAP streams (their plateau, or
// every frame), tables, landmark pairs and landmark tracks (images and videos among them) show.
// The input's kind is told here, the frames chosen here, and the report written here; the
// command and the Python module only call it.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/operations/landmark_request.hpp"

namespace fapkit {

struct AusRequest {
  std::vector<std::string> inputs;  // FAP streams ("-": standard input), FDTs, landmark tracks
  std::vector<std::array<std::string, 2>> pairs;  // landmark files: NEUTRAL EXPRESSIVE
  bool all = false;  // every frame of a stream or track, not only its plateau (not with pairs)
  AuOptions au;
  LandmarkRequest landmarks;
  // A track's neutral: its frame (0-based over its usable frames) or a file of its own; neither:
  // chosen from the rest the track opens with. fps overrides its timestamps.
  std::optional<std::size_t> neutral_frame;
  std::optional<std::string> neutral_file;
  std::optional<double> fps;
};

// One estimate: a table's, a pair's, a plateau's or a frame's.
struct AuRow {
  std::string input;
  std::string frame;  // the frame number; empty for a table or a pair
  std::string what;   // which frames, table or pair, in words
  SidedAuEstimate estimate;
};

// Estimates the pairs in order, then each input in order, handing each row to `visit` as it is
// made (a long stream's frames are never held). Throws InvalidRequest for `all` with pairs, or a
// file of another kind (as require_family). Ends with W-AU-CLIPPED on `warnings` when some
// estimate had a unit above its full intensity, held at 1. Returns the rows made.
std::size_t estimate_aus_inputs(const AusRequest& request, const FaceRig& rig, const std::function<void(const AuRow&)>& visit,
                                const WarningSink& warnings = {});

// The report of one row: the units that show (both sides, and left and right where FACS codes
// sides), on the request's scale, those present, the residual.
std::string au_report(const AuRow& row, const std::vector<std::string>& units, AuScale scale);

}  // namespace fapkit
