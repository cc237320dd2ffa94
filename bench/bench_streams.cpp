// The core of every command that reads a stream, on generated streams of 100k and 1M frames
// (FAPs 3-68 in every frame), each run in a fresh process as the command would be: wall
// time, MB/s of input, the multiple of `wc -w` on the same file in the same run, and the
// process's peak resident memory. scripts/bench turns the results into the README's table.
//
// Adding a row: one entry in `cores` below (a name and a function of the input files).
// FAPKIT_BENCH_DIR chooses where the generated files go (default: the temp folder).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/conversion/stream_to_fdt_sequence.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/expressions/action_units.hpp"
#include "fapkit/expressions/au_estimation.hpp"
#include "fapkit/model/fdt_sequence.hpp"
#include "fapkit/pictures/player.hpp"
#include "fapkit/streams/fap_compare.hpp"
#include "fapkit/streams/fap_frame_store.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_resample.hpp"
#include "fapkit/streams/fap_summary.hpp"
#include "fapkit/streams/fap_validate.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "bench_files.hpp"
#include "generated_frames.hpp"

namespace fs = std::filesystem;
using namespace fapkit;

namespace {

using bench::bench_dir;

// The generated stream `which` (0 or 1: compare takes two) of this length, made once.
std::string stream_file(long long frames, int which = 0) {
  const fs::path path = bench_dir() / fmt::format("streams-{}-{}.fap", frames, which);
  if (!fs::exists(path)) {
    std::mt19937 random(static_cast<unsigned>(42 + which));
    std::vector<FapFrame> pool;
    for (int i = 0; i < 1000; ++i) pool.push_back(bench::random_frame(0, random, 400));
    FapHeader header;
    header.name = "generated";
    header.declared_frames = frames;
    FapWriter writer(path.string(), header);
    for (long long i = 0; i < frames; ++i) {
      FapFrame frame = pool[static_cast<std::size_t>(i % 1000)];
      frame.number = i;
      writer.write(frame);
    }
    writer.finish();
  }
  return path.string();
}

std::string output_file(const char* extension) { return (bench_dir() / fmt::format("out.{}", extension)).string(); }

// What each command does with its input, as the command does it (without printing).
using Core = std::function<void(const std::vector<std::string>& inputs)>;
struct NamedCore {
  const char* name;
  int inputs;  // streams it reads
  Core run;
};

const std::vector<NamedCore>& cores() {
  static const std::vector<NamedCore> all = {
      {"validate", 1, [](auto& in) { benchmark::DoNotOptimize(validate_fap_file(in[0]).frames); }},
      {"info", 1,
       [](auto& in) {
         FapReader reader(in[0]);
         FapSummaryBuilder summary;
         FapFrame frame;
         while (reader.next(frame)) summary.add(frame);
         benchmark::DoNotOptimize(summary.finish(reader.header(), reader.dialect()).frames);
       }},
      {"convert", 1,
       [](auto& in) {
         FapReader reader(in[0]);
         FapWriter writer(output_file("fap"), reader.header());
         FapFrame frame;
         while (reader.next(frame)) writer.write(frame);
         writer.finish();
       }},
      {"convert --fps 50", 1,
       [](auto& in) {  // as the command does it with a file: a pass for the time base, then streaming
         std::optional<FapWriter> writer;
         resample_file(
             in[0], 50, {}, [&](const FapHeader& header) { writer.emplace(output_file("fap"), header); },
             [&](const FapFrame& frame) { writer->write(frame); });
         writer->finish();
       }},
      {"compare A B", 2, [](auto& in) { benchmark::DoNotOptimize(compare_fap_files(in[0], in[1]).max_difference); }},
      {"fap2fdt --apex (choice)", 1,
       [](auto& in) {
         const FapToFdtConverter converter(default_rig());
         FapReader reader(in[0]);
         benchmark::DoNotOptimize(choose_frame(reader, converter, FrameChoice::apex).index);
       }},
      {"fap2fdt --plateau (choice)", 1,
       [](auto& in) {
         const FapToFdtConverter converter(default_rig());
         FapReader reader(in[0]);
         benchmark::DoNotOptimize(choose_frame(reader, converter, FrameChoice::plateau).index);
       }},
      {"fap2fdt --all (csv)", 1,
       [](auto& in) {
         FapReader reader(in[0]);
         FdtSequenceWriter writer(output_file("csv"));
         convert_stream_to_sequence(reader, default_rig(), writer);  // one thread per core, as the command
         writer.finish();
       }},
      {"fap2fdt --all (csv, 1 thread)", 1,
       [](auto& in) {
         FapReader reader(in[0]);
         FdtSequenceWriter writer(output_file("csv"));
         convert_stream_to_sequence(reader, default_rig(), writer, {.convert = {}, .threads = 1});
         writer.finish();
       }},
      {"aus --all (csv)", 1,
       [](auto& in) {  // as the command: read a frame, estimate its action units, write its CSV row
         const ActionUnitEstimator estimator(builtin_action_unit_library(), default_rig());
         FapReader reader(in[0]);
         std::FILE* out = std::fopen(output_file("csv").c_str(), "wb");
         std::string line;
         append_au_csv_header(line, estimator.units());
         FapFrame frame;
         while (reader.next(frame)) {
           append_au_csv_row(line, in[0], std::to_string(frame.number),
                             estimator.estimate_sides(frame_motion(estimator.rig(), frame)), estimator.units());
           std::fwrite(line.data(), 1, line.size(), out);
           line.clear();
         }
         std::fclose(out);
       }},
      {"player", 1,
       [](auto& in) {
         FapReader reader(in[0]);
         AtomicOutput output(output_file("html"));
         write_player_page(reader, default_rig(), output.stream());
         output.commit();
       }},
      {"fap2fdt --all (npy)", 1,
       [](auto& in) {
         FapReader reader(in[0]);
         FdtSequenceOptions npy;
         npy.format = FdtSequenceFormat::npy;
         FdtSequenceWriter writer(output_file("npy"), npy);
         convert_stream_to_sequence(reader, default_rig(), writer);
         writer.finish();
       }},
  };
  return all;
}

std::vector<std::string> inputs_for(int count, long long frames) {
  std::vector<std::string> inputs;
  for (int i = 0; i < count; ++i) inputs.push_back(stream_file(frames, i));
  return inputs;
}

// Runs command in a fresh process; its wall time in seconds, and the peak RSS it reports
// (KiB) when it prints one.
double timed_child(const std::string& command, double& peak_kib) {
  const auto start = std::chrono::steady_clock::now();
  std::FILE* child = popen(command.c_str(), "r");
  if (!child) return -1;
  if (std::fscanf(child, "%lf", &peak_kib) != 1) peak_kib = 0;
  const int status = pclose(child);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  return status == 0 ? took.count() : -1;
}

std::map<long long, double>& wc_seconds() {
  static std::map<long long, double> seconds;
  return seconds;
}

// Times command once per iteration; sets the bytes processed (of inputs) and file_MB;
// returns the mean seconds. peak_kib: what the last run reported.
double time_runs(benchmark::State& state, const std::string& command, const std::vector<std::string>& inputs,
                 double& peak_kib) {
  double total = 0;
  for (auto _ : state) {
    // Every run writes a new file, as a first run would: replacing the last run's output would
    // add the freeing of its pages to the time.
    for (const char* extension : {"fap", "csv", "npy", "html"}) fs::remove(output_file(extension));
    const double seconds = timed_child(command, peak_kib);
    if (seconds < 0) state.SkipWithError(("failed: " + command).c_str());
    state.SetIterationTime(seconds);
    total += seconds;
  }
  std::uintmax_t bytes = 0;
  for (const std::string& input : inputs) bytes += fs::file_size(input);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes));
  state.counters["file_MB"] = static_cast<double>(bytes) / 1e6;
  return total / static_cast<double>(state.iterations());
}

void wc_words(benchmark::State& state) {
  const std::string path = stream_file(state.range(0));
  double ignored = 0;
  wc_seconds()[state.range(0)] = time_runs(state, fmt::format("wc -w '{}' >/dev/null", path), {path}, ignored);
}

// Rows whose peak resident memory must stay under a bound at any length (MiB): above it the row
// fails.
const std::map<std::string, double>& peak_bounds() {
  static const std::map<std::string, double> bounds = {{"player", 64}};
  return bounds;
}

void run_core(benchmark::State& state, const NamedCore* core) {
  const long long frames = state.range(0);
  const std::string command =
      fmt::format("'{}' --run '{}' {}", fs::read_symlink("/proc/self/exe").string(), core->name, frames);
  double peak_kib = 0;
  const double mean = time_runs(state, command, inputs_for(core->inputs, frames), peak_kib);
  if (wc_seconds().count(frames)) state.counters["x_wc"] = mean / wc_seconds()[frames];
  state.counters["peak_RSS_MiB"] = peak_kib / 1024;
  if (const auto bound = peak_bounds().find(core->name); bound != peak_bounds().end() && peak_kib / 1024 > bound->second)
    state.SkipWithError(fmt::format("peak RSS {:.1f} MiB above its bound of {} MiB", peak_kib / 1024, bound->second).c_str());
}

// In the child: one core on the generated inputs, then its peak RSS (KiB) and frames on stdout.
int run_in_child(const std::string& name, long long frames) {
  for (const NamedCore& core : cores()) {
    if (name != core.name) continue;
    core.run(inputs_for(core.inputs, frames));
    return bench::print_peak(frames);  // the parent reads the peak
  }
  std::fprintf(stderr, "no core named %s\n", name.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--run") == 0) return run_in_child(argv[2], std::atoll(argv[3]));
  for (long long frames : {100'000LL, 1'000'000LL})  // made before anything is timed
    for (int which : {0, 1}) stream_file(frames, which);
  const int iterations = std::getenv("FAPKIT_BENCH_ITERATIONS") ? std::atoi(std::getenv("FAPKIT_BENCH_ITERATIONS")) : 3;
  auto rows = [iterations](benchmark::internal::Benchmark* row) {
    row->Arg(100'000)->Arg(1'000'000)->UseManualTime()->Iterations(iterations)->Unit(benchmark::kMillisecond);
  };
  rows(benchmark::RegisterBenchmark("wc -w", wc_words));
  for (const NamedCore& core : cores()) rows(benchmark::RegisterBenchmark(core.name, run_core, &core));
  return bench::run_benchmarks(argc, argv);
}
