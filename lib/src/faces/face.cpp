#include "fapkit/faces/face.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "faces/embedded_specs.hpp"

namespace fapkit {
namespace {

// One FAPU distance as the standard defines it: from.coordinate - to.coordinate.
struct FapuDefinition {
  const char* name;
  const char* from;
  const char* to;
  double Vec3::*coordinate;
  double FapuDistances::*distance;
};
constexpr FapuDefinition fapu_definitions[] = {
    {"IRISD0", "3.1", "3.3", &Vec3::y, &FapuDistances::irisd0}, {"ES0", "3.5", "3.6", &Vec3::x, &FapuDistances::es0},
    {"ENS0", "3.5", "9.15", &Vec3::y, &FapuDistances::ens0},    {"MNS0", "9.15", "2.2", &Vec3::y, &FapuDistances::mns0},
    {"MW0", "8.3", "8.4", &Vec3::x, &FapuDistances::mw0},
};

std::vector<std::string> missing_of(const Face& face, const FapuDefinition& definition) {
  std::vector<std::string> missing;
  for (const char* id : {definition.from, definition.to})
    if (!face.at(id)) missing.emplace_back(id);
  return missing;
}

double measure(const Face& face, const FapuDefinition& definition) {
  return (*face.at(definition.from)).*definition.coordinate - (*face.at(definition.to)).*definition.coordinate;
}

int checked_index(std::string_view id) {
  int index = feature_point_index(id);
  if (index < 0) throw InvalidArgument({}, fmt::format("\"{}\" is not a feature point", id));
  return index;
}

void add_pupil_problems(const Face& face, std::vector<FaceProblem>& problems) {
  std::vector<std::string> missing;
  for (std::string_view pupil : {left_pupil_id, right_pupil_id})
    if (!face.at(pupil)) missing.emplace_back(pupil);
  if (!missing.empty())
    problems.push_back({fmt::format("pupil {} missing: the pupils anchor the normalisation and ES0, ENS0",
                                    fmt::join(missing, " and ")),
                        missing});
}

void add_fapu_problems(const Face& face, std::vector<FaceProblem>& problems) {
  for (const auto& definition : fapu_definitions) {
    if (face.declared_fapu) {
      double value = (*face.declared_fapu).*definition.distance;
      if (!(value > 0))
        problems.push_back({fmt::format("declared {} = {:g} is not positive", definition.name, value), {}});
      continue;
    }
    std::vector<std::string> missing = missing_of(face, definition);
    if (!missing.empty()) {
      problems.push_back(
          {fmt::format("{} cannot be measured: {} missing", definition.name, fmt::join(missing, " and ")), missing});
      continue;
    }
    double value = measure(face, definition);
    if (!(value > 0))
      problems.push_back({fmt::format("{} = {}.{} - {}.{} = {:g} is not positive", definition.name, definition.from,
                                      definition.coordinate == &Vec3::x ? 'x' : 'y', definition.to,
                                      definition.coordinate == &Vec3::x ? 'x' : 'y', value),
                          {definition.from, definition.to}});
  }
}

// With +x = the subject's left, a left point lies at larger x than its right twin.
void add_side_problems(const Face& face, std::vector<FaceProblem>& problems) {
  std::vector<std::string> pairs, points;
  for (const auto& info : feature_point_table()) {
    if (info.side != Side::left || info.mirror.empty()) continue;
    const auto& left = face.at(info.id);
    const auto& right = face.at(info.mirror);
    if (left && right && left->x < right->x) {
      pairs.push_back(fmt::format("{}/{}", info.id, info.mirror));
      points.push_back(info.id);
      points.push_back(info.mirror);
    }
  }
  if (!pairs.empty())
    problems.push_back({fmt::format("left and right look swapped in {} pair{} (left/right): {}: each left point must "
                                    "lie at larger x than its right twin (+x is the subject's left)",
                                    pairs.size(), pairs.size() == 1 ? "" : "s", fmt::join(pairs, " ")),
                        points});
}

}  // namespace

double FapuDistances::unit(Fapu fapu) const {
  switch (fapu) {
    case Fapu::IRISD:
      return irisd0 / 1024;
    case Fapu::ES:
      return es0 / 1024;
    case Fapu::ENS:
      return ens0 / 1024;
    case Fapu::MNS:
      return mns0 / 1024;
    case Fapu::MW:
      return mw0 / 1024;
    case Fapu::AU:
      return 1e-5;
    case Fapu::none:
      break;
  }
  throw InvalidArgument({}, "a high-level FAP has no FAPU");
}

const std::optional<Vec3>& Face::at(std::string_view id) const { return points[std::size_t(checked_index(id))]; }
std::optional<Vec3>& Face::at(std::string_view id) { return points[std::size_t(checked_index(id))]; }

int Face::point_count() const {
  int count = 0;
  for (const auto& point : points) count += point.has_value();
  return count;
}

FapuDistances measure_fapu(const Face& face) {
  FapuDistances distances;
  std::vector<std::string> missing;
  for (const auto& definition : fapu_definitions) {
    std::vector<std::string> lacking = missing_of(face, definition);
    if (lacking.empty())
      distances.*definition.distance = measure(face, definition);
    else
      missing.insert(missing.end(), lacking.begin(), lacking.end());
  }
  if (!missing.empty()) {
    std::sort(missing.begin(), missing.end());
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
    throw InvalidArgument({face.source}, fmt::format("face \"{}\": the FAPU cannot be measured: {} missing", face.name,
                                                     fmt::join(missing, " ")));
  }
  return distances;
}

FapuDistances fapu(const Face& face) { return face.declared_fapu ? *face.declared_fapu : measure_fapu(face); }

std::vector<FaceProblem> face_problems(const Face& face) {
  std::vector<FaceProblem> problems;
  add_pupil_problems(face, problems);
  add_fapu_problems(face, problems);
  add_side_problems(face, problems);
  return problems;
}

void check_face(const Face& face) {
  std::vector<FaceProblem> problems = face_problems(face);
  if (problems.empty()) return;
  std::vector<std::string> messages;
  for (const auto& problem : problems) messages.push_back(problem.message);
  throw InvalidArgument({face.source},
                        fmt::format("face \"{}\" is not usable: {}", face.name, fmt::join(messages, "; ")));
}

PupilFrame pupil_frame(const Face& face) {
  const auto& right = face.at(right_pupil_id);
  const auto& left = face.at(left_pupil_id);
  if (!right || !left) {
    throw InvalidArgument({face.source}, fmt::format("the face '{}' lacks a pupil ({} and {} are needed)", face.name,
                                                     left_pupil_id, right_pupil_id));
  }
  return PupilFrame(frontal(*right), frontal(*left));
}

Face mirrored(const Face& face) {
  Face mirror = face;
  mirror.name = face.name + " (mirrored)";
  const auto& table = feature_point_table();
  for (std::size_t i = 0; i < table.size(); ++i) {
    std::size_t twin = table[i].mirror.empty() ? i : std::size_t(feature_point_index(table[i].mirror));
    const auto& point = face.points[i];
    mirror.points[twin] = point ? std::optional<Vec3>(Vec3{-point->x, point->y, point->z}) : std::nullopt;
    mirror.vertices[twin] = face.vertices[i];
  }
  return mirror;
}

const Face& default_face() {
  static const Face face = [] {
    return parse_face_xml(detail::required_embedded_spec("neutral_face.xml"), "specs/neutral_face.xml");
  }();
  return face;
}

}  // namespace fapkit
