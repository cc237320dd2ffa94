// Readers of the face formats met in practice; all complaints say file:line:column.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/file_kind_registry.hpp"
#include "faces/face_file_kinds.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/core/io.hpp"
#include "fapkit/faces/face.hpp"
#include "core/text_input.hpp"

namespace fapkit {
namespace {

namespace fs = std::filesystem;
using detail::TextLine;
using detail::Token;

constexpr int first_group = 2, last_group = 11;

std::string stem_of(const std::string& source) {
  return source.empty() ? std::string() : fs::path(source).stem().string();
}

Face empty_face(const std::string& source, std::string name) {
  Face face;
  face.source = source;
  face.name = name.empty() ? stem_of(source) : std::move(name);
  return face;
}

SourceLocation at(const std::string& source, const TextLine& line, int column = 0) {
  return {source, line.number, column};
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

bool starts_with_xml(std::string_view text) {
  std::string_view body = detail::trim(text);
  if (body.starts_with("\xEF\xBB\xBF")) body.remove_prefix(3);
  return body.starts_with('<');
}

double number_at(const std::string& source, const TextLine& line, const Token& token, const char* what) {
  if (auto value = detail::parse_double(token.text)) return *value;
  throw ParseError(at(source, line, token.column), fmt::format("{} \"{}\" is not a number", what, token.text));
}

// Places a point, refusing ids that are not feature points and points given twice.
void place(Face& face, const std::string& source, const TextLine& line, const Token& id, std::optional<Vec3> position,
           std::string vertex, std::vector<bool>& seen) {
  int index = feature_point_index(id.text);
  if (index < 0) throw ParseError(at(source, line, id.column), fmt::format("\"{}\" is not a feature point", id.text));
  if (seen[std::size_t(index)])
    throw ParseError(at(source, line, id.column), fmt::format("feature point {} is given twice", id.text));
  seen[std::size_t(index)] = true;
  face.points[std::size_t(index)] = position;
  face.vertices[std::size_t(index)] = std::move(vertex);
}

[[noreturn]] void refuse_xface(const SourceLocation& where) {
  throw ParseError(where,
                   "this is an Xface XML .fdp: it binds feature points to vertex indices of meshes kept in other "
                   "files and holds no coordinates, so no face can be read from it; give the face as the project's "
                   "XML or CSV, a Greta *_FDPs.txt or a visage text .fdp");
}

void read_xml_point(const detail::XmlInput& xml, pugi::xml_node node, Face& face, std::vector<bool>& seen) {
  std::string_view id = xml.text(node, "id");
  int index = feature_point_index(id);
  if (index < 0) xml.fail(node, fmt::format("\"{}\" is not a feature point", id));
  if (seen[std::size_t(index)]) xml.fail(node, fmt::format("feature point {} is given twice", id));
  seen[std::size_t(index)] = true;
  face.points[std::size_t(index)] = Vec3{xml.number(node, "x"), xml.number(node, "y"), xml.number(node, "z")};
  face.vertices[std::size_t(index)] = node.attribute("vertex").value();
}

FapuDistances read_xml_fapu(const detail::XmlInput& xml, pugi::xml_node node) {
  return {xml.number(node, "irisd0"), xml.number(node, "es0"), xml.number(node, "ens0"), xml.number(node, "mns0"),
          xml.number(node, "mw0")};
}

// --- Greta ---

// The "GROUP g n" lines between #START and END; returns the index of the line after END.
std::size_t read_greta_sizes(const std::vector<TextLine>& lines, const std::string& source, std::map<int, int>& sizes) {
  std::size_t i = 0;
  while (i < lines.size() && detail::trim(lines[i].text) != "#START") ++i;
  if (i == lines.size()) throw ParseError({source}, "no #START line: not a Greta *_FDPs.txt");
  for (++i; i < lines.size(); ++i) {
    const TextLine& line = lines[i];
    std::vector<Token> tokens = detail::tokenize(line.text);
    if (tokens.empty()) continue;
    if (tokens.size() == 1 && tokens[0].text == "END") return i + 1;
    if (tokens.size() != 3 || tokens[0].text != "GROUP")
      throw ParseError(at(source, line, tokens[0].column), "expected \"GROUP <group> <count>\" or END");
    auto group = detail::parse_int(tokens[1].text);
    if (!group || *group < first_group || *group > last_group)
      throw ParseError(at(source, line, tokens[1].column),
                       fmt::format("\"{}\" is not a feature-point group 2..11", tokens[1].text));
    auto count = detail::parse_int(tokens[2].text);
    int capacity = 0;
    while (feature_point_index(fmt::format("{}.{}", *group, capacity + 1)) >= 0) ++capacity;
    if (!count || *count < 0 || *count > capacity)
      throw ParseError(
          at(source, line, tokens[2].column),
          fmt::format("group {} has {} feature points; \"{}\" cannot be its count", *group, capacity, tokens[2].text));
    if (!sizes.emplace(*group, *count).second)
      throw ParseError(at(source, line, tokens[0].column), fmt::format("group {} is declared twice", *group));
  }
  throw ParseError({source}, "the group list after #START has no END line");
}

struct GretaPoint {
  Vec3 written;
  int vertex = 0;
  int vertex_column = 0;
};

GretaPoint read_greta_point(const TextLine& line, const std::string& source) {
  std::size_t hash = line.text.find('#');
  if (hash == std::string_view::npos)
    throw ParseError(at(source, line), "expected \"x y z #vertex\" (the #vertex is missing)");
  std::vector<Token> coordinates = detail::tokenize(line.text.substr(0, hash), " \t,");
  if (coordinates.size() != 3)
    throw ParseError(at(source, line, coordinates.empty() ? 1 : coordinates[0].column),
                     fmt::format("expected three coordinates before #vertex, found {}", coordinates.size()));
  GretaPoint point;
  point.written = {number_at(source, line, coordinates[0], "x"), number_at(source, line, coordinates[1], "y"),
                   number_at(source, line, coordinates[2], "z")};
  point.vertex_column = int(hash) + 2;
  std::string_view vertex = detail::trim(line.text.substr(hash + 1));
  auto number = detail::parse_int(vertex);
  if (!number || *number < -1)
    throw ParseError(at(source, line, point.vertex_column),
                     fmt::format("\"#{}\" is not a vertex index or #-1", vertex));
  point.vertex = *number;
  return point;
}

std::optional<Vec3> greta_position(const GretaPoint& point, const std::vector<Vec3>* mesh, const TextLine& line,
                                   const std::string& source) {
  constexpr int placeholder_vertex = 0, off_mesh = -1;
  if (point.vertex == placeholder_vertex) return std::nullopt;
  if (point.vertex != off_mesh && mesh) {
    if (std::size_t(point.vertex) >= mesh->size())
      throw ParseError(at(source, line, point.vertex_column),
                       fmt::format("vertex #{} is not in the mesh ({} vertices)", point.vertex, mesh->size()));
    return (*mesh)[std::size_t(point.vertex)];
  }
  if (point.written == Vec3{}) return std::nullopt;
  return point.written;
}

void warn_shared_vertices(const Face& face, const WarningSink& warn) {
  std::map<std::string, std::vector<std::string>> users;
  const auto& table = feature_point_table();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (face.points[i] && !face.vertices[i].empty()) users[face.vertices[i]].push_back(table[i].id);
  for (const auto& [vertex, ids] : users)
    if (ids.size() > 1)
      warn({"W-GRETA-SHARED-VERTEX",
            {face.source},
            fmt::format("feature points {} are all bound to mesh vertex #{}, so they coincide", fmt::join(ids, " "),
                        vertex)});
}

// Greta measures the eyes by the eyelid centres, so its heads may lack the pupils.
void place_missing_pupils(Face& face, const WarningSink& warn) {
  struct Eye {
    const char* pupil;
    const char* upper;
    const char* lower;
  };
  for (Eye eye : {Eye{"3.5", "3.1", "3.3"}, Eye{"3.6", "3.2", "3.4"}}) {
    if (face.at(eye.pupil) || !face.at(eye.upper) || !face.at(eye.lower)) continue;
    face.at(eye.pupil) = 0.5 * (*face.at(eye.upper) + *face.at(eye.lower));
    if (warn)
      warn({"W-GRETA-PUPIL",
            {face.source},
            fmt::format("pupil {} is not in the file: placed midway between the eyelid centres {} and {}", eye.pupil,
                        eye.upper, eye.lower)});
  }
}

// --- visage ---

constexpr double visage_undefined = -9999;

// "NUL n" / "NLL n" announce n lip-region vertex lines, which are no feature points.
std::size_t skip_lip_block(const std::vector<const TextLine*>& lines, std::size_t i, const std::string& source) {
  const TextLine& line = *lines[i];
  std::vector<Token> tokens = detail::tokenize(line.text);
  auto count = tokens.size() == 2 ? detail::parse_int(tokens[1].text) : std::nullopt;
  if (!count || *count < 0)
    throw ParseError(at(source, line, tokens[0].column), fmt::format("expected \"{} <count>\"", tokens[0].text));
  std::string_view item = tokens[0].text == "NUL" ? "UL" : "LL";
  for (int k = 0; k < *count; ++k) {
    if (i + 1 + std::size_t(k) >= lines.size())
      throw ParseError(at(source, line, tokens[1].column),
                       fmt::format("{} announces {} lines; the file ends first", tokens[0].text, *count));
    const TextLine& vertex = *lines[i + 1 + std::size_t(k)];
    std::vector<Token> words = detail::tokenize(vertex.text);
    if (words.empty() || words[0].text != item)
      throw ParseError(
          at(source, vertex, words.empty() ? 1 : words[0].column),
          fmt::format("expected line {} of {} {} here, starting with {}", k + 1, *count, tokens[0].text, item));
  }
  return i + std::size_t(*count);
}

}  // namespace

Face parse_face_xml(std::string_view text, const std::string& source) {
  detail::XmlInput xml(text, source);
  pugi::xml_node root = xml.root();
  if (std::string_view(root.name()) == "xfdp") refuse_xface(xml.where(root));
  if (std::string_view(root.name()) != "face") xml.fail(root, "the root element must be <face>");
  Face face = empty_face(source, root.attribute("name").value());
  std::vector<bool> seen(feature_point_count);
  for (pugi::xml_node node : root.children()) {
    if (node.type() != pugi::node_element) continue;
    std::string_view name = node.name();
    if (name == "point")
      read_xml_point(xml, node, face, seen);
    else if (name == "fapu" && !face.declared_fapu)
      face.declared_fapu = read_xml_fapu(xml, node);
    else if (name == "fapu")
      xml.fail(node, "<fapu> is given twice");
    else
      xml.fail(node, "unknown element: a <face> holds <point> elements and at most one <fapu>");
  }
  return face;
}

Face parse_face_csv(std::string_view text, const std::string& source) {
  std::vector<TextLine> lines = detail::split_lines(text);
  Face face = empty_face(source, {});
  std::vector<bool> seen(feature_point_count);
  bool header_seen = false;
  for (const auto& line : lines) {
    std::string_view content = detail::trim(line.text);
    if (content.empty() || content.starts_with('#')) continue;
    const std::vector<Token> fields = detail::split_fields(line.text);
    if (!header_seen) {
      std::vector<std::string> names;
      for (const auto& field : fields) names.push_back(lower(field.text));
      if (names != std::vector<std::string>{"fp", "x", "y", "z"})
        throw ParseError(at(source, line, 1), "expected the header \"fp,x,y,z\"");
      header_seen = true;
      continue;
    }
    if (fields.size() != 4)
      throw ParseError(at(source, line, 1), fmt::format("expected 4 fields (fp,x,y,z), found {}", fields.size()));
    Vec3 position{number_at(source, line, fields[1], "x"), number_at(source, line, fields[2], "y"),
                  number_at(source, line, fields[3], "z")};
    place(face, source, line, fields[0], position, {}, seen);
  }
  if (!header_seen) throw ParseError({source}, "empty: expected the header \"fp,x,y,z\"");
  return face;
}

Face parse_greta_fdps(std::string_view text, const std::string& source, const WarningSink& warn,
                      const std::vector<Vec3>* mesh) {
  std::vector<TextLine> lines = detail::split_lines(text);
  std::map<int, int> sizes;
  std::size_t i = read_greta_sizes(lines, source, sizes);
  std::string name = stem_of(source);
  if (name.ends_with("_FDPs")) name.resize(name.size() - 5);
  Face face = empty_face(source, name);
  std::vector<bool> groups_read(last_group + 1);
  for (; i < lines.size(); ++i) {
    const TextLine& header = lines[i];
    std::vector<Token> tokens = detail::tokenize(header.text);
    if (tokens.empty()) continue;
    auto group = tokens.size() == 2 && tokens[0].text == "#GROUP" ? detail::parse_int(tokens[1].text) : std::nullopt;
    if (!group) throw ParseError(at(source, header, tokens[0].column), "expected \"#GROUP <group>\"");
    auto declared = sizes.find(*group);
    if (declared == sizes.end())
      throw ParseError(at(source, header, tokens[1].column),
                       fmt::format("group {} is not in the list after #START", *group));
    if (groups_read[std::size_t(*group)])
      throw ParseError(at(source, header, tokens[0].column), fmt::format("group {} is given twice", *group));
    groups_read[std::size_t(*group)] = true;
    for (int k = 1; k <= declared->second; ++k) {
      if (++i >= lines.size() || detail::trim(lines[i].text).starts_with("#GROUP"))
        throw ParseError(at(source, i < lines.size() ? lines[i] : header),
                         fmt::format("group {} declares {} points; only {} given", *group, declared->second, k - 1));
      GretaPoint point = read_greta_point(lines[i], source);
      std::size_t index = std::size_t(feature_point_index(fmt::format("{}.{}", *group, k)));
      face.points[index] = greta_position(point, mesh, lines[i], source);
      if (face.points[index] && point.vertex > 0) face.vertices[index] = std::to_string(point.vertex);
    }
  }
  for (const auto& [group, size] : sizes)
    if (!groups_read[std::size_t(group)] && size > 0)
      throw ParseError({source}, fmt::format("group {} is declared with {} points but never given", group, size));
  if (warn) warn_shared_vertices(face, warn);
  place_missing_pupils(face, warn);
  return face;
}

std::vector<Vec3> parse_greta_vertices(std::string_view text, const std::string& source) {
  std::vector<Vec3> vertices;
  for (const auto& line : detail::split_lines(text)) {
    std::string_view content = detail::trim(line.text);
    if (!content.starts_with("coord ")) continue;
    std::vector<Token> tokens = detail::tokenize(line.text, " \t,()");
    auto index = tokens.size() == 5 ? detail::parse_int(tokens[1].text) : std::nullopt;
    if (!index) throw ParseError(at(source, line, tokens[0].column), "expected \"coord <index> (x, y, z)\"");
    if (std::size_t(*index) != vertices.size())
      throw ParseError(at(source, line, tokens[1].column),
                       fmt::format("vertex {} out of order: expected vertex {}", *index, vertices.size()));
    vertices.push_back({number_at(source, line, tokens[2], "x"), number_at(source, line, tokens[3], "y"),
                        number_at(source, line, tokens[4], "z")});
  }
  if (vertices.empty()) throw ParseError({source}, "no \"coord <index> (x, y, z)\" vertex lines");
  return vertices;
}

Face parse_visage_fdp(std::string_view text, const std::string& source, const WarningSink& warn) {
  std::vector<TextLine> all = detail::split_lines(text);
  std::vector<const TextLine*> lines;  // visage skips every line holding a '#'
  for (const auto& line : all)
    if (!detail::trim(line.text).empty() && line.text.find('#') == std::string_view::npos) lines.push_back(&line);
  if (lines.empty()) throw ParseError({source}, "empty: expected the version line \"1.0 <file name> ...\"");
  std::vector<Token> version = detail::tokenize(lines[0]->text);
  if (version[0].text != "1.0")
    throw ParseError(at(source, *lines[0], version[0].column),
                     fmt::format("expected the version line \"1.0 <file name> ...\", found \"{}\"", version[0].text));
  Face face = empty_face(source, {});
  std::vector<bool> seen(feature_point_count);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const TextLine& line = *lines[i];
    std::vector<Token> tokens = detail::tokenize(line.text);
    if (tokens[0].text == "NUL" || tokens[0].text == "NLL") {
      i = skip_lip_block(lines, i, source);
      continue;
    }
    if (tokens.size() != 5)
      throw ParseError(at(source, line, tokens[0].column),
                       fmt::format("expected \"g.n x y z mesh.vertex\", found {} fields", tokens.size()));
    std::string_view id = tokens[0].text;
    auto group = detail::parse_int(id.substr(0, id.find('.')));
    if (id.find('.') == std::string_view::npos || !group)
      throw ParseError(at(source, line, tokens[0].column), fmt::format("\"{}\" is not a feature point g.n", id));
    if (*group < first_group || *group > last_group) {
      if (warn)
        warn({"W-FDP-GROUP", at(source, line, tokens[0].column),
              fmt::format("point {} is in group {}, outside the MPEG-4 groups 2..11: skipped", id, *group)});
      continue;
    }
    Vec3 position{number_at(source, line, tokens[1], "x"), number_at(source, line, tokens[2], "y"),
                  number_at(source, line, tokens[3], "z")};
    bool undefined = position.x < visage_undefined && position.y < visage_undefined && position.z < visage_undefined;
    place(face, source, line, tokens[0], undefined ? std::nullopt : std::optional<Vec3>(position),
          undefined ? std::string() : std::string(tokens[4].text), seen);
  }
  return face;
}

namespace {
// Greta's player takes each point from the mesh beside the *_FDPs.txt: its *_vertices.vtx.
std::vector<Vec3> greta_mesh_beside(const std::string& path, const WarningSink& warn) {
  std::vector<Vec3> mesh;
  const std::string file = fs::path(path).filename().string();
  if (file.ends_with("_FDPs.txt")) {
    const fs::path vertices = fs::path(path).parent_path() / (file.substr(0, file.size() - 9) + "_vertices.vtx");
    std::error_code code;
    if (fs::is_regular_file(vertices, code)) mesh = parse_greta_vertices(read_file(vertices.string()), vertices.string());
  }
  if (mesh.empty() && warn)
    warn({"W-GRETA-NO-MESH",
          {path},
          "no *_vertices.vtx beside this file: the written coordinates are used, though Greta takes each point "
          "from its mesh vertex"});
  return mesh;
}
}  // namespace

namespace {

constexpr std::string_view xml_extensions[] = {".xml"};
constexpr std::string_view greta_extensions[] = {".txt"};
constexpr std::string_view visage_extensions[] = {".fdp"};
constexpr FileKind face_xml_kind{"face_xml", FileFamily::face, 0, "a face (XML)", xml_extensions};
constexpr FileKind face_greta_kind{"face_greta", FileFamily::face, 0, "a Greta face (*_FDPs.txt)", greta_extensions};
constexpr FileKind face_visage_kind{"face_visage", FileFamily::face, 0, "a visage face (text .fdp)", visage_extensions};
// Xface's .fdp is XML, told by its root: the extension names the visage text format.
constexpr FileKind face_xface_kind{"face_xface", FileFamily::face, 0, "an Xface face (XML .fdp, no coordinates)", {}};

}  // namespace

namespace detail {

constexpr std::string_view csv_extensions[] = {".csv"};
const FileKind face_csv_kind{"face_csv", FileFamily::face, 0, "a face (CSV)", csv_extensions};

extern "C" void fapkit_register_face_file_kinds(FileKindRegistry& registry) {
  registry.add(face_xml_kind, [](const FileHead& head) { return xml_root_is(head, "face"); });
  registry.add(face_csv_kind, [](const FileHead& head) { return first_line_starts_with(head, {"fp,"}); });
  // Greta's #START marks the point list wherever it stands.
  registry.add(face_greta_kind, [](const FileHead& head) {
    const bool marked =
        std::any_of(head.lines.begin(), head.lines.end(), [](const TextLine& l) { return detail::trim(l.text) == "#START"; });
    return marked ? Sniffed{Evidence::marker} : Sniffed{};
  });
  registry.add(face_visage_kind, [](const FileHead&) { return Sniffed{}; });
  registry.add(face_xface_kind, [](const FileHead& head) { return xml_root_is(head, "xfdp"); });
}

}  // namespace detail

Face load_face(const std::string& path, const WarningSink& warn) {
  if (path == default_face_path) return default_face();
  std::string text = read_file(path);
  const FileKind& kind = detect_file_kind(text, path);
  require_family(kind, FileFamily::face, path);
  if (&kind == &face_greta_kind) {
    const std::vector<Vec3> mesh = greta_mesh_beside(path, warn);
    return parse_greta_fdps(text, path, warn, mesh.empty() ? nullptr : &mesh);
  }
  if (&kind == &face_visage_kind) return parse_visage_fdp(text, path, warn);
  if (&kind == &detail::face_csv_kind) return parse_face_csv(text, path);
  // The XML reader names a wrong root element (and refuses Xface's); a damaged CSV gets the
  // CSV reader's line and column.
  if (starts_with_xml(text)) return parse_face_xml(text, path);
  if (file_kind_for_extension(path, FileFamily::face) == &detail::face_csv_kind) return parse_face_csv(text, path);
  throw ParseError({path},
                   "not a face file: expected the project's XML, CSV (fp,x,y,z), a Greta *_FDPs.txt or a "
                   "visage text .fdp");
}

}  // namespace fapkit
