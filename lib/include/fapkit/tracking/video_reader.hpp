#pragma once
// Video decoded a frame at a time with FFmpeg's libraries (libavformat, libavcodec, libswscale):
// any container and codec the installed FFmpeg has. Frames come out as grey images (the luma),
// which is what the face detector reads, with their time from the container. One frame is held
// at a time, so a video of any length is read in constant memory.
//
// Damage is an error, not a shorter video: a packet the demuxer marks corrupt, a decoder error
// (decoders run with FFmpeg's "explode" error detection) or fewer frames stored than the
// container declares raise ParseError naming the frame where reading stopped.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "fapkit/pictures/image.hpp"

namespace fapkit {

struct VideoInfo {
  int width = 0, height = 0;
  double fps = 0;                     // the stream's average rate; 0 when the container has none
  std::optional<long long> frames;    // as the container declares them
  std::string container, codec;       // FFmpeg's names ("mov,mp4,m4a,3gp,3g2,mj2", "h264")
};

struct VideoFrame {
  Image image;            // grey (1 channel)
  long long index = 0;    // 0-based, in decoding order of the shown frames
  double time = 0;        // seconds from the stream's start (its presentation timestamp)
};

struct VideoReadOptions {
  // Larger frames are refused when the stream is opened, as read_image refuses images.
  std::size_t max_pixels = ImageReadOptions{}.max_pixels;
};

class VideoReader {
 public:
  // Opens a file. Throws IoError (cannot be opened) or ParseError (not a video FFmpeg knows, no
  // video stream, no decoder for its codec, too large a frame).
  explicit VideoReader(const std::string& path, const VideoReadOptions& options = {});
  // The same from bytes in memory (`name` names them in messages); the bytes must outlive the
  // reader.
  VideoReader(std::string_view bytes, const std::string& name, const VideoReadOptions& options = {});
  ~VideoReader();
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  const VideoInfo& info() const;
  const std::string& name() const;
  // The next frame; false at the end. Throws ParseError at damaged data.
  bool next(VideoFrame& frame);
  long long frames_read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fapkit
