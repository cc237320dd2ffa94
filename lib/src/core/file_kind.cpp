#include "fapkit/core/file_kind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

#include "core/text_input.hpp"
#include "fapkit/core/error.hpp"

namespace fapkit {
namespace {

constexpr std::string_view stream_commands = "fapkit info, validate, convert, compare, fap2fdt, roundtrip, render, player";
constexpr std::string_view fdt_commands = "fapkit fdt show, fdt compare, fdt mean, fdt2fap, render";
constexpr std::string_view face_commands = "fapkit face info, render, and --face of every command";
constexpr std::string_view landmark_commands = "fapkit landmarks2fdt, track2fap, track2fdt, render";

constexpr std::string_view image_commands = "fapkit landmarks, warp, and every command that takes landmarks";
constexpr std::string_view video_commands = "fapkit track, and every command that takes a landmark track";

constexpr std::array<FileKindInfo, 20> kinds = {{
    {FileKind::unknown, FileFamily::none, "of no kind fapkit knows", "no fapkit command"},
    {FileKind::fap_stream, FileFamily::stream, "a FAP stream", stream_commands},
    {FileKind::fdt_xml, FileFamily::fdt, "an FDT (XML)", fdt_commands},
    {FileKind::fdt_csv, FileFamily::fdt, "an FDT (CSV)", fdt_commands},
    {FileKind::fdt_table, FileFamily::fdt, "an FDT (text table)", fdt_commands},
    {FileKind::fdt_frames_csv, FileFamily::fdt_frames, "a per-frame FDT CSV (fap2fdt --all)",
     "a program that reads CSV (fapkit writes it)"},
    {FileKind::face_xml, FileFamily::face, "a face (XML)", face_commands},
    {FileKind::face_csv, FileFamily::face, "a face (CSV)", face_commands},
    {FileKind::face_greta, FileFamily::face, "a Greta face (*_FDPs.txt)", face_commands},
    {FileKind::face_visage, FileFamily::face, "a visage face (text .fdp)", face_commands},
    {FileKind::face_xface, FileFamily::face, "an Xface face (XML .fdp, no coordinates)", "no fapkit command"},
    {FileKind::landmarks_pts, FileFamily::landmarks, "a landmark set (.pts)", landmark_commands},
    {FileKind::landmarks_xy, FileFamily::landmarks, "a landmark set (x y lines)", landmark_commands},
    {FileKind::landmarks_sequence, FileFamily::landmarks, "a feature-point landmark sequence (frame,fp,x,y)",
     landmark_commands},
    {FileKind::landmarks_openface, FileFamily::landmarks, "an OpenFace landmark track (CSV)", landmark_commands},
    {FileKind::landmarks_mediapipe_text, FileFamily::landmarks, "MediaPipe landmarks (text)", landmark_commands},
    {FileKind::landmarks_mediapipe_json, FileFamily::landmarks, "MediaPipe landmarks (JSON)", landmark_commands},
    {FileKind::image, FileFamily::image, "an image (PNG or JPEG)", image_commands},
    {FileKind::video, FileFamily::video, "a video", video_commands},
    {FileKind::animation_script, FileFamily::script, "an animation script", "fapkit animate"},
}};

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

// A text that names a kind: an extension, an XML root element, the start of a first line.
struct KindRule {
  std::string_view text;
  FileKind kind;
};
// Where the content is silent: the extension's usual kind.
constexpr std::array<KindRule, 19> extension_rules = {{
    {".fap", FileKind::fap_stream},
    {".anim", FileKind::animation_script},
    {".fdt", FileKind::fdt_xml},
    {".fdp", FileKind::face_visage},
    {".png", FileKind::image},
    {".jpg", FileKind::image},
    {".jpeg", FileKind::image},
    {".mp4", FileKind::video},
    {".m4v", FileKind::video},
    {".mov", FileKind::video},
    {".mkv", FileKind::video},
    {".webm", FileKind::video},
    {".avi", FileKind::video},
    {".mpg", FileKind::video},
    {".mpeg", FileKind::video},
    {".ts", FileKind::video},
    {".ogv", FileKind::video},
    {".wmv", FileKind::video},
    {".3gp", FileKind::video},
}};

// Binary files by their first bytes (the signatures the formats define).
struct Signature {
  std::size_t offset;
  std::string_view bytes;
  FileKind kind;
};
constexpr std::array<Signature, 9> signatures = {{
    {0, "\x89PNG\r\n\x1a\n", FileKind::image},
    {0, "\xFF\xD8\xFF", FileKind::image},                     // JPEG
    {4, "ftyp", FileKind::video},                              // MP4, QuickTime, 3GP (ISO base media)
    {0, "\x1A\x45\xDF\xA3", FileKind::video},                 // Matroska, WebM (EBML)
    {8, "AVI ", FileKind::video},                              // RIFF AVI
    {0, "OggS", FileKind::video},
    {0, "FLV\x01", FileKind::video},
    {0, std::string_view("\x00\x00\x01\xBA", 4), FileKind::video},  // MPEG program stream
    {0, "\x30\x26\xB2\x75\x8E\x66\xCF\x11", FileKind::video},   // ASF (WMV)
}};

constexpr std::array<KindRule, 3> xml_roots = {{
    {"fdt", FileKind::fdt_xml},
    {"face", FileKind::face_xml},
    {"xfdp", FileKind::face_xface},
}};

// The first content line, in lower case without spaces, starts with the text (the first rule
// that matches decides).
constexpr std::array<KindRule, 12> header_rules = {{
    {"frame,region,", FileKind::fdt_frames_csv},
    {"region,", FileKind::fdt_csv},
    {"fp,", FileKind::face_csv},
    {"expression:", FileKind::fdt_table},
    {"subjects:", FileKind::fdt_table},
    {"frame,fp,", FileKind::landmarks_sequence},
    {"frame,", FileKind::landmarks_openface},  // FeatureExtraction
    {"face,", FileKind::landmarks_openface},   // FaceLandmarkImg
    {"version:", FileKind::landmarks_pts},
    {"n_points:", FileKind::landmarks_pts},
    {"npoints:", FileKind::landmarks_pts},     // OpenFace's .pts
    {"landmark{", FileKind::landmarks_mediapipe_text},
}};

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

bool all_digits(std::string_view token) {
  return !token.empty() && std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_number(std::string_view token) { return detail::parse_double(token).has_value(); }

// A FAP stream starts with a header "version name... fps frames", a mask line (68 or 69
// entries of 0/1) or, as SEMAINE writes, a lone frame count.
bool looks_like_fap_start(std::string_view line) {
  const auto tokens = detail::tokenize(line);
  if (tokens.empty()) return false;
  if (tokens.size() == 1) return all_digits(tokens[0].text);
  if (tokens.size() >= 68 && std::all_of(tokens.begin(), tokens.end(), [](const detail::Token& t) {
        return t.text == "0" || t.text == "1";
      }))
    return true;
  return tokens.size() >= 3 && (tokens[0].text == "2.1" || tokens[0].text == "2.0") &&
         is_number(tokens[tokens.size() - 1].text) && is_number(tokens[tokens.size() - 2].text);
}

FileKind by_content(std::string_view text) {
  for (const Signature& signature : signatures)
    if (text.size() >= signature.offset + signature.bytes.size() &&
        text.substr(signature.offset, signature.bytes.size()) == signature.bytes)
      return signature.kind;
  std::string_view body = text;
  if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);
  body = detail::trim(body);
  if (body.starts_with('<')) {
    const std::string_view root = xml_root(body);
    for (const KindRule& rule : xml_roots)
      if (root == rule.text) return rule.kind;
    return FileKind::unknown;
  }
  const auto lines = detail::split_lines(body);
  if (std::any_of(lines.begin(), lines.end(), [](const auto& l) { return detail::trim(l.text) == "#START"; }))
    return FileKind::face_greta;
  for (auto line = lines.begin(); line != lines.end(); ++line) {
    const std::string_view content = detail::trim(line->text);
    if (content.empty() || content.starts_with('#')) continue;
    const std::string header = squeezed_lower(content);
    for (const KindRule& rule : header_rules)
      if (header.starts_with(rule.text)) return rule.kind;
    if (header == "{") return FileKind::landmarks_pts;  // a .pts file without header lines
    if (header.starts_with('{') || header.starts_with('[')) return FileKind::landmarks_mediapipe_json;
    if (looks_like_fap_start(content)) return FileKind::fap_stream;
    // "x y" lines: the first two say so (a damaged FAP header of two numbers has a mask line next).
    auto is_point = [](std::string_view text) {
      const auto tokens = detail::tokenize(text);
      return tokens.size() == 2 && is_number(tokens[0].text) && is_number(tokens[1].text);
    };
    const auto next = std::find_if(line + 1, lines.end(), [](const auto& l) { return !detail::trim(l.text).empty(); });
    return is_point(content) && (next == lines.end() || is_point(next->text)) ? FileKind::landmarks_xy : FileKind::unknown;
  }
  return FileKind::unknown;
}

}  // namespace

const FileKindInfo& file_kind_info(FileKind kind) {
  for (const FileKindInfo& info : kinds)
    if (info.kind == kind) return info;
  return kinds.front();
}

std::span<const FileKindInfo> file_kinds() { return kinds; }

FileKind detect_file_kind(std::string_view text, std::string_view path) {
  const std::string extension = squeezed_lower(std::filesystem::path(path).extension().string());
  FileKind by_extension = FileKind::unknown;
  for (const KindRule& rule : extension_rules)
    if (extension == rule.text) by_extension = rule.kind;
  const FileKind content = by_content(text);
  // "x y" lines are the weakest signature (a FAP header cut to "2.1 25" has it too): an
  // extension that names another kind wins over it.
  if (content == FileKind::landmarks_xy && by_extension != FileKind::unknown) return by_extension;
  return content != FileKind::unknown ? content : by_extension;
}

FileKind detect_file_kind_of(const std::string& path) {
  if (path == "-") return detect_file_kind({}, path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError({path}, "cannot open the file");
  std::string head(64 * 1024, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  // A cut last line would look like another kind of line: keep whole lines only (binary files are
  // told by their first bytes).
  if (!in.eof() && by_content(head.substr(0, 16)) != FileKind::image && by_content(head.substr(0, 16)) != FileKind::video)
    if (const std::size_t end = head.rfind('\n'); end != std::string::npos) head.resize(end + 1);
  return detect_file_kind(head, path);
}

void require_family(FileKind kind, FileFamily wanted, const std::string& path) {
  const FileKindInfo& info = file_kind_info(kind);
  if (info.family == FileFamily::none || info.family == wanted) return;
  const auto named = std::find_if(family_names.begin(), family_names.end(),
                                  [&](const FamilyName& entry) { return entry.family == wanted; });
  const std::string_view wanted_name = named == family_names.end() ? family_names.front().name : named->name;
  throw ParseError({path}, fmt::format("this is {}, not {}: {} take it", info.description, wanted_name, info.commands));
}

}  // namespace fapkit
