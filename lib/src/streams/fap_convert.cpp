#include "fapkit/streams/fap_convert.hpp"

#include "fapkit/core/output_path.hpp"
#include "fapkit/streams/fap_resample.hpp"

namespace fapkit {

void convert_fap_file(const std::string& input, const std::string& output, const FapConvertOptions& options) {
  check_fap_output_path(output);
  if (options.fps && input == "-") {
    const StoredFapStream stream = read_fap_store(input, options.read);
    FapWriter writer(output, resampled_header(stream.header, *options.fps), options.write);
    resample(stream, *options.fps, [&](const FapFrame& frame) { writer.write(frame); });
    writer.finish();
    return;
  }
  if (options.fps) {
    std::optional<FapWriter> writer;
    resample_file(
        input, *options.fps, options.read, [&](const FapHeader& header) { writer.emplace(output, header, options.write); },
        [&](const FapFrame& frame) { writer->write(frame); });
    writer->finish();
    return;
  }
  FapReader reader(input, options.read);
  FapWriter writer(output, reader.header(), options.write);
  FapFrame frame;
  while (reader.next(frame)) writer.write(frame);
  writer.finish();
}

}  // namespace fapkit
