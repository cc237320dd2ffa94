// fapkit convert IN -o OUT [--dialect mpeg4|greta] [--fps N] [--keep-frame-numbers]: re-emit a
// FAP stream canonically, frames numbered 0..n-1, frame by frame in constant memory. With --fps
// a file is read twice (the first pass finds whether its frame numbers are milliseconds);
// standard input, which cannot be read twice, is held compactly (fap_frame_store.hpp).
#include <memory>
#include <optional>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_resample.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  StreamOutputOptions output_format;
  std::optional<double> fps;
  bool keep_frame_numbers = false;
};

int convert(const ConvertOptions& o) {
  check_fap_output_path(o.output);
  const ReadOptions read = StreamInputOptions{}.read_options();
  WriteOptions write = o.output_format.write_options();
  write.keep_frame_numbers = o.keep_frame_numbers;
  if (o.fps && o.input == "-") {
    const StoredFapStream stream = read_fap_store(o.input, read);
    FapWriter writer(o.output, resampled_header(stream.header, *o.fps), write);
    resample(stream, *o.fps, [&](const FapFrame& frame) { writer.write(frame); });
    writer.finish();
    return 0;
  }
  if (o.fps) {
    std::optional<FapWriter> writer;
    resample_file(
        o.input, *o.fps, read, [&](const FapHeader& header) { writer.emplace(o.output, header, write); },
        [&](const FapFrame& frame) { writer->write(frame); });
    writer->finish();
    return 0;
  }
  FapReader reader(o.input, read);
  FapWriter writer(o.output, reader.header(), write);
  FapFrame frame;
  while (reader.next(frame)) writer.write(frame);
  writer.finish();
  return 0;
}

Action setup_convert(CLI::App& command) {
  auto o = std::make_shared<ConvertOptions>();
  command.add_option("input", o->input, "FAP file to read (- = standard input)")->required();
  command.add_option("-o,--output", o->output, "FAP file to write (- = standard output)")->required();
  o->output_format.add_to(command);
  command.add_option("--fps", o->fps, "Resample to this frame rate (linear interpolation)")
      ->check(positive_number())
      ->excludes(command.add_flag("--keep-frame-numbers", o->keep_frame_numbers,
                                  "Write the source's frame numbers, not 0..n-1"));
  return [o] { return convert(*o); };
}

const Registration registration{"convert", "Re-emit a FAP stream canonically (MPEG-4 2.1 or Greta)", setup_convert};

}  // namespace
}  // namespace fapkit::cli
