#pragma once
// Every warning and error code of the FAP stream layer, in one table: its code string, its
// severity, where it is raised, a one-line meaning and the FapDialect flag it sets. The
// reader, the writer, validate, `fapkit info` and docs/stream-codes.md take their words from
// here (a test checks the page against the table).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "fapkit/core/error.hpp"
#include "fapkit/streams/fap_dialect.hpp"

namespace fapkit {

enum class StreamCode {
  // The reader's tolerated quirks, in the order `fapkit info` lists them.
  crlf, trailing_space, tab, comment, blank_line, no_final_newline,
  no_header, lone_integer, name_spaces, no_name, version_2_0,
  mask69, mask69_set, viseme_single, expression_single, decimal, ms_frames, frame_count,
  // Checks of the values (validate).
  unidirectional, range,
  // Errors: a stream with any of them is refused by every command.
  parse, io, frame_order, rotation, viseme, expression, frame_count_short,
  // The writer's.
  rounded, greta_record, renumbered,
  // Comparing two streams.
  fps_mismatch,
};

inline constexpr std::size_t stream_code_count = static_cast<std::size_t>(StreamCode::fps_mismatch) + 1;

enum class Severity { warning, error };

// Who raises a code.
enum class StreamStage { reader, checks, writer, compare };

struct StreamCodeInfo {
  StreamCode code;
  std::string_view id;  // "W-CRLF": stable, printed in brackets
  Severity severity;
  StreamStage stage;
  std::string_view meaning;  // one line; also the phrase `fapkit info` lists
  bool FapDialect::*flag;    // the dialect flag the reader sets with it; null for none
  std::string_view flag_name;
};

// The whole table, in StreamCode order.
std::span<const StreamCodeInfo> stream_codes();
const StreamCodeInfo& code_info(StreamCode code);
inline std::string_view code_id(StreamCode code) { return code_info(code).id; }
inline Severity severity_of(StreamCode code) { return code_info(code).severity; }
// The code of an id ("W-CRLF"), if it is one of the table's.
std::optional<StreamCode> find_stream_code(std::string_view id);

// The code's meaning, then ": detail" when detail is not empty.
std::string code_message(StreamCode code, std::string_view detail);
Warning make_warning(StreamCode code, SourceLocation where, std::string_view detail = {});

// A well-formed stream whose content the layer refuses (E-FRAME-ORDER, E-ROTATION, E-VISEME,
// E-EXPRESSION, E-FRAME-COUNT): a ParseError that knows its code, so that validate reports it
// under that code and every other command fails with the same message. Malformed text is a
// plain ParseError (E-PARSE); its message says what was expected.
class StreamError : public ParseError {
 public:
  StreamError(StreamCode code, SourceLocation where, std::string_view detail);
  StreamCode code() const noexcept { return code_; }

 private:
  StreamCode code_;
};

}  // namespace fapkit
