// fapkit compare A B [--tolerance T]: per-FAP RMS and max difference over the frames both
// streams have, reading them in step in constant memory; exit 1 when they differ by more than T.
#include <fmt/core.h>

#include <memory>

#include "command.hpp"
#include "number_checks.hpp"
#include "stream_options.hpp"
#include "fapkit/streams/fap_compare.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit::cli {
namespace {

struct CompareOptions {
  std::string a, b;
  double tolerance = 0;
};

int compare(const CompareOptions& o) {
  const FapComparison c = compare_fap_files(o.a, o.b, StreamInputOptions{}.read_options());
  fmt::print("frames: {} in A, {} in B, {} in common\n", c.frames_a, c.frames_b, c.common_frames);
  if (c.common_frames == 0) {
    fmt::print("no frame numbers in common: nothing to compare\n");
    return 1;
  }
  fmt::print("{:>4} {:<22} {:>12} {:>12} {:>12}\n", "FAP", "name", "rms", "max", "worst frame");
  for (const FapDifference& d : c.faps)
    fmt::print("{:>4} {:<22} {:>12.3f} {:>12.3f} {:>12}\n", d.fap, fap_info(d.fap).name, d.rms, d.max,
               d.max > 0 ? std::to_string(d.worst_frame) : "-");
  if (!c.worst_frames.empty()) {
    fmt::print("worst frames:\n");
    for (const FrameDifference& f : c.worst_frames)
      fmt::print("  frame {}: FAP {} ({}) differs by {}\n", f.number, f.fap, fap_info(f.fap).name, f.difference);
  }
  if (c.record_mismatches > 0) fmt::print("FAP 1/2 records differ in {} frames\n", c.record_mismatches);
  bool within = c.within(o.tolerance);
  fmt::print("max difference {} {} tolerance {}\n", c.max_difference, within ? "within" : "exceeds", o.tolerance);
  return within ? 0 : 1;
}

Action setup_compare(CLI::App& command) {
  auto o = std::make_shared<CompareOptions>();
  command.add_option("a", o->a, "First FAP file")->required();
  command.add_option("b", o->b, "Second FAP file")->required();
  command.add_option("--tolerance", o->tolerance, "Largest difference accepted, in FAP units")
      ->capture_default_str()
      ->check(non_negative_number());
  return [o] { return compare(*o); };
}

const Registration registration{"compare", "Per-FAP differences between two FAP streams", setup_compare};

}  // namespace
}  // namespace fapkit::cli
