#pragma once
// How a .fap file was written: the dialect and the quirks the reader met on the way.
// `fapkit info` prints it; nothing here changes the frames that were read.
#include <optional>
#include <string>
#include <vector>

namespace fapkit {

struct FapDialect {
  bool mask68 = false;  // 68-entry masks (the standard)
  bool mask69 = false;  // 69-entry masks (Greta: one slot past FAP 68)
  bool slot69_set = false;  // a 69th mask entry was 1; its value was read and dropped
  bool mask_changes = false;  // not every frame masks the same FAPs

  bool headerless = false;
  std::optional<long long> lone_integer;  // a lone integer first line (SEMAINE), its value
  bool name_with_spaces = false;
  bool version_2_0 = false;  // VREng divides 2.0 values by 20; fapkit takes them as written

  bool lf = false;    // lines ending in LF
  bool crlf = false;  // lines ending in CR LF
  bool no_final_newline = false;
  bool trailing_whitespace = false;
  bool tabs = false;
  bool comments = false;  // `#` lines
  bool blank_lines = false;

  bool decimals = false;  // values with a fraction (Xface's writer)
  bool viseme_records = false;      // FAP 1 as select1 select2 blend def
  bool viseme_single = false;       // FAP 1 as one value
  bool expression_records = false;  // FAP 2 as the six-field record
  bool expression_single = false;   // FAP 2 as one value

  std::optional<long long> first_frame;  // number of the first frame
  bool millisecond_frames = false;       // frame numbers step by 1000 / fps: timestamps in ms
  bool empty_frames = false;             // frames that set no FAP
  bool fewer_frames_declared = false;    // the header's count is below the frames present
};

// The dialect in a few words: "MPEG-4 (68-entry masks)", "Greta (69-entry masks, headerless)".
std::string dialect_name(const FapDialect& dialect);
// Every quirk found, one short phrase each ("CRLF line endings", "no header", ...).
std::vector<std::string> quirks(const FapDialect& dialect);

}  // namespace fapkit
