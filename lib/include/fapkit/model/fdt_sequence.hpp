#pragma once
// A Facial Deformation Table per frame of a stream (what `fapkit fap2fdt --all` writes),
// written a frame at a time in constant memory.
//   csv: the header `frame,region,a1,...,a6,b1,...,b6`, then 16 rows per frame (regions
//     1..16 in order); `frame` is the frame's 0-based index in the sequence (fap2fdt --all and
//     track2fdt --all alike: what --frame N counts, and the .npy's first axis). Numbers are the shortest decimal that reads back as the same double,
//     or rounded to a fixed number of decimals when one is chosen (not lossless then).
//   npy: NumPy's .npy format 1.0: one float64 array, little-endian, C order, of shape
//     (frames, 16, 12): [f][k - 1][j] is parameter j (a1..a6, b1..b6) of region k in frame
//     f. The frame numbers are not in it (frames are 0..n-1 in stream order). Needs a file,
//     not standard output: the header, which holds the frame count, is written last.
// Files are written whole or not at all (fapkit/core/io.hpp).
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

enum class FdtSequenceFormat { csv, npy };
inline constexpr EnumName<FdtSequenceFormat> fdt_sequence_format_names[] = {{FdtSequenceFormat::csv, "csv"},
                                                                            {FdtSequenceFormat::npy, "npy"}};
constexpr std::span<const EnumName<FdtSequenceFormat>> enum_names(FdtSequenceFormat) {
  return fdt_sequence_format_names;
}
// npy for a path ending in .npy; csv for .csv, "-" or a path without an extension. Throws
// InvalidArgument for any other extension: a table per frame is not a table (.fdt) nor
// anything else its name would say.
FdtSequenceFormat fdt_sequence_format_for_path(std::string_view path);

struct FdtSequenceOptions {
  FdtSequenceFormat format = FdtSequenceFormat::csv;
  std::optional<int> decimals;  // csv: fixed decimals (0..max_fdt_decimals) instead of the shortest exact form
};

// How frames look in the file, apart from the writing, so that several threads can format
// frames at once (FdtSequenceWriter::write_formatted then takes their text in order).
class FdtSequenceFormatter {
 public:
  // Throws InvalidArgument for decimals outside 0..max_fdt_decimals.
  explicit FdtSequenceFormatter(FdtSequenceOptions options = {});
  // Appends the frame's rows (csv) or its 192 doubles (npy).
  void append(std::string& out, long long frame, const Fdt& table) const;

 private:
  FdtSequenceOptions options_;
};

class FdtSequenceWriter {
 public:
  // path: "-" is standard output (csv only). Throws IoError, InvalidArgument.
  FdtSequenceWriter(std::string path, FdtSequenceOptions options = {});
  ~FdtSequenceWriter();
  FdtSequenceWriter(const FdtSequenceWriter&) = delete;
  FdtSequenceWriter& operator=(const FdtSequenceWriter&) = delete;

  // frame: the frame's number (csv's first column).
  void write(long long frame, const Fdt& table);
  // `frames` frames as formatter() made them.
  void write_formatted(std::string_view text, long long frames);
  const FdtSequenceFormatter& formatter() const;
  // Completes the file; without it, path is left untouched.
  void finish();
  long long frames_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct FdtSequenceFrame {
  long long frame = 0;
  Fdt table;
  friend bool operator==(const FdtSequenceFrame&, const FdtSequenceFrame&) = default;
};

// Reads the csv form back (every frame in memory). Throws ParseError with file, line and
// column: a bad header, a row of the wrong length, a value that is not a number, regions
// out of order or missing.
std::vector<FdtSequenceFrame> parse_fdt_sequence_csv(std::string_view text, const std::string& file = {});
std::vector<FdtSequenceFrame> read_fdt_sequence_csv(const std::string& path);

}  // namespace fapkit
