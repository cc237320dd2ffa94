#include "fapkit/core/file_kind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "core/file_kind_registry.hpp"
#include "core/text_input.hpp"

namespace fapkit {
namespace {

constexpr FileKind unknown_kind{"unknown", FileFamily::none, 0, "of no kind fapkit knows", {}};

struct FamilyName {
  FileFamily family;
  std::string_view name;
};
constexpr std::array<FamilyName, 9> family_names = {{
    {FileFamily::none, "a file fapkit knows"},
    {FileFamily::stream, "a FAP stream"},
    {FileFamily::fdt, "an FDT"},
    {FileFamily::fdt_frames, "a per-frame FDT CSV"},
    {FileFamily::face, "a face"},
    {FileFamily::landmarks, "a landmark file"},
    {FileFamily::image, "an image"},
    {FileFamily::video, "a video"},
    {FileFamily::script, "an animation script"},
}};

const detail::FileKindRegistry& registry() {
  static const detail::FileKindRegistry filled = [] {
    detail::FileKindRegistry kinds;
    detail::register_file_kinds(kinds);
    return kinds;
  }();
  return filled;
}

std::string squeezed_lower(std::string_view text) {
  std::string out;
  for (char c : text)
    if (c != ' ' && c != '\t') out += char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return out;
}

// The name of the first element after the prolog (declarations, comments, doctype).
std::string_view xml_root(std::string_view text) {
  std::size_t at = 0;
  while ((at = text.find('<', at)) != std::string_view::npos) {
    const std::string_view rest = text.substr(at + 1);
    if (rest.starts_with("?") || rest.starts_with("!")) {
      const std::size_t end = text.find(rest.starts_with("!--") ? "-->" : ">", at);
      if (end == std::string_view::npos) return {};
      at = end + 1;
      continue;
    }
    const std::size_t end = rest.find_first_of(" \t\r\n/>");
    return rest.substr(0, end);
  }
  return {};
}

detail::FileHead head_of(std::string_view text) {
  detail::FileHead head;
  head.bytes = text;
  std::string_view body = text;
  if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);
  body = detail::trim(body);
  if (body.starts_with('<')) {
    head.xml = true;
    head.xml_root = xml_root(body);
    return head;
  }
  head.lines = detail::split_lines(body);
  for (auto line = head.lines.begin(); line != head.lines.end(); ++line) {
    const std::string_view content = detail::trim(line->text);
    if (content.empty() || content.starts_with('#')) continue;
    head.first_line = content;
    head.header = squeezed_lower(content);
    const auto next = std::find_if(line + 1, head.lines.end(), [](const auto& l) { return !detail::trim(l.text).empty(); });
    if (next != head.lines.end()) head.next_line = next->text;
    break;
  }
  return head;
}

struct Best {
  const FileKind* kind = &unknown_kind;
  detail::Sniffed sniffed;
};

// The kind the content shows most strongly (the first registered among equals).
Best by_content(std::string_view text) {
  const detail::FileHead head = head_of(text);
  Best best;
  for (const auto& entry : registry().entries()) {
    const detail::Sniffed sniffed = entry.sniff(head);
    if (std::tie(sniffed.evidence, sniffed.length) > std::tie(best.sniffed.evidence, best.sniffed.length))
      best = {entry.kind, sniffed};
  }
  return best;
}

std::string extension_of(std::string_view path) { return squeezed_lower(std::filesystem::path(path).extension().string()); }

bool claims(const FileKind& kind, const std::string& extension) {
  return !extension.empty() && std::find(kind.extensions.begin(), kind.extensions.end(), extension) != kind.extensions.end();
}

// The one kind that claims the extension; unknown when none or several do.
const FileKind& by_extension(std::string_view path) {
  const std::string extension = extension_of(path);
  const FileKind* found = &unknown_kind;
  for (const auto& entry : registry().entries()) {
    if (!claims(*entry.kind, extension)) continue;
    if (found != &unknown_kind) return unknown_kind;
    found = entry.kind;
  }
  return *found;
}

}  // namespace

namespace detail {

void FileKindRegistry::add(const FileKind& kind, Sniffer sniff) { entries_.push_back({&kind, sniff}); }

Sniffed first_line_starts_with(const FileHead& head, std::initializer_list<std::string_view> prefixes) {
  Sniffed best;
  for (std::string_view prefix : prefixes)
    if (head.header.starts_with(prefix) && prefix.size() > best.length) best = {Evidence::first_line, prefix.size()};
  return best;
}

Sniffed signature_at(const FileHead& head, std::size_t offset, std::string_view signature) {
  const bool found = head.bytes.size() >= offset + signature.size() && head.bytes.substr(offset, signature.size()) == signature;
  return found ? Sniffed{Evidence::signature} : Sniffed{};
}

Sniffed xml_root_is(const FileHead& head, std::string_view root) {
  return head.xml && head.xml_root == root ? Sniffed{Evidence::xml_root} : Sniffed{};
}

}  // namespace detail

std::string_view family_description(FileFamily family) {
  for (const FamilyName& entry : family_names)
    if (entry.family == family) return entry.name;
  return family_names.front().name;
}

const FileKind& unknown_file_kind() { return unknown_kind; }

std::vector<const FileKind*> file_kinds() {
  std::vector<const FileKind*> kinds;
  for (const auto& entry : registry().entries()) kinds.push_back(entry.kind);
  return kinds;
}

const FileKind& file_kind_named(std::string_view name) {
  for (const auto& entry : registry().entries())
    if (entry.kind->name == name) return *entry.kind;
  return unknown_kind;
}

const FileKind& detect_file_kind(std::string_view text, std::string_view path) {
  const FileKind& extension = by_extension(path);
  const Best content = by_content(text);
  // Lines of numbers are the weakest signature (a FAP header cut to "2.1 25" has it too): an
  // extension that names a kind wins over it.
  if (content.sniffed.evidence == detail::Evidence::numbers && extension.family != FileFamily::none) return extension;
  return content.sniffed.evidence != detail::Evidence::none ? *content.kind : extension;
}

const FileKind& detect_file_kind_of(const std::string& path) {
  if (path == "-") return detect_file_kind({}, path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError({path}, "cannot open the file");
  std::string head(64 * 1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  // A cut last line would look like another kind of line: keep whole lines only (binary files are
  // told by their first bytes).
  if (!in.eof() && by_content(head.substr(0, 16)).sniffed.evidence != detail::Evidence::signature)
    if (const std::size_t end = head.rfind('\n'); end != std::string::npos) head.resize(end + 1);
  return detect_file_kind(head, path);
}

const FileKind* file_kind_for_extension(std::string_view path, FileFamily family) {
  const std::string extension = extension_of(path);
  for (const auto& entry : registry().entries())
    if (entry.kind->family == family && claims(*entry.kind, extension)) return entry.kind;
  return nullptr;
}

WrongFileKind::WrongFileKind(const std::string& path, const FileKind& kind, FileFamily wanted)
    : ParseError({path}, fmt::format("this is {}, not {}", kind.description, family_description(wanted))),
      kind_(&kind),
      wanted_(wanted) {}

void require_family(const FileKind& kind, FileFamily wanted, const std::string& path) {
  if (kind.family == FileFamily::none || kind.family == wanted) return;
  throw WrongFileKind(path, kind, wanted);
}

}  // namespace fapkit
