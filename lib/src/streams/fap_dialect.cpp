#include "fapkit/streams/fap_dialect.hpp"

#include <fmt/format.h>

#include "fapkit/streams/stream_codes.hpp"

namespace fapkit {

std::string dialect_name(const FapDialect& d) {
  std::string family = d.mask69 && !d.mask68 ? "Greta" : "MPEG-4";
  std::string masks = d.mask68 && d.mask69 ? "68- and 69-entry masks" : d.mask69 ? "69-entry masks" : "68-entry masks";
  return fmt::format("{} ({}{})", family, masks, d.headerless() ? ", headerless" : "");
}

std::vector<std::string> quirks(const FapDialect& d) {
  std::vector<std::string> found;
  for (const StreamCodeInfo& code : stream_codes())
    if (code.flag && d.*code.flag) found.emplace_back(code.meaning);
  auto note = [&](bool present, std::string what) {
    if (present) found.push_back(std::move(what));
  };
  note(d.mask68 && d.mask69, "mask length changes between 68 and 69");
  note(d.crlf && d.lf, "LF line endings as well (mixed)");
  note(d.first_frame && *d.first_frame != 0 && !d.millisecond_frames,
       fmt::format("frames numbered from {}", d.first_frame.value_or(0)));
  note(d.empty_frames, "frames that set no FAP");
  note(d.mask_changes, "mask changes mid-stream");
  return found;
}

std::string high_level_forms(const FapDialect& d) {
  std::string forms;
  auto note = [&](bool present, const char* what) {
    if (present) forms += (forms.empty() ? "" : ", ") + std::string(what);
  };
  note(d.viseme_records, "FAP 1 as viseme records");
  note(d.viseme_single, "FAP 1 as single values");
  note(d.expression_records, "FAP 2 as expression records");
  note(d.expression_single, "FAP 2 as single values");
  return forms.empty() ? "not set" : forms;
}

}  // namespace fapkit
