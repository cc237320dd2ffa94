#pragma once
// Reading MPEG-4 ASCII .fap files in every dialect that peers write (see fap_dialect.hpp).
//
// The format: an optional header `version name fps nframes`, then per frame a mask line
// (one 0/1 per FAP, FAP 1 first; 68 entries, or 69 as Greta writes) and a data line (frame
// number, then one value per masked FAP in FAP order). A line's place in the strict
// mask/data alternation decides what it is: a data line of zeros looks like a mask line.
// FAP 1 and FAP 2 may be the standard's records (4 and 6 fields) or single values; the
// data line's token count tells which.
//
// Malformed input raises ParseError naming file, line, column and what was expected. A
// well-formed stream whose content validate calls an error (frame numbers that do not
// increase, a rotation beyond +-pi, FAP 1 / FAP 2 record fields out of range, fewer frames
// than the header declares) raises StreamError (stream_codes.hpp) at that frame's data
// line, so that every command refuses what validate refuses, with the same message.
// Tolerated quirks go to the warning sink, each code once per stream (at its first place);
// the codes are the reader's in stream_codes.hpp. A header declaring more frames than
// present is an error (a truncated file).
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_stream.hpp"
#include "fapkit/streams/fap_unmasked.hpp"
#include "fapkit/streams/stream_codes.hpp"

namespace fapkit {

struct ReadOptions {
  WarningSink warnings;  // empty: warnings are dropped
  // Set: every frame comes out with all low-level FAPs set, resolved by this policy.
  // Unset (default): frames as written, which is what writing back needs.
  std::optional<UnmaskedPolicy> unmasked;
  // false: frames with content errors are read as written, for a caller that checks them
  // itself (validate, which reports every problem rather than the first).
  bool check_content = true;
};

// The longest line accepted; longer ones are an error rather than unbounded memory.
inline constexpr std::size_t max_fap_line_length = 1 << 20;

// Frame-at-a-time reading: holds one frame, so a stream of any length reads in constant
// memory. The header (or its absence) is read by the constructor.
class FapReader {
 public:
  // name: the file name used in diagnostics.
  FapReader(std::istream& in, std::string name, ReadOptions options = {});
  // Opens path ("-" = standard input); throws IoError.
  explicit FapReader(const std::string& path, ReadOptions options = {});
  // Reads text in memory without copying it: text must outlive the reader.
  static FapReader from_text(std::string_view text, std::string name, ReadOptions options = {});
  ~FapReader();
  FapReader(const FapReader&) = delete;
  FapReader& operator=(const FapReader&) = delete;

  const FapHeader& header() const;
  // Reads the next frame into frame; false at the end of the stream, after the checks of
  // the whole file (the header's frame count).
  bool next(FapFrame& frame);
  // What was found so far; complete once next() returned false.
  const FapDialect& dialect() const;
  long long frames_read() const;
  // Line of the last data line read (for diagnostics of later checks).
  int line() const;
  const std::string& name() const;

 private:
  struct TextTag {};
  FapReader(TextTag, std::string_view text, std::string name, ReadOptions options);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole stream in memory. "-" reads standard input.
FapStream read_fap_file(const std::string& path, const ReadOptions& options = {});

// The streams a list of paths names: each folder stands for every .fap file below it (sorted),
// other paths ("-" among them) are kept as given. Throws InvalidArgument when that is none.
std::vector<std::string> fap_stream_paths(const std::vector<std::string>& paths);
FapStream read_fap_text(const std::string& text, const std::string& name, const ReadOptions& options = {});

}  // namespace fapkit
