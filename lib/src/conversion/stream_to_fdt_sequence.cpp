#include "fapkit/conversion/stream_to_fdt_sequence.hpp"

#include <optional>
#include <vector>

#include "core/ordered_chunks.hpp"

namespace fapkit {

long long convert_stream_to_sequence(FapReader& reader, const FaceRig& rig, FdtSequenceWriter& writer,
                                     const SequenceConversionOptions& options) {
  // One converter per worker, made on first use: a converter caches factorisations and is not
  // thread-safe. Each on its own cache lines, as its cache changes while it converts.
  struct alignas(64) Converter {
    std::optional<FapToFdtConverter> converter;
  };
  std::vector<Converter> converters(detail::worker_count(options.threads));
  const FdtSequenceFormatter& formatter = writer.formatter();
  // Rows carry the frame's 0-based index in the stream, as --frame N counts and as the .npy's
  // first axis does, not the file's own numbering.
  struct IndexedFrame {
    FapFrame frame;
    long long index = 0;
  };
  long long next_index = 0;
  return detail::run_ordered_chunks<IndexedFrame>(
      options.chunk_frames, unsigned(converters.size()),
      [&](IndexedFrame& item) {
        if (!reader.next(item.frame)) return false;
        item.index = next_index++;
        return true;
      },
      [&](unsigned worker, const IndexedFrame& item, std::string& text) {
        auto& converter = converters[worker].converter;
        if (!converter) converter.emplace(rig, options.convert);
        formatter.append(text, item.index, converter->convert_table(item.frame));
      },
      [&](const std::string& text, long long frames) { writer.write_formatted(text, frames); });
}

}  // namespace fapkit
