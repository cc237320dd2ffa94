// fapkit face info [FILE]: the feature points a face file holds, its FAPU and its problems;
// exit 1 when the face is not usable. Without FILE (or with "default"): the built-in face.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <memory>

#include "command.hpp"
#include "fapkit/faces/face.hpp"

namespace fapkit::cli {
namespace {

struct FaceOptions {
  std::string file = "default";
};

void print_fapu(const Face& face) {
  FapuDistances distances;
  try {
    distances = fapu(face);
  } catch (const InvalidArgument& error) {
    fmt::print("FAPU: {}\n", error.message());
    return;
  }
  fmt::print("FAPU ({}):\n", face.declared_fapu ? "declared by the file" : "measured from the points");
  fmt::print("  {:<7} {:>12} {:>14}\n", "", "X0", "unit = X0/1024");
  const std::pair<const char*, Fapu> units[] = {
      {"IRISD0", Fapu::IRISD}, {"ES0", Fapu::ES}, {"ENS0", Fapu::ENS}, {"MNS0", Fapu::MNS}, {"MW0", Fapu::MW}};
  for (const auto& [name, unit] : units)
    fmt::print("  {:<7} {:>12.6g} {:>14.6g}\n", name, distances.unit(unit) * 1024, distances.unit(unit));
  fmt::print("  AU = 1e-05 rad\n");
}

int info(const FaceOptions& options) {
  std::size_t warnings = 0;
  Face face = load_face(options.file, [&](const Warning& warning) {
    print_warning(warning);
    ++warnings;
  });
  fmt::print("face: {}\n", face.name);
  if (!face.source.empty()) fmt::print("file: {}\n", face.source);
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < face.points.size(); ++i)
    if (!face.points[i]) missing.push_back(feature_point_table()[i].id);
  fmt::print("points: {} of {}\n", face.point_count(), feature_point_count);
  if (missing.empty())
    fmt::print("missing: none\n");
  else
    fmt::print("missing ({}): {}\n", missing.size(), fmt::join(missing, " "));
  print_fapu(face);
  // The warnings are on stderr, above this; "problems: none" alone would read as if there were none.
  if (warnings > 0) fmt::print("warnings: {} (on stderr; the face is usable with them)\n", warnings);
  std::vector<FaceProblem> problems = face_problems(face);
  if (problems.empty()) {
    fmt::print("problems: none\n");
    return 0;
  }
  fmt::print("problems ({}):\n", problems.size());
  for (const auto& problem : problems) fmt::print("  {}\n", problem.message);
  return 1;
}

Action setup_face(CLI::App& command) {
  command.require_subcommand(1);
  auto options = std::make_shared<FaceOptions>();
  CLI::App* info_command = command.add_subcommand("info", "Feature points found, FAPU and problems of a face file");
  info_command->add_option("FILE", options->file,
                           "Face file (.xml, .csv, Greta *_FDPs.txt, visage .fdp); default: the built-in face");
  return [options] { return info(*options); };
}

const Registration registration{"face", "Neutral faces: info", setup_face};

}  // namespace
}  // namespace fapkit::cli
