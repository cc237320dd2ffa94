#pragma once
// Animated GIF out, through Debian's giflib: each frame gets its own 256-colour palette from
// giflib's median-cut quantiser (its entries then set to the mean of the pixels they stand for,
// so that a flat colour comes back exactly). Grey frames become RGB; alpha is composited over
// white (GIF has one transparent index, not partial transparency). The frames are full-size and
// opaque, each shown for the same delay; a NETSCAPE2.0 block makes players loop the clip.
#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "fapkit/pictures/image.hpp"

namespace fapkit {

struct GifOptions {
  int delay = 8;      // centiseconds each frame is shown (0..65535; 8 = 12.5 frames a second)
  bool loop = true;   // loop forever; false: play once
};

// Frames added one by one (only the compressed data is kept), the file's bytes at the end.
class GifEncoder {
 public:
  // Throws InvalidArgument for a delay outside 0..65535.
  explicit GifEncoder(GifOptions options = {});
  ~GifEncoder();
  GifEncoder(GifEncoder&&) noexcept;
  GifEncoder& operator=(GifEncoder&&) noexcept;

  // The first frame sets the size (at most 65535 x 65535). Throws InvalidArgument for a
  // malformed image or one of another size than the first, leaving the encoder as it was; a
  // giflib failure (IoError) or no memory empties it.
  void add(const Image& frame);
  std::size_t frames() const { return frames_; }
  // The GIF file's bytes; the encoder is then empty. Throws InvalidArgument with no frame.
  std::string finish();

 private:
  struct State;
  GifOptions options_;
  std::size_t frames_ = 0;
  std::unique_ptr<State> state_;
};

// All frames as one GIF file's bytes. Throws InvalidArgument for no frame, frames of different
// sizes or a malformed one.
std::string encode_gif(std::span<const Image> frames, const GifOptions& options = {});
// Writes the GIF whole or not at all (core/io.hpp); "-" = standard output.
void write_gif(std::span<const Image> frames, const std::string& path, const GifOptions& options = {});

}  // namespace fapkit
