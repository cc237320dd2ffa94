#pragma once
// Writing .fap files that every peer reads.
//   mpeg4 (default): the canonical MPEG-4 2.1 file: header `2.1 <name> <fps> <nframes>`
//     (spaces in the name become '_', nframes is what was written), 68-entry masks, LF,
//     single spaces, integer values; FAP 1 / FAP 2 records are written as records.
// Frames are numbered 0..n-1 in both dialects: a frame's time is its number / fps, and
// players (Xface) index their frame array by the number. Where that changes a source's
// numbers (SEMAINE's millisecond timestamps, streams numbered from 1) the writer warns
// W-RENUMBERED once; keep_frame_numbers writes the numbers as they are.
//   greta: what Greta's reader takes: 69-entry masks (the 69th always 0), every token
//     followed by a space, as Greta's own writer does. Greta reads one integer for FAP 1
//     and FAP 2, so their records are left out (warning W-GRETA-RECORD).
// Decimal values are rounded to the nearest integer (warning W-ROUNDED, once per file; the
// writer's codes are in stream_codes.hpp).
// Files are written whole or not at all (fapkit/io.hpp); "-" is standard output.
#include <memory>
#include <string>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

enum class FapOutputDialect { mpeg4, greta };
inline constexpr EnumName<FapOutputDialect> output_dialect_names[] = {{FapOutputDialect::mpeg4, "mpeg4"},
                                                                      {FapOutputDialect::greta, "greta"}};
constexpr std::span<const EnumName<FapOutputDialect>> enum_names(FapOutputDialect) { return output_dialect_names; }

struct WriteOptions {
  FapOutputDialect dialect = FapOutputDialect::mpeg4;
  bool keep_frame_numbers = false;
  WarningSink warnings;  // empty: warnings are dropped
  // FapWriter: the header's declared_frames is the count that will be written (a generator's,
  // not a file's claim). Standard output and pipes then get the header at once and the frames
  // as they are written, so that the stream can feed a pipe; finish() throws IoError when
  // the count differs. Otherwise they get everything at finish(), once the count is known.
  bool exact_frame_count = false;
};

std::string format_fap(const FapStream& stream, const WriteOptions& options = {});
void write_fap_file(const std::string& path, const FapStream& stream, const WriteOptions& options = {});

// Frame-at-a-time writing in constant memory. The header's frame count is only known at
// the end, so the body goes to an anonymous temporary file and finish() assembles header
// and body into path. Destroyed without finish(), it leaves path untouched.
class FapWriter {
 public:
  FapWriter(std::string path, FapHeader header, WriteOptions options = {});
  ~FapWriter();
  FapWriter(const FapWriter&) = delete;
  FapWriter& operator=(const FapWriter&) = delete;

  void write(const FapFrame& frame);
  void finish();
  long long frames_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fapkit
