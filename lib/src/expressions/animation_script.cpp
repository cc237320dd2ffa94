#include "fapkit/expressions/animation_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include "core/file_kind_registry.hpp"
#include "core/text_input.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/core/io.hpp"

namespace fapkit {

namespace {

using detail::Token;

struct Keyword {
  std::string_view name;
  double AnimationOptions::*field;
  bool duration;  // seconds (>= 0); otherwise intensity (>= 0)
};
constexpr std::array<Keyword, 4> keywords{{{"intensity", &AnimationOptions::intensity, false},
                                           {"onset", &AnimationOptions::onset, true},
                                           {"hold", &AnimationOptions::hold, true},
                                           {"offset", &AnimationOptions::offset, true}}};

bool is_name(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

// A table's file: a path, or a name with an FDT format's extension.
bool is_path(std::string_view text) {
  return text.find('/') != std::string_view::npos || file_kind_for_extension(text, FileFamily::fdt) != nullptr;
}

// The column just after a token: where something missing after it would have been.
int after(const Token& token) { return token.column + static_cast<int>(token.text.size()); }

double non_negative(const Token& token, std::string_view what, const std::string& file, int line) {
  const auto value = detail::parse_double(token.text);
  if (!value) throw ParseError({file, line, token.column}, fmt::format("{}: \"{}\" is not a number", what, token.text));
  if (*value < 0) throw ParseError({file, line, token.column}, fmt::format("{}: {} is below 0", what, token.text));
  return *value;
}

ScriptEvent parse_event(const std::vector<Token>& tokens, const std::string& file, int line) {
  ScriptEvent event;
  event.start = non_negative(tokens[0], "the start time (seconds)", file, line);
  if (tokens.size() < 2)
    throw ParseError({file, line, after(tokens[0])}, "expected an expression name or an FDT path after the start time");
  const Token& target = tokens[1];
  event.target = std::string(target.text);
  event.is_path = is_path(target.text);
  event.where = {file, line, target.column};
  if (!event.is_path && !is_name(target.text))
    throw ParseError(event.where, fmt::format("\"{}\" is neither an expression name (letters, digits, _ and -) nor an "
                                              "FDT path (with a / or ending in .fdt, .csv or .txt)",
                                              target.text));
  std::array<bool, keywords.size()> seen{};
  for (std::size_t i = 2; i < tokens.size(); i += 2) {
    const Token& word = tokens[i];
    const auto found = std::find_if(keywords.begin(), keywords.end(), [&](const Keyword& k) { return k.name == word.text; });
    if (found == keywords.end())
      throw ParseError({file, line, word.column},
                       fmt::format("unknown keyword \"{}\" (expected intensity, onset, hold or offset)", word.text));
    const auto k = std::size_t(found - keywords.begin());
    if (seen[k]) throw ParseError({file, line, word.column}, fmt::format("{} is given twice", word.text));
    seen[k] = true;
    if (i + 1 >= tokens.size())
      throw ParseError({file, line, after(word)}, fmt::format("expected a number after {}", word.text));
    event.timing.*(found->field) = non_negative(tokens[i + 1], found->name, file, line);
  }
  return event;
}

}  // namespace

double AnimationScript::duration() const {
  double end = 0;
  for (const ScriptEvent& event : events) end = std::max(end, event.end());
  return end;
}

AnimationScript parse_animation_script(std::string_view text, const std::string& file) {
  // A file of another kind (a FAP stream, an image) is named for what it is, not taken
  // through the script grammar (whose first error would be about its first bytes). A .anim
  // file is a script unless its bytes are a picture's: a short broken script ("0") can look
  // like another text format, and the grammar's own message says more about it.
  const FileKind& kind = detect_file_kind(text, file);
  const FileFamily family = kind.family;
  if (std::filesystem::path(file).extension() != ".anim" || family == FileFamily::image || family == FileFamily::video)
    require_family(kind, FileFamily::script, file);
  AnimationScript script;
  script.file = file;
  for (const detail::TextLine& line : detail::split_lines(text)) {
    const std::string_view content = line.text.substr(0, line.text.find('#'));
    const std::vector<Token> tokens = detail::tokenize(content);
    if (!tokens.empty()) script.events.push_back(parse_event(tokens, file, line.number));
  }
  if (script.events.empty()) throw ParseError({file}, "the script has no event (one per line: START EXPRESSION [KEYWORD VALUE]...)");
  return script;
}

AnimationScript read_animation_script(const std::string& path) { return parse_animation_script(read_file(path), path); }

namespace {

constexpr std::string_view script_extensions[] = {".anim"};
constexpr FileKind script_kind{"animation_script", FileFamily::script, 0, "an animation script", script_extensions};

}  // namespace

namespace detail {

// A script's lines are free text to any other reader: only its extension names it.
extern "C" void fapkit_register_script_file_kinds(FileKindRegistry& registry) {
  registry.add(script_kind, [](const FileHead&) { return Sniffed{}; });
}

}  // namespace detail

ScriptAnimator::ScriptAnimator(const AnimationScript& script, const ExpressionLibrary& library,
                               const FdtToFapConverter& converter, double fps)
    : events_(script.events), zero_(converter.convert(Fdt{})), fps_(fps) {
  AnimationOptions check;
  check.fps = fps;
  check_animation_options(check);
  if (script.duration() * fps > 1e8) throw InvalidArgument({script.file}, "the animation would be longer than 10^8 frames");
  frames_ = std::llround(script.duration() * fps) + 1;

  // One FAP frame per distinct target; events are then taken in order of their start.
  const std::filesystem::path folder = std::filesystem::path(script.file).parent_path();
  std::map<std::string, const FapFrame*> resolved;
  std::vector<const FapFrame*> by_event;
  for (const ScriptEvent& event : events_) {
    auto& faps = resolved[event.target];
    if (!faps) {
      Fdt table;
      try {
        table = event.is_path ? read_fdt((folder / event.target).string()) : library.get(event.target);
      } catch (const Error& error) {
        throw ParseError(event.where, event.is_path ? fmt::format("cannot read the table: {}", error.what()) : error.message());
      }
      tables_.push_back(std::make_unique<FapFrame>(converter.convert(table)));
      faps = tables_.back().get();
    }
    by_event.push_back(faps);
  }
  std::vector<std::size_t> order(events_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return events_[a].start < events_[b].start; });
  for (std::size_t i : order) order_.push_back(i), faps_.push_back(by_event[i]);
}

std::vector<double> ScriptAnimator::weights(double t) const {
  std::vector<double> result;
  for (const ScriptEvent& event : events_) result.push_back(envelope(event.timing, t - event.start) * event.timing.intensity);
  return result;
}

bool ScriptAnimator::next(FapFrame& frame) {
  if (index_ >= frames_) return false;
  const double t = static_cast<double>(index_) / fps_;
  while (pending_ < order_.size() && events_[order_[pending_]].start <= t) {
    active_.push_back({&events_[order_[pending_]], faps_[pending_]});
    ++pending_;
  }
  // An event's envelope is 0 after its end, and may be 1 at it (no offset): keep it until then.
  std::erase_if(active_, [t](const Active& a) { return a.event->end() < t; });
  std::vector<WeightedFaps> parts;
  for (const Active& a : active_)
    parts.push_back({envelope(a.event->timing, t - a.event->start) * a.event->timing.intensity, a.faps});
  frame = weighted_faps(parts, zero_);
  round_for_stream(frame);
  frame.number = index_++;
  return true;
}

}  // namespace fapkit
