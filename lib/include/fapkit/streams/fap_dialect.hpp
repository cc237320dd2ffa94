#pragma once
// How a .fap file was written: the dialect and the quirks the reader met on the way.
// `fapkit info` prints it; nothing here changes the frames that were read.
#include <optional>
#include <string>
#include <vector>

namespace fapkit {

struct FapDialect {
  // What the file is like (no warning).
  bool mask68 = false;  // 68-entry masks (the standard)
  bool lf = false;      // lines ending in LF
  bool viseme_records = false;      // FAP 1 as select1 select2 blend def
  bool expression_records = false;  // FAP 2 as the six-field record
  bool mask_changes = false;        // not every frame masks the same FAPs
  bool empty_frames = false;        // frames that set no FAP
  std::optional<long long> first_frame;  // number of the first frame

  // Quirks: each is set with its reader warning (stream_codes.hpp names the code of each).
  bool crlf = false;
  bool trailing_whitespace = false;
  bool tabs = false;
  bool comments = false;
  bool blank_lines = false;
  bool no_final_newline = false;
  bool no_header = false;          // the file starts with its first mask line
  bool lone_integer_line = false;  // a lone integer first line instead of a header (SEMAINE)
  bool name_with_spaces = false;
  bool no_name = false;
  bool version_2_0 = false;
  bool mask69 = false;     // 69-entry masks (Greta: one slot past FAP 68)
  bool slot69_set = false;
  bool viseme_single = false;
  bool expression_single = false;
  bool decimals = false;
  bool millisecond_frames = false;  // frame numbers step by 1000 / fps: timestamps in ms
  bool fewer_frames_declared = false;

  bool headerless() const { return no_header || lone_integer_line; }
};

// The dialect in a few words: "MPEG-4 (68-entry masks)", "Greta (69-entry masks, headerless)".
std::string dialect_name(const FapDialect& dialect);
// Every quirk found, one short phrase each (the meanings of stream_codes.hpp), then what is
// unusual without being a quirk (mixed line endings, frames numbered from 1, ...).
std::vector<std::string> quirks(const FapDialect& dialect);
// How FAP 1 and FAP 2 are written: "FAP 1 as viseme records, FAP 2 as single values", or
// "not set".
std::string high_level_forms(const FapDialect& dialect);

}  // namespace fapkit
