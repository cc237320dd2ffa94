#pragma once
// FAP streams: the frames of an MPEG-4 ASCII .fap file, in memory.
#include <array>
#include <bitset>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/streams/fap_dialect.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit {

// FAP 1 as the standard's full record.
struct Viseme {
  int select1 = 0, select2 = 0;  // 0..14
  int blend = 0;                 // 0..63: 63 = select1 only
  int def = 0;                   // 0/1
  friend bool operator==(const Viseme&, const Viseme&) = default;
};

// FAP 2 as the standard's full record.
struct Expression {
  int select1 = 0, intensity1 = 0;  // 0..6, 0..63
  int select2 = 0, intensity2 = 0;
  int init_face = 0, def = 0;  // 0/1
  friend bool operator==(const Expression&, const Expression&) = default;
};

struct FapFrame {
  long long number = 0;                        // as written: a frame index, or milliseconds
  std::bitset<fap_count + 1> mask;             // mask[n]: FAP n is set in this frame (n = 1..68)
  std::array<double, fap_count + 1> values{};  // values[n]; 0 where unmasked; [0] unused
  // FAP 1 / FAP 2 written as full records; when masked in the one-value form, the value is
  // in values[1] / values[2] and these stay empty.
  std::optional<Viseme> viseme;
  std::optional<Expression> expression;

  bool has(int fap) const { return mask.test(static_cast<std::size_t>(fap)); }
  double value(int fap) const { return values[static_cast<std::size_t>(fap)]; }
  void set(int fap, double value) {
    mask.set(static_cast<std::size_t>(fap));
    values[static_cast<std::size_t>(fap)] = value;
  }
  void clear(int fap) {
    mask.reset(static_cast<std::size_t>(fap));
    values[static_cast<std::size_t>(fap)] = 0;
  }
  friend bool operator==(const FapFrame&, const FapFrame&) = default;
};

struct FapHeader {
  bool present = false;  // false: the file had no header line
  std::string version = "2.1";
  std::string name;
  double fps = 25;
  std::optional<long long> declared_frames;  // the header's frame count
};

struct FapStream {
  FapHeader header;
  std::vector<FapFrame> frames;
  FapDialect dialect;  // how the source file was written (filled by the reader)
};

}  // namespace fapkit
