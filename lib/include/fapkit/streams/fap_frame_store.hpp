#pragma once
// Every frame of a stream, held compactly, for the work that needs a whole stream at once
// (resampling, the player's page). FapFrame stays the working value: frames go in and come
// out as FapFrame; inside, a frame keeps its number, a 68-bit mask and the values of the
// FAPs it masks only, as 32-bit integers (FAP values are integers; a frame with a decimal
// value keeps its values as doubles instead), with FAP 1 / FAP 2 records kept aside. A
// frame masking FAPs 3-68 takes 296 bytes (a FapFrame: 624).
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

class FapFrameStore {
 public:
  void push_back(const FapFrame& frame);
  std::size_t size() const { return numbers_.size(); }
  bool empty() const { return numbers_.empty(); }
  long long number(std::size_t i) const { return numbers_[i]; }
  // Frame i as it went in (exactly: values, mask, records).
  void get(std::size_t i, FapFrame& frame) const;
  FapFrame operator[](std::size_t i) const {
    FapFrame frame;
    get(i, frame);
    return frame;
  }
  // Frees the room kept for frames to come.
  void shrink_to_fit();
  // The memory held, in bytes (capacities, not sizes).
  std::size_t bytes() const;

 private:
  std::vector<long long> numbers_;
  std::vector<std::uint64_t> masks_;   // two words per frame: bits 1..68, bit 0 = values are doubles
  std::vector<std::uint64_t> offsets_;  // per frame: its first value in ints_ or reals_
  std::vector<std::int32_t> ints_;
  std::vector<double> reals_;
  std::vector<std::pair<std::size_t, Viseme>> visemes_;  // by frame index, in order
  std::vector<std::pair<std::size_t, Expression>> expressions_;
};

struct StoredFapStream {
  FapHeader header;
  FapFrameStore frames;
  FapDialect dialect;
};

// The whole stream in compact memory. "-" reads standard input.
StoredFapStream read_fap_store(const std::string& path, const ReadOptions& options = {});

}  // namespace fapkit
