#include "fapkit/streams/stream_codes.hpp"

#include <algorithm>
#include <array>

namespace fapkit {
namespace {

using enum StreamCode;
constexpr Severity W = Severity::warning, E = Severity::error;
constexpr StreamStage reader = StreamStage::reader, checks = StreamStage::checks, writer = StreamStage::writer,
                      compare = StreamStage::compare;
#define FAPKIT_FLAG(name) &FapDialect::name, #name
#define FAPKIT_NO_FLAG nullptr, ""

constexpr StreamCodeInfo table[] = {
    {crlf, "W-CRLF", W, reader, "CRLF line endings", FAPKIT_FLAG(crlf)},
    {trailing_space, "W-TRAILING-SPACE", W, reader, "trailing whitespace", FAPKIT_FLAG(trailing_whitespace)},
    {tab, "W-TAB", W, reader, "TABs between tokens", FAPKIT_FLAG(tabs)},
    {comment, "W-COMMENT", W, reader, "'#' comment lines (skipped)", FAPKIT_FLAG(comments)},
    {blank_line, "W-BLANK-LINE", W, reader, "blank lines (skipped)", FAPKIT_FLAG(blank_lines)},
    {no_final_newline, "W-NO-FINAL-NEWLINE", W, reader, "no newline at the end of the file",
     FAPKIT_FLAG(no_final_newline)},
    {no_header, "W-NO-HEADER", W, reader, "no header: the file starts with a mask line (25 fps assumed)",
     FAPKIT_FLAG(no_header)},
    {lone_integer, "W-LONE-INTEGER", W, reader,
     "a lone integer first line instead of a header (SEMAINE; skipped, 25 fps assumed)",
     FAPKIT_FLAG(lone_integer_line)},
    {name_spaces, "W-NAME-SPACES", W, reader, "header name contains spaces", FAPKIT_FLAG(name_with_spaces)},
    {no_name, "W-NO-NAME", W, reader, "header has no name (`version fps nframes`)", FAPKIT_FLAG(no_name)},
    {version_2_0, "W-VERSION-2.0", W, reader,
     "version 2.0 (VREng divides its values by 20; fapkit takes them as written)", FAPKIT_FLAG(version_2_0)},
    {mask69, "W-MASK-69", W, reader, "69-entry masks (Greta): the 69th entry has no FAP", FAPKIT_FLAG(mask69)},
    {mask69_set, "W-MASK-69-SET", W, reader, "69th mask entry set: its value is read and dropped",
     FAPKIT_FLAG(slot69_set)},
    {viseme_single, "W-VISEME-SINGLE", W, reader, "FAP 1 (viseme) as one value, not the 4-field record",
     FAPKIT_FLAG(viseme_single)},
    {expression_single, "W-EXPRESSION-SINGLE", W, reader, "FAP 2 (expression) as one value, not the 6-field record",
     FAPKIT_FLAG(expression_single)},
    {decimal, "W-DECIMAL", W, reader, "decimal values (FAP values are integers)", FAPKIT_FLAG(decimals)},
    {ms_frames, "W-MS-FRAMES", W, reader, "frame numbers are millisecond timestamps", FAPKIT_FLAG(millisecond_frames)},
    {frame_count, "W-FRAME-COUNT", W, reader, "the header declares fewer frames than the file has",
     FAPKIT_FLAG(fewer_frames_declared)},

    {unidirectional, "W-UNIDIRECTIONAL", W, checks,
     "a unidirectional FAP below 0 (real files do this, e.g. Xface's lift_cheek)", FAPKIT_NO_FLAG},
    {range, "W-RANGE", W, checks, "a value beyond the FAP's default coding range (range x quant step)",
     FAPKIT_NO_FLAG},

    {parse, "E-PARSE", E, reader, "malformed input: the reader stops there", FAPKIT_NO_FLAG},
    {io, "E-IO", E, reader, "the file cannot be opened or read", FAPKIT_NO_FLAG},
    {frame_order, "E-FRAME-ORDER", E, reader, "frame numbers do not increase", FAPKIT_NO_FLAG},
    {rotation, "E-ROTATION", E, reader, "a rotation FAP beyond +-pi (314159 AU)", FAPKIT_NO_FLAG},
    {viseme, "E-VISEME", E, reader, "a FAP 1 viseme field out of range (select 0..14, blend 0..63, def 0/1)",
     FAPKIT_NO_FLAG},
    {expression, "E-EXPRESSION", E, reader,
     "a FAP 2 expression field out of range (select 0..6, intensity 0..63, init_face and def 0/1)", FAPKIT_NO_FLAG},
    {frame_count_short, "E-FRAME-COUNT", E, reader, "truncated: fewer frames than the header declares",
     FAPKIT_NO_FLAG},

    {rounded, "W-ROUNDED", W, writer, "decimal values rounded to integers", FAPKIT_NO_FLAG},
    {greta_record, "W-GRETA-RECORD", W, writer, "FAP 1 / FAP 2 records left out: Greta reads one value for each",
     FAPKIT_NO_FLAG},
    {renumbered, "W-RENUMBERED", W, writer,
     "frames renumbered 0..n-1 (a frame's time is its number / fps); the source's numbers are not kept",
     FAPKIT_NO_FLAG},

    {fps_mismatch, "W-FPS-MISMATCH", W, compare,
     "the two streams have different frame rates: frames are matched by number, so a pair is two different times",
     FAPKIT_NO_FLAG},
};
#undef FAPKIT_FLAG
#undef FAPKIT_NO_FLAG

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < std::size(table); ++i)
    if (static_cast<std::size_t>(table[i].code) != i) return false;
  return true;
}
static_assert(in_enum_order(), "the table lists every StreamCode once, in enum order");
static_assert(std::size(table) == stream_code_count);

}  // namespace

std::span<const StreamCodeInfo> stream_codes() { return table; }

const StreamCodeInfo& code_info(StreamCode code) { return table[static_cast<std::size_t>(code)]; }

std::optional<StreamCode> find_stream_code(std::string_view id) {
  auto found = std::find_if(std::begin(table), std::end(table), [&](const StreamCodeInfo& c) { return c.id == id; });
  if (found == std::end(table)) return std::nullopt;
  return found->code;
}

std::string code_message(StreamCode code, std::string_view detail) {
  std::string message(code_info(code).meaning);
  if (!detail.empty()) message.append(": ").append(detail);
  return message;
}

Warning make_warning(StreamCode code, SourceLocation where, std::string_view detail) {
  return Warning{std::string(code_id(code)), std::move(where), code_message(code, detail)};
}

StreamError::StreamError(StreamCode code, SourceLocation where, std::string_view detail)
    : ParseError(std::move(where), code_message(code, detail)), code_(code) {}

}  // namespace fapkit
