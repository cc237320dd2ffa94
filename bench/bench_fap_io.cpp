// FAP stream I/O throughput on a generated stream with every low-level FAP masked:
// streaming parse (MB/s, frames/s) beside `wc -w` on the same file, in-memory parse,
// streaming write, and the streaming reader's peak memory at two stream lengths.
// FAPKIT_BENCH_DIR chooses where the generated files go (default: the temp folder).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "bench_files.hpp"
#include "generated_frames.hpp"

namespace fs = std::filesystem;
using namespace fapkit;
using bench::bench_dir;

namespace {

constexpr long long million = 1'000'000;

void write_stream(const std::string& path, long long frames) {
  FapHeader header;
  header.name = "generated";
  FapWriter writer(path, header);
  std::mt19937 random(42);
  for (long long i = 0; i < frames; ++i) writer.write(bench::random_frame(i, random, 999));
  writer.finish();
}

// The generated stream of this length, made once.
const std::string& stream_file(long long frames) {
  static std::map<long long, std::string> made;
  auto found = made.find(frames);
  if (found != made.end()) return found->second;
  std::string path = (bench_dir() / ("stream-" + std::to_string(frames) + ".fap")).string();
  if (!fs::exists(path)) write_stream(path, frames);
  return made.emplace(frames, path).first->second;
}

long long read_streaming(const std::string& path) {
  FapReader reader(path);
  FapFrame frame;
  long long frames = 0;
  while (reader.next(frame)) ++frames;
  return frames;
}

void parse_streaming(benchmark::State& state) {
  const std::string& path = stream_file(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(read_streaming(path));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(path)));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}

void wc_words(benchmark::State& state) {
  const std::string& path = stream_file(state.range(0));
  std::string command = "wc -w '" + path + "' >/dev/null";
  for (auto _ : state)
    if (std::system(command.c_str()) != 0) state.SkipWithError("wc -w failed");
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(path)));
}

void parse_in_memory(benchmark::State& state) {
  const std::string& path = stream_file(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(read_fap_file(path).frames.size());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(path)));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}

void write_streaming(benchmark::State& state) {
  const long long frames = state.range(0);
  std::mt19937 random(7);
  std::vector<FapFrame> pool;
  for (int i = 0; i < 1000; ++i) pool.push_back(bench::random_frame(i, random, 999));
  const std::string path = (bench_dir() / "written.fap").string();
  for (auto _ : state) {
    FapWriter writer(path, FapHeader{});
    for (long long i = 0; i < frames; ++i) writer.write(pool[static_cast<std::size_t>(i % 1000)]);
    writer.finish();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(path)));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * frames), benchmark::Counter::kIsRate);
  fs::remove(path);
}

// The streaming reader's peak resident memory, measured in a fresh process (this
// executable run with --stream-rss FILE) so that nothing else inflates the high-water.
void streaming_peak_memory(benchmark::State& state) {
  const std::string& path = stream_file(state.range(0));
  double peak_kib = 0;
  for (auto _ : state)
    if ((peak_kib = bench::child_peak_kib("--stream-rss", path)) < 0) state.SkipWithError("measuring child failed");
  state.counters["peak_rss_KiB"] = peak_kib;
  state.counters["file_MiB"] = static_cast<double>(fs::file_size(path)) / (1 << 20);
}

int measure_stream_rss(const char* path) { return bench::print_peak(read_streaming(path)); }

}  // namespace

BENCHMARK(parse_streaming)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(wc_words)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(parse_in_memory)->Arg(100'000)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(write_streaming)->Arg(million)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(streaming_peak_memory)->Arg(100'000)->Arg(million)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--stream-rss") == 0) return measure_stream_rss(argv[2]);
  return bench::run_benchmarks(argc, argv);
}
