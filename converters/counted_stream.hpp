#pragma once
// Writing a FAP frame source whose frame count is known before its first frame (an animation
// of a table, an animation script): the header declares the exact count, so `-o -` streams,
// and a job over a second shows a progress bar on a terminal.
#include <cstddef>
#include <string>

#include "fapkit/streams/fap_writer.hpp"
#include "progress.hpp"

namespace fapkit::cli {

// Source: frame_count() and next(FapFrame&), as FdtAnimation and ScriptAnimator give them.
template <class Source>
void write_counted_stream(Source& source, const std::string& path, FapHeader header, WriteOptions write) {
  header.declared_frames = source.frame_count();
  write.exact_frame_count = true;
  FapWriter writer(path, header, write);
  ProgressBar bar(std::size_t(source.frame_count()), "frames");
  FapFrame frame;
  for (std::size_t done = 1; source.next(frame); ++done) {
    writer.write(frame);
    bar.show(done);
  }
  bar.clear();
  writer.finish();
}

}  // namespace fapkit::cli
