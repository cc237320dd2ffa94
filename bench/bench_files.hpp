#pragma once
// The peak resident memory of a benchmark's job, measured in a fresh process of the benchmark's
// own executable, so that nothing else the benchmark did inflates the high-water mark.
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace fapkit::bench {

// Runs this executable with `option file` (its main answers by printing "<peak KiB> <count>");
// the peak in KiB, or a negative number when the child failed.
inline double child_peak_kib(const std::string& option, const std::string& file) {
  // Appended piece by piece: "literal" + std::string trips GCC 12's -Wrestrict false positive.
  std::string command = "'";
  command += std::filesystem::read_symlink("/proc/self/exe").string();
  command += "' ";
  command += option;
  command += " '";
  command += file;
  command += "'";
  double peak_kib = -1;
  std::FILE* child = popen(command.c_str(), "r");
  if (!child || std::fscanf(child, "%lf", &peak_kib) != 1) peak_kib = -1;
  if (child) pclose(child);
  return peak_kib;
}

// The answer of such a child: this process's peak resident memory and a count.
inline int print_peak(long long count) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("%ld %lld\n", usage.ru_maxrss, count);
  return 0;
}

}  // namespace fapkit::bench
