#include "fapkit/conversion/stream_to_fdt_sequence.hpp"

#include <algorithm>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

std::size_t read_chunk(FapReader& reader, std::vector<FapFrame>& chunk) {
  std::size_t count = 0;
  while (count < chunk.size() && reader.next(chunk[count])) ++count;
  return count;
}

// Worker k takes frames [k n / workers, (k + 1) n / workers) of the chunk.
struct Share {
  std::size_t first = 0, last = 0;
};
Share share(std::size_t frames, std::size_t worker, std::size_t workers) {
  return {frames * worker / workers, frames * (worker + 1) / workers};
}

}  // namespace

long long convert_stream_to_sequence(FapReader& reader, const FaceRig& rig, FdtSequenceWriter& writer,
                                     const SequenceConversionOptions& options) {
  if (options.chunk_frames == 0) throw InvalidArgument({}, "chunk_frames must be at least 1");
  const std::size_t workers = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::optional<FapToFdtConverter>> converters(workers);
  std::vector<std::string> texts(workers);
  std::vector<std::exception_ptr> failures(workers);
  const FdtSequenceFormatter& formatter = writer.formatter();

  // Two chunks: the workers convert one while this thread reads the next.
  std::vector<FapFrame> converting(options.chunk_frames), reading(options.chunk_frames);
  std::size_t count = read_chunk(reader, converting);
  long long written = 0;
  while (count > 0) {
    std::vector<std::jthread> threads;
    for (std::size_t k = 0; k < workers; ++k)
      threads.emplace_back([&, k] {
        try {
          if (!converters[k]) converters[k].emplace(rig, options.convert);
          texts[k].clear();
          const Share mine = share(count, k, workers);
          for (std::size_t i = mine.first; i < mine.last; ++i)
            formatter.append(texts[k], converting[i].number, converters[k]->convert_table(converting[i]));
        } catch (...) {
          failures[k] = std::current_exception();
        }
      });
    std::size_t next = 0;
    std::exception_ptr read_failure;
    try {
      next = read_chunk(reader, reading);
    } catch (...) {
      read_failure = std::current_exception();
    }
    threads.clear();  // joins
    for (const std::exception_ptr& failure : failures)
      if (failure) std::rethrow_exception(failure);
    for (std::size_t k = 0; k < workers; ++k) {
      const Share mine = share(count, k, workers);
      writer.write_formatted(texts[k], static_cast<long long>(mine.last - mine.first));
    }
    written += static_cast<long long>(count);
    if (read_failure) std::rethrow_exception(read_failure);
    std::swap(converting, reading);
    count = next;
  }
  return written;
}

}  // namespace fapkit
