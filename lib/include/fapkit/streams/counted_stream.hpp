#pragma once
// Writing a FAP frame source whose frame count is known before its first frame (an animation
// of a table, an animation script): the header declares the exact count, so that standard
// output gets the frames as they are made, and a caller can show how far the writing is.
#include <cstddef>
#include <functional>
#include <string>

#include "fapkit/streams/fap_writer.hpp"

namespace fapkit {

// Called after each frame with the frames written so far and the source's count.
using CountedProgress = std::function<void(std::size_t done, std::size_t total)>;

// Source: frame_count() and next(FapFrame&), as FdtAnimation and ScriptAnimator give them.
template <class Source>
void write_counted_frames(Source& source, const std::string& path, FapHeader header, WriteOptions write,
                          const CountedProgress& progress = {}) {
  header.declared_frames = source.frame_count();
  write.exact_frame_count = true;
  FapWriter writer(path, header, write);
  const auto total = std::size_t(source.frame_count());
  FapFrame frame;
  for (std::size_t done = 1; source.next(frame); ++done) {
    writer.write(frame);
    if (progress) progress(done, total);
  }
  writer.finish();
}

}  // namespace fapkit
