// The tables `fap2fdt --all` and `track2fdt --all` write, pinned bit for bit: a hash of each
// output file's bytes (and, for FAP streams, of every frame's fit report) against
// tests/data/fit_golden.txt, whose hashes were taken before the fits shared their per-stream
// work (factorisations, the cross-validation's leverages, the damped solves' normal matrix)
// across frames. A speed-up of the fits must leave every hash as it is.
// FAPKIT_PRINT_FIT_HASHES=1 prints the current hashes in the file's format.
#include <fmt/format.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/stream_to_fdt_sequence.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "landmark_track.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

// FNV-1a, 64 bits.
struct Hash {
  std::uint64_t value = 0xcbf29ce484222325ULL;
  void add(const void* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) value = (value ^ static_cast<const unsigned char*>(data)[i]) * 0x100000001b3ULL;
  }
  void add(double x) { add(&x, sizeof x); }
};

std::uint64_t file_hash(const fs::path& path) {
  const std::string bytes = read_text(path);
  Hash hash;
  hash.add(bytes.data(), bytes.size());
  return hash.value;
}

const std::map<std::string, std::string>& golden() {
  static const std::map<std::string, std::string> hashes = [] {
    std::map<std::string, std::string> read;
    for (const std::string& line : lines_of(read_text(test_data() / "fit_golden.txt"))) {
      if (line.empty() || line[0] == '#') continue;
      const auto space = line.find(' ');
      read[line.substr(0, space)] = line.substr(space + 1);
    }
    return read;
  }();
  return hashes;
}

void check_hash(const std::string& name, std::uint64_t hash) {
  const std::string shown = fmt::format("{:016x}", hash);
  if (std::getenv("FAPKIT_PRINT_FIT_HASHES")) {
    fmt::print("{} {}\n", name, shown);
    return;
  }
  const auto found = golden().find(name);
  REQUIRE_MESSAGE(found != golden().end(), name);
  CHECK_MESSAGE(found->second == shown, name);
}

// fap2fdt --all's .npy of the stream, and every frame's fit report (maps, ridge, damping,
// unfolding, fold minimum, residual) as fap2fdt --frame reports it.
void check_stream(const std::string& name, const fs::path& stream) {
  const TempDir dir;
  {
    FapReader reader(stream.string());
    FdtSequenceWriter writer((dir / "all.npy").string(), {FdtSequenceFormat::npy, std::nullopt});
    convert_stream_to_sequence(reader, default_rig(), writer, {.convert = {}, .threads = 2, .chunk_frames = 64});
    writer.finish();
  }
  check_hash(name + "/npy", file_hash(dir / "all.npy"));
  const FapToFdtConverter converter(default_rig());
  FapReader reader(stream.string());
  FapFrame frame;
  Hash reports;
  while (reader.next(frame)) {
    const FrameFdt fdt = converter.convert(frame);
    for (const QuadraticMap& map : fdt.table.regions)
      for (double p : map.parameters()) reports.add(p);
    for (const RegionFitReport& region : fdt.report)
      for (double x : {region.ridge, region.damping, region.unfolding, region.min_jacobian, region.rms_residual,
                       region.condition, double(region.points), double(region.model)})
        reports.add(x);
  }
  check_hash(name + "/reports", reports.value);
}

void check_track(const std::string& name, const fs::path& track) {
  const TempDir dir;
  FdtSequenceWriter writer((dir / "all.npy").string(), {FdtSequenceFormat::npy, std::nullopt});
  TrackFdtOptions options;
  options.threads = 2;
  track_to_fdt_frames(track.string(), writer, options);
  writer.finish();
  check_hash(name + "/npy", file_hash(dir / "all.npy"));
}

// Frames of random values up to `largest`; each FAP present with probability `present` (1:
// every frame sets all, as the benchmarks' streams do; below: the mask changes every frame).
fs::path random_stream(const TempDir& dir, const std::string& name, int largest, double present, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> value(-largest, largest);
  std::bernoulli_distribution sets(present);
  FapStream stream;
  stream.header.name = name;
  for (int i = 0; i < 200; ++i) {
    FapFrame frame;
    frame.number = i;
    for (int fap = 3; fap <= fap_count; ++fap)
      if (sets(random)) frame.set(fap, value(random));
    stream.frames.push_back(frame);
  }
  const fs::path path = dir / (name + ".fap");
  write_fap_file(path.string(), stream);
  return path;
}

}  // namespace

TEST_CASE("fap2fdt --all keeps its tables bit for bit on generated streams") {
  const TempDir dir;
  check_stream("all-400", random_stream(dir, "all-400", 400, 1, 1));
  check_stream("all-40", random_stream(dir, "all-40", 40, 1, 2));
  check_stream("masked-200", random_stream(dir, "masked-200", 200, 0.6, 3));
  check_stream("sparse-800", random_stream(dir, "sparse-800", 800, 0.25, 4));
  check_stream("wave", test_data() / "wave.fap");
}

TEST_CASE("fap2fdt --all keeps its tables bit for bit on the corpus's streams") {
  FAPKIT_REQUIRE_CORPUS();
  const fs::path corpus = corpus_dir();
  for (const char* name : {"anger", "disgust", "fear", "joy"})
    check_stream(fmt::format("xface-{}", name), corpus / "xface/Faps" / fmt::format("{}.fap", name));
  check_stream("semaine-bari21_1", corpus / "semaine/c++/src/Greta/Greta/bin/output/bari/bari21_1.fap");
}

TEST_CASE("track2fdt --all keeps its tables bit for bit") {
  const TempDir dir;
  for (unsigned seed : {1u, 2u}) {
    SyntheticTrack track;
    track.table = &table_one();
    track.seed = seed;
    track.jitter = 0.3 * seed;
    const std::string name = fmt::format("synthetic-track-{}", seed);
    write_text(dir / (name + ".csv"), synthetic_track_csv(track));
    check_track(name, dir / (name + ".csv"));
  }
  check_track("smile68-openface1", test_data() / "landmarks/smile68-openface1.csv");
}

TEST_CASE("track2fdt --all keeps its tables bit for bit on the corpus's OpenFace track") {
  FAPKIT_REQUIRE_CORPUS();
  check_track("openface-test", corpus_dir() / "landmarks/py-feat/feat/tests/data/OpenFace_Test.csv");
}
