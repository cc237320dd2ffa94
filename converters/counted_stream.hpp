#pragma once
// Writing a FAP frame source whose frame count is known before its first frame
// (fapkit/streams/counted_stream.hpp), with a progress bar on a terminal for a job over a second.
#include <cstddef>
#include <string>

#include "fapkit/streams/counted_stream.hpp"
#include "progress.hpp"

namespace fapkit::cli {

template <class Source>
void write_counted_stream(Source& source, const std::string& path, FapHeader header, WriteOptions write) {
  ProgressBar bar(std::size_t(source.frame_count()), "frames");
  write_counted_frames(source, path, std::move(header), std::move(write),
                       [&](std::size_t done, std::size_t) { bar.show(done); });
  bar.clear();
}

}  // namespace fapkit::cli
