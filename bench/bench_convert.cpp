// Conversion speed on the default face and regions: one region fit (ns), one frame of FAP to
// FDT (us), and FAP -> FDT and FDT -> FAP in frames per second over one-million-frame streams
// (in memory, and read from a generated .fap file with the streaming reader; FDT -> FAP
// through one FdtToFapConverter, the tables carrying their reference neutral, and without it).
// FAPKIT_BENCH_DIR chooses where the generated file goes (default: the temp folder).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <vector>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "generated_frames.hpp"

namespace fs = std::filesystem;
using namespace fapkit;

namespace {

constexpr long long million = 1'000'000;
constexpr std::size_t pool_size = 1024;  // distinct frames, cycled through long streams

const FapToFdtConverter& converter() {
  static const FapToFdtConverter instance(default_rig());
  return instance;
}


const std::vector<FapFrame>& frame_pool() {
  static const std::vector<FapFrame> pool = [] {
    std::mt19937 random(42);
    std::vector<FapFrame> frames;
    for (std::size_t i = 0; i < pool_size; ++i) frames.push_back(bench::random_frame(static_cast<long long>(i), random, 400));
    return frames;
  }();
  return pool;
}

// The tables of the pool's frames, for the FDT -> FAP direction.
const std::vector<Fdt>& table_pool() {
  static const std::vector<Fdt> pool = [] {
    std::vector<Fdt> tables;
    for (const FapFrame& frame : frame_pool()) tables.push_back(converter().convert(frame).table);
    return tables;
  }();
  return pool;
}

// The neutral points of the first region with six of them on the default face, and where a
// frame of the pool moves them.
struct SixPoints {
  std::vector<Vec2> from, to;
};
SixPoints six_point_region() {
  const auto& neutral = default_rig().neutral();
  for (int region = 1; region <= region_count; ++region) {
    const std::vector<int>& points = default_rig().owned(region);
    if (points.size() != 6) continue;
    SixPoints six;
    std::mt19937 random(3);
    std::normal_distribution<double> jitter(0, 0.01);
    for (int point : points) {
      Vec2 at = neutral[static_cast<std::size_t>(point)];
      six.from.push_back(at);
      six.to.push_back({at.x * 1.02 + jitter(random), at.y * 0.97 + jitter(random)});
    }
    return six;
  }
  throw std::logic_error("no region of the default face has six points");
}

void region_fit(benchmark::State& state) {
  const SixPoints six = six_point_region();
  const QuadraticFitter fitter(six.from, ConvertOptions{}.fit);
  for (auto _ : state) benchmark::DoNotOptimize(fitter.fit(six.to));
}

void region_fit_one_shot(benchmark::State& state) {
  const SixPoints six = six_point_region();
  for (auto _ : state) benchmark::DoNotOptimize(fit_quadratic_map(six.from, six.to, ConvertOptions{}.fit));
}

void fap_to_fdt_frame(benchmark::State& state) {
  const auto& pool = frame_pool();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(converter().convert(pool[i++ % pool_size]));
}

// The bulk path: the maps without the fit report.
void fap_to_fdt_table_frame(benchmark::State& state) {
  const auto& pool = frame_pool();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(converter().convert_table(pool[i++ % pool_size]));
}

void frames_per_second(benchmark::State& state, long long frames) {
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * frames), benchmark::Counter::kIsRate);
}

void fap_to_fdt_stream(benchmark::State& state) {
  const auto& pool = frame_pool();
  for (auto _ : state)
    for (long long i = 0; i < state.range(0); ++i)
      benchmark::DoNotOptimize(converter().convert(pool[static_cast<std::size_t>(i) % pool_size]));
  frames_per_second(state, state.range(0));
}

void fap_to_fdt_table_stream(benchmark::State& state) {
  const auto& pool = frame_pool();
  for (auto _ : state)
    for (long long i = 0; i < state.range(0); ++i)
      benchmark::DoNotOptimize(converter().convert_table(pool[static_cast<std::size_t>(i) % pool_size]));
  frames_per_second(state, state.range(0));
}

// range(0) tables of the pool converted through one FdtToFapConverter.
void convert_tables(benchmark::State& state, const std::vector<Fdt>& tables) {
  const FdtToFapConverter to_faps(default_rig());
  for (auto _ : state)
    for (long long i = 0; i < state.range(0); ++i)
      benchmark::DoNotOptimize(to_faps.convert(tables[static_cast<std::size_t>(i) % pool_size]));
  frames_per_second(state, state.range(0));
}

// The per-face work done once: what a stream of tables should use. Each table carries the
// reference of its own frame's mask.
void fdt_to_fap_converter_stream(benchmark::State& state) { convert_tables(state, table_pool()); }

// The same tables without their reference neutral: each map applied as it is, the path before
// tables carried one (the transfer's cost is the difference to the row above).
void fdt_to_fap_without_reference_stream(benchmark::State& state) {
  static const std::vector<Fdt> tables = [] {
    std::vector<Fdt> plain = table_pool();
    for (Fdt& table : plain) table.reference = {};
    return plain;
  }();
  convert_tables(state, tables);
}

// Tables that share one reference, as the frames of one stream (one mask) or one track (one
// neutral) do: the alignment is made once and remembered.
void fdt_to_fap_one_reference_stream(benchmark::State& state) {
  static const std::vector<Fdt> tables = [] {
    std::vector<Fdt> shared = table_pool();
    for (Fdt& table : shared) table.reference = shared.front().reference;
    return shared;
  }();
  convert_tables(state, tables);
}

// animate_fdt builds the whole stream in memory: range(0) frames at 25 fps.
void animate_fdt_stream(benchmark::State& state) {
  AnimationOptions options;
  options.onset = options.offset = 1;
  options.hold = static_cast<double>(state.range(0) - 1) / options.fps - 2;
  const Fdt& table = table_pool().front();
  for (auto _ : state) {
    FapStream stream = animate_fdt(table, FdtToFapConverter(default_rig()), options);
    if (stream.frames.size() != static_cast<std::size_t>(state.range(0))) state.SkipWithError("wrong frame count");
    benchmark::DoNotOptimize(stream.frames.data());
  }
  frames_per_second(state, state.range(0));
}

bool keep_generated() { return std::getenv("FAPKIT_BENCH_DIR") != nullptr; }

// Made once and kept in FAPKIT_BENCH_DIR when it is set; otherwise a temporary file.
fs::path generated_stream(long long frames) {
  const char* chosen = std::getenv("FAPKIT_BENCH_DIR");
  const fs::path dir = chosen ? fs::path(chosen) : fs::temp_directory_path();
  fs::create_directories(dir);
  const fs::path path = dir / ("bench-convert-" + std::to_string(frames) + ".fap");
  if (keep_generated() && fs::exists(path)) return path;
  FapWriter writer(path.string(), FapHeader{});
  const auto& pool = frame_pool();
  for (long long i = 0; i < frames; ++i) {
    FapFrame frame = pool[static_cast<std::size_t>(i) % pool_size];
    frame.number = i;
    writer.write(frame);
  }
  writer.finish();
  return path;
}

// What `fapkit fap2fdt --all` does less the output: read a frame, convert it (bulk path).
void fap_file_to_fdt_stream(benchmark::State& state) {
  const fs::path path = generated_stream(state.range(0));
  for (auto _ : state) {
    FapReader reader(path.string());
    FapFrame frame;
    long long frames = 0;
    while (reader.next(frame)) {
      benchmark::DoNotOptimize(converter().convert_table(frame));
      ++frames;
    }
    if (frames != state.range(0)) state.SkipWithError("wrong frame count");
  }
  frames_per_second(state, state.range(0));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(path)));
  if (!keep_generated()) fs::remove(path);
}

}  // namespace

BENCHMARK(region_fit)->Unit(benchmark::kNanosecond);
BENCHMARK(region_fit_one_shot)->Unit(benchmark::kNanosecond);
BENCHMARK(fap_to_fdt_frame)->Unit(benchmark::kMicrosecond);
BENCHMARK(fap_to_fdt_table_frame)->Unit(benchmark::kMicrosecond);
BENCHMARK(fap_to_fdt_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(fap_to_fdt_table_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(fdt_to_fap_converter_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(fdt_to_fap_one_reference_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(fdt_to_fap_without_reference_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(animate_fdt_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(fap_file_to_fdt_stream)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
