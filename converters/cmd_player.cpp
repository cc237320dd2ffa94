// fapkit player IN.fap -o OUT.html [--face FACE]: a self-contained HTML page that plays the
// stream on a face.
#include <memory>

#include "command.hpp"
#include "fapkit/core/output_path.hpp"
#include "stream_options.hpp"
#include "model_options.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/pictures/player.hpp"

namespace fapkit::cli {
namespace {


struct PlayerCommandOptions {
  std::string input, output;
  ModelOptions model;
};

int player(const PlayerCommandOptions& o) {
  check_output_path(o.output, {".html", ".htm"}, "an HTML page");
  const FaceRig rig = o.model.load_rig();
  FapReader reader(o.input, StreamInputOptions{}.read_options());
  AtomicOutput output(o.output);
  write_player_page(reader, rig, output.stream());
  output.commit();
  return 0;
}

Action setup_player(CLI::App& command) {
  auto options = std::make_shared<PlayerCommandOptions>();
  command.add_option("IN", options->input, "FAP stream (.fap)")->required();
  command.add_option("-o,--output", options->output, "HTML file to write (- = stdout)")->required();
  options->model.add_to(command, false);
  return [options] { return player(*options); };
}

const Registration registration{"player", "Write an HTML page that plays a FAP stream", setup_player};

}  // namespace
}  // namespace fapkit::cli
