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
  return detail::run_ordered_chunks<FapFrame>(
      options.chunk_frames, unsigned(converters.size()), [&](FapFrame& frame) { return reader.next(frame); },
      [&](unsigned worker, const FapFrame& frame, std::string& text) {
        auto& converter = converters[worker].converter;
        if (!converter) converter.emplace(rig, options.convert);
        formatter.append(text, frame.number, converter->convert_table(frame));
      },
      [&](const std::string& text, long long frames) { writer.write_formatted(text, frames); });
}

}  // namespace fapkit
