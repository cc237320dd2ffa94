#pragma once
// Tables of every frame of a sequence as one CSV (fap2fdt --all, track2fdt --all): the header
// "frame,region,a1,...,b6", then per frame one row per region 1..16, each number in the shortest
// text that reads back the same double.
#include <iosfwd>
#include <string>

#include "fapkit/model/fdt.hpp"

namespace fapkit {

class FdtFramesWriter {
 public:
  // Writes the header line.
  explicit FdtFramesWriter(std::ostream& out);
  void write(long long frame, const Fdt& table);

 private:
  std::ostream& out_;
  std::string line_;  // reused: formatting is most of the cost of this path
};

}  // namespace fapkit
