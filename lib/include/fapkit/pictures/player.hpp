#pragma once
// A FAP stream player as one self-contained HTML page: inline script and style, no network,
// no fonts, so that it opens from the file system in any current browser. It plays the
// stream on the face in SVG at the stream's fps (play/pause, frame slider, speed, loop), shows
// the current frame's FAP values, and plots the FAPs chosen in the table over time.
//
// The page carries its data as JSON in <script type="application/json" id="fap-data">: the
// face's frontal neutral points, each in-plane FAP's displacement per unit value of each point
// it moves, the frame numbers and, per FAP the stream sets, its value in every frame (unmasked
// FAPs resolved by the default policy). Its script moves the points itself and rolls the face
// by FAP 50. Element ids the page keeps: "face", "frame-counter", "play", "slider", "speed",
// "values", "plot", "errors" (script errors are written there).
#include <string>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

struct PlayerOptions {
  std::string title;  // shown as the page title; empty: the stream's header name
  bool autoplay = true;
};

// Throws InvalidArgument when the stream has no frames.
std::string player_html(const FaceRig& rig, const FapStream& stream, const PlayerOptions& options = {});

}  // namespace fapkit
