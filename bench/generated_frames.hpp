#pragma once
// What the benchmarks share: the folder their generated files go to, and the frames they
// feed on (every low-level FAP set, random values).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "fapkit/streams/fap_stream.hpp"

namespace fapkit::bench {

// FAPKIT_BENCH_DIR, or a folder of this process in the temp folder (removed by
// remove_own_bench_dir at the end).
inline std::filesystem::path bench_dir() {
  static const std::filesystem::path dir = [] {
    const char* chosen = std::getenv("FAPKIT_BENCH_DIR");
    std::filesystem::path path =
        chosen ? std::filesystem::path(chosen)
               : std::filesystem::temp_directory_path() / ("fapkit-bench-" + std::to_string(getpid()));
    std::filesystem::create_directories(path);
    return path;
  }();
  return dir;
}

inline void remove_own_bench_dir() {
  if (!std::getenv("FAPKIT_BENCH_DIR")) std::filesystem::remove_all(bench_dir());
}

// What a benchmark's main does after its own options: run what is registered, then remove this
// run's generated files.
inline int run_benchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  remove_own_bench_dir();
  return 0;
}

inline FapFrame random_frame(long long number, std::mt19937& random, int largest_value) {
  std::uniform_int_distribution<int> value(-largest_value, largest_value);
  FapFrame frame;
  frame.number = number;
  for (int fap = 3; fap <= fap_count; ++fap) frame.set(fap, value(random));
  return frame;
}

}  // namespace fapkit::bench
