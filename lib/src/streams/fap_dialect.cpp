#include "fapkit/streams/fap_dialect.hpp"

#include <fmt/format.h>

namespace fapkit {

std::string dialect_name(const FapDialect& d) {
  std::string family = d.mask69 && !d.mask68 ? "Greta" : "MPEG-4";
  std::string masks = d.mask68 && d.mask69 ? "68- and 69-entry masks" : d.mask69 ? "69-entry masks" : "68-entry masks";
  return fmt::format("{} ({}{})", family, masks, d.headerless ? ", headerless" : "");
}

std::vector<std::string> quirks(const FapDialect& d) {
  std::vector<std::string> found;
  auto note = [&](bool present, std::string what) {
    if (present) found.push_back(std::move(what));
  };
  note(d.mask68 && d.mask69, "mask length changes between 68 and 69");
  note(d.slot69_set, "69th mask entry set (value dropped)");
  note(d.headerless && !d.lone_integer, "no header");
  if (d.lone_integer) found.push_back(fmt::format("lone integer first line ({}), no header", *d.lone_integer));
  note(d.name_with_spaces, "header name contains spaces");
  note(d.version_2_0, "version 2.0");
  note(d.crlf && d.lf, "mixed CRLF and LF line endings");
  note(d.crlf && !d.lf, "CRLF line endings");
  note(d.no_final_newline, "no final newline");
  note(d.trailing_whitespace, "trailing whitespace");
  note(d.tabs, "TABs");
  note(d.comments, "# comment lines");
  note(d.blank_lines, "blank lines");
  note(d.decimals, "decimal values");
  note(d.viseme_single, "FAP 1 as a single value");
  note(d.viseme_records, "FAP 1 as viseme records");
  note(d.expression_single, "FAP 2 as a single value");
  note(d.expression_records, "FAP 2 as expression records");
  note(d.millisecond_frames, "frame numbers are millisecond timestamps");
  note(d.first_frame && *d.first_frame != 0 && !d.millisecond_frames,
       fmt::format("frames start at {}", d.first_frame.value_or(0)));
  note(d.empty_frames, "frames that set no FAP");
  note(d.mask_changes, "mask changes mid-stream");
  note(d.fewer_frames_declared, "header declares fewer frames than present");
  return found;
}

}  // namespace fapkit
