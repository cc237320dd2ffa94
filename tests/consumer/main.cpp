// Built against an installed fapkit: proves headers, library and CMake package agree.
#include <fapkit/faces/spec.hpp>

#include <cstdio>

int main() {
  const auto& faps = fapkit::fap_table();
  if (faps.size() != 68 || fapkit::fap_info(3).name != "open_jaw") return 1;
  std::printf("consumer: %zu FAPs, FAP 3 = %s\n", faps.size(), fapkit::fap_info(3).name.c_str());
  return 0;
}
