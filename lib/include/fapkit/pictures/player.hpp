#pragma once
// A FAP stream player as one self-contained HTML page: inline script and style, no network,
// no fonts, so that it opens from the file system in any current browser. It plays the
// stream on the face in SVG at the stream's fps (play/pause, frame slider, speed, loop), shows
// the current frame's FAP values, and plots the FAPs chosen in the table over time.
//
// The page is written as the stream is read, in memory bounded by one chunk of frames, at any
// length. Each chunk is a <script type="application/octet-stream" class="fap-chunk"> in the
// head: its first frame's index (data-first), its frame count (data-frames), the FAPs it
// carries (data-faps: those set in it or before), each one's smallest and largest value there
// (data-low, data-high), and as text, separated by spaces, the frame numbers and then each
// FAP's values in every frame of the chunk (unmasked FAPs resolved by the default policy). A
// column is a letter and base64: "i" integers as zigzag LEB128 deltas from the previous value
// (the first from 0), "f" little-endian float64s. A FAP a chunk does not carry is 0 there.
// After the chunks, <script type="application/json" id="fap-data"> holds what does not
// change: the face's frontal neutral points, each in-plane FAP's displacement per unit value
// of each point it moves, the frame count and the chunk length. The page's script decodes a
// chunk when it shows one of its frames, moves the points itself and rolls the face by FAP 50.
// Element ids the page keeps: "face", "frame-counter", "play", "slider", "speed", "values",
// "plot", "errors" (script errors are written there).
#include <array>
#include <bitset>
#include <cstddef>
#include <iosfwd>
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
  // Frames per chunk (at least 1): what the writer holds and the page decodes at a time.
  std::size_t chunk_frames = 1024;
};

// Writes a player page to `out` a chunk at a time as frames are added. Nothing is written
// before the first chunk is complete (or finish()), so a stream without frames leaves `out`
// untouched. The rig must outlive the writer.
class PlayerPageWriter {
 public:
  // Throws InvalidArgument for a chunk length of 0.
  PlayerPageWriter(std::ostream& out, const FaceRig& rig, FapHeader header, PlayerOptions options = {});
  // Throws InvalidArgument for a value that is not finite.
  void add(const FapFrame& frame);
  // Writes the rest of the page. Throws InvalidArgument when no frame was added.
  void finish();
  long long frames() const { return frames_; }

 private:
  void write_head();
  void flush_chunk();

  std::ostream& out_;
  const FaceRig& rig_;
  FapHeader header_;
  PlayerOptions options_;
  UnmaskedResolver resolver_;
  std::bitset<fap_count + 1> set_;  // FAPs 3..68 some frame so far sets
  // The chunk being gathered: frame numbers, and per FAP its resolved values.
  std::vector<double> numbers_;
  std::array<std::vector<double>, fap_count + 1> columns_;
  long long frames_ = 0;
  bool head_written_ = false;
  std::string text_;  // the chunk's text, reused
};

// Reads the reader to its end into a page on `out`.
// Its title, unless given: the stream's header name, or else its file's name (the one rule of
// the command and the Python module).
void write_player_page(FapReader& reader, const FaceRig& rig, std::ostream& out, const PlayerOptions& options = {});

// The page of a stream in memory. Throws InvalidArgument when it has no frames.
std::string player_html(const FaceRig& rig, const FapStream& stream, const PlayerOptions& options = {});

}  // namespace fapkit
