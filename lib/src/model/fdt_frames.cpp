#include "fapkit/model/fdt_frames.hpp"

#include <array>
#include <charconv>
#include <ostream>

namespace fapkit {

FdtFramesWriter::FdtFramesWriter(std::ostream& out) : out_(out) {
  out_ << "frame,region";
  for (auto name : quadratic_parameter_names) out_ << ',' << name;
  out_ << '\n';
}

void FdtFramesWriter::write(long long frame, const Fdt& table) {
  auto append = [this](auto value) {
    std::array<char, 32> text;
    line_.append(text.data(), std::to_chars(text.data(), text.data() + text.size(), value).ptr);
  };
  for (int region = 1; region <= fdt_region_count; ++region) {
    line_.clear();
    append(frame);
    line_ += ',';
    append(region);
    for (double value : table.region(region).parameters()) {
      line_ += ',';
      append(value + 0.0);  // + 0.0 turns -0 into 0
    }
    line_ += '\n';
    out_ << line_;
  }
}

}  // namespace fapkit
