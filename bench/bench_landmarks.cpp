// Landmark tracks: a generated one-hour OpenFace 2.x CSV at 30 fps (108,000 rows, every column
// block: 714 fields a row; the synthetic smile track of the tests repeated), read alone, and
// through track2fap (transfer onto the default face) and track2fdt --all; rows/s and how many
// times faster than real time; track2fap's peak resident memory in a fresh process. The same
// track with random AU intensities (AU01_r..AU45_r on 0..5, two decimals as OpenFace writes them;
// presence columns 0/1) through au2fap, its peak resident memory in a fresh process too.
// FAPKIT_BENCH_DIR chooses where the generated file goes (default: the temp folder).
#include <benchmark/benchmark.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string_view>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/expressions/action_unit_blend.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/track_to_fap.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "bench_files.hpp"
#include "generated_frames.hpp"
#include "landmark_track.hpp"

namespace fs = std::filesystem;
using namespace fapkit;
using bench::bench_dir;

namespace {

constexpr long long one_hour = 108'000;  // rows at 30 fps
constexpr double track_fps = 30;

// The rows of the synthetic smile track (121 rows), without their frame number and timestamp,
// repeated with numbers and times of their own.
void write_track(const std::string& path, long long rows) {
  test::SyntheticTrack track;
  track.table = &test::table_one();
  test::OpenFaceColumns columns;
  columns.openface_decimals = true;
  std::vector<std::string> bodies;
  for (const test::OpenFaceRow& row : test::synthetic_rows(track)) {
    const std::string line = test::openface_line(row, columns);
    std::size_t at = 0;
    for (int field = 0; field < 3; ++field) at = line.find(", ", at) + 2;  // frame, face_id, timestamp
    bodies.push_back(line.substr(at));
  }
  std::ofstream out(path + ".tmp", std::ios::binary);
  out << test::openface_header(columns);
  for (long long i = 0; i < rows; ++i)
    out << (i + 1) << ", 0, " << fmt::format("{:.3f}", double(i) / track_fps) << ", " << bodies[std::size_t(i) % bodies.size()];
  out.close();
  fs::rename(path + ".tmp", path);
}

const std::string& track_file() {
  static const std::string path = [] {
    std::string file = (bench_dir() / "openface-108000.csv").string();
    if (!fs::exists(file)) write_track(file, one_hour);
    return file;
  }();
  return path;
}

// The track with random AU columns: each row's 35 AU fields (17 _r, 18 _c) replaced.
const std::string& au_track_file() {
  static const std::string path = [] {
    std::string file = (bench_dir() / "openface-aus-108000.csv").string();
    if (fs::exists(file)) return file;
    std::ifstream in(track_file(), std::ios::binary);
    std::ofstream out(file + ".tmp", std::ios::binary);
    std::mt19937 random(45);
    std::uniform_int_distribution<int> hundredths(0, 500);
    std::string line;
    std::getline(in, line);
    out << line << '\n';
    while (std::getline(in, line)) {
      std::size_t at = line.size();
      for (int field = 0; field < 35; ++field) at = line.rfind(", ", at - 1);
      out << std::string_view(line).substr(0, at);
      for (int au = 0; au < 17; ++au) out << fmt::format(", {:.2f}", hundredths(random) / 100.0);
      for (int au = 0; au < 18; ++au) out << (hundredths(random) > 250 ? ", 1" : ", 0");
      out << '\n';
    }
    out.close();
    fs::rename(file + ".tmp", file);
    return file;
  }();
  return path;
}

void report(benchmark::State& state, long long rows) {
  state.counters["rows/s"] = benchmark::Counter(double(state.iterations() * rows), benchmark::Counter::kIsRate);
  state.counters["x_real_time"] =
      benchmark::Counter(double(state.iterations() * rows) / track_fps, benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(track_file())));
}

void read_csv_alone(benchmark::State& state) {
  const std::string& path = track_file();
  long long rows = 0;
  for (auto _ : state) {
    LandmarkReader reader(path);
    LandmarkFrame frame;
    rows = 0;
    while (reader.next(frame)) ++rows;
    benchmark::DoNotOptimize(rows);
  }
  report(state, rows);
}

std::size_t run_track2fap(const std::string& path, TrackRoute route) {
  TrackFapOptions options;
  options.route = route;
  return track_to_fap(path, (bench_dir() / "track.fap").string(), default_rig(), options).track.frames;
}

void track2fap(benchmark::State& state) {
  const auto route = state.range(0) ? TrackRoute::direct : TrackRoute::transfer;
  std::size_t rows = 0;
  for (auto _ : state) rows = run_track2fap(track_file(), route);
  report(state, static_cast<long long>(rows));
  state.SetLabel(route == TrackRoute::direct ? "direct" : "transfer");
}

void track2fdt_all(benchmark::State& state) {
  std::size_t rows = 0;
  const TrackFdtOptions options;
  for (auto _ : state) {
    FdtSequenceWriter out((bench_dir() / "track.csv").string());
    rows = track_to_fdt_frames(track_file(), out, options).frames;
    out.finish();
  }
  report(state, static_cast<long long>(rows));
}

// track2fap's peak resident memory, in a fresh process (this executable with --track-rss FILE).
void track2fap_peak_memory(benchmark::State& state) {
  double peak_kib = 0;
  for (auto _ : state)
    if ((peak_kib = bench::child_peak_kib("--track-rss", track_file())) < 0) state.SkipWithError("measuring child failed");
  state.counters["peak_rss_KiB"] = peak_kib;
  state.counters["file_MiB"] = double(fs::file_size(track_file())) / (1 << 20);
}

long long run_au2fap(const std::string& path) {
  const ActionUnitBlender blender(builtin_action_unit_library(), default_rig());
  return au_file_to_fap(path, (bench_dir() / "aus.fap").string(), blender).frames;
}

void au2fap(benchmark::State& state) {
  const std::string& path = au_track_file();
  long long rows = 0;
  for (auto _ : state) rows = run_au2fap(path);
  state.counters["rows/s"] = benchmark::Counter(double(state.iterations() * rows), benchmark::Counter::kIsRate);
  state.counters["x_real_time"] =
      benchmark::Counter(double(state.iterations() * rows) / track_fps, benchmark::Counter::kIsRate);
  state.counters["file_MiB"] = double(fs::file_size(path)) / (1 << 20);
}

void au2fap_peak_memory(benchmark::State& state) {
  double peak_kib = 0;
  for (auto _ : state)
    if ((peak_kib = bench::child_peak_kib("--au-rss", au_track_file())) < 0) state.SkipWithError("measuring child failed");
  state.counters["peak_rss_KiB"] = peak_kib;
}

int measure_track_rss(const char* path) { return bench::print_peak(static_cast<long long>(run_track2fap(path, TrackRoute::transfer))); }

}  // namespace

// One subject's pair of 68-point sets to a table, the fitter made for the pair (its neutral is the
// subject's): range(0) 0 with the default fits (line model, cross-validated ridge, fold bound),
// 1 with --exact. Target: under 1 ms a pair.
void landmark_pair_fit(benchmark::State& state) {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  std::mt19937 random(18);
  std::normal_distribution<double> noise(0, 0.6);  // mm: 1% of the default face's pupil distance
  const LandmarkFrame clean = test::ibug68_on(default_face());
  std::vector<LandmarkFrame> neutrals, smiles;
  for (int i = 0; i < 64; ++i) {
    LandmarkFrame neutral = clean, smile = test::deformed(clean, layout, test::table_one(), pupil_frame(default_face()));
    for (auto* set : {&neutral, &smile})
      for (auto& p : set->points) p = *p + Vec2{noise(random), noise(random)};
    neutrals.push_back(neutral), smiles.push_back(smile);
  }
  LandmarkFitOptions options;
  if (state.range(0) == 1) options.fit = options.fit.exact();
  std::size_t i = 0;
  for (auto _ : state) {
    const LandmarkFdtFitter fitter(neutrals[i % neutrals.size()], layout, options);
    benchmark::DoNotOptimize(fitter.fit(smiles[i % smiles.size()]));
    ++i;
  }
}

BENCHMARK(landmark_pair_fit)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(read_csv_alone)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(track2fap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(track2fdt_all)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(track2fap_peak_memory)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(au2fap)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(au2fap_peak_memory)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--track-rss") == 0) return measure_track_rss(argv[2]);
  if (argc == 3 && std::strcmp(argv[1], "--au-rss") == 0) return bench::print_peak(run_au2fap(argv[2]));
  return bench::run_benchmarks(argc, argv);
}
