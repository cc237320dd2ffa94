// fapkit convert IN -o OUT [--dialect mpeg4|greta] [--fps N] [--keep-frame-numbers]: re-emit a
// FAP stream canonically (fapkit/streams/fap_convert.hpp).
#include <memory>
#include <optional>

#include "command.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "fapkit/streams/fap_convert.hpp"

namespace fapkit::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  StreamOutputOptions output_format;
  std::optional<double> fps;
  bool keep_frame_numbers = false;
};

int convert(const ConvertOptions& o) {
  FapConvertOptions options;
  options.read = StreamInputOptions{}.read_options();
  options.write = o.output_format.write_options();
  options.write.keep_frame_numbers = o.keep_frame_numbers;
  options.fps = o.fps;
  convert_fap_file(o.input, o.output, options);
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
