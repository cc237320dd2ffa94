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
#include <array>
#include <bitset>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/streams/fap_unmasked.hpp"

namespace fapkit {

struct PlayerOptions {
  std::string title;  // shown as the page title; empty: the stream's header name
  bool autoplay = true;
};

// What the page needs of a stream, gathered a frame at a time: the frame numbers and, per
// low-level FAP the stream sets anywhere, its value in every frame (unmasked FAPs resolved by
// the default policy). 8 bytes per frame and FAP set, plus the number: a stream that sets 66
// FAPs costs 536 bytes a frame, not a whole FapStream and its resolved copy.
class PlayerTrack {
 public:
  explicit PlayerTrack(FapHeader header = {}) : header_(std::move(header)) {}
  void add(const FapFrame& frame);

  const FapHeader& header() const { return header_; }
  std::size_t size() const { return numbers_.size(); }
  const std::vector<long long>& numbers() const { return numbers_; }
  // FAPs 3..68 that some frame sets.
  bool sets(int fap) const { return set_.test(std::size_t(fap)); }
  // The values of a FAP the stream sets, one per frame (empty for others).
  const std::vector<double>& values(int fap) const { return columns_[std::size_t(fap)]; }

 private:
  FapHeader header_;
  UnmaskedResolver resolver_;
  std::vector<long long> numbers_;
  std::bitset<fap_count + 1> set_;
  std::array<std::vector<double>, fap_count + 1> columns_;
};

// Reads the reader to its end.
PlayerTrack read_player_track(FapReader& reader);

// Throws InvalidArgument when the track has no frames.
std::string player_html(const FaceRig& rig, const PlayerTrack& track, const PlayerOptions& options = {});
// The same for a stream in memory.
std::string player_html(const FaceRig& rig, const FapStream& stream, const PlayerOptions& options = {});

}  // namespace fapkit
