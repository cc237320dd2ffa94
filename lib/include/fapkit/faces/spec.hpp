#pragma once
// The MPEG-4 tables (specs/faps.xml, specs/feature_points.xml), embedded in the library.
#include <string>
#include <string_view>
#include <vector>

namespace fapkit {

inline constexpr int fap_count = 68;            // FAP 1 (viseme) .. FAP 68 (pull_r_ear)
inline constexpr int feature_point_count = 84;  // groups 2..11

// Facial Animation Parameter Units. AU is 1e-5 rad; the others are X0 / 1024 of a face.
enum class Fapu { none, IRISD, ES, ENS, MNS, MW, AU };
enum class Side { center, left, right };  // the subject's own left and right
enum class Axis { none, x, y, z };
// What a FAP does to its feature point(s).
enum class Motion { high_level, translation, rotation, dilation };

struct FapInfo {
  int number = 0;
  std::string name;
  std::string description;
  Fapu unit = Fapu::none;
  bool bidirectional = true;  // false: only values >= 0 (FAPs 1-2 too: their fields are >= 0)
  Motion motion = Motion::translation;
  Axis axis = Axis::none;  // translation axis, or rotation axis
  int sign = 0;            // +1 / -1: positive FAP values move along +axis / -axis; 0: no axis
  std::string direction;   // the standard's words: "down", "left", "forward", ...; FAPs 1-2: "na"
  int group = 0;           // FAP group 1..10
  std::vector<std::string> feature_points;  // the points it moves ("2.1"); empty for high-level
  int quant_step = 1;
  int range = 0;           // default I-frame range, quantised (visage decoder); 0 for FAPs 1-2
  Side side = Side::center;
  int mirror = 0;          // FAP number of the left/right twin, 0 when none

  // A translation within the frontal plane (axis x or y): what the 2D model sees.
  bool in_plane() const { return motion == Motion::translation && (axis == Axis::x || axis == Axis::y); }
};

struct FeaturePointInfo {
  std::string id;  // "group.index", e.g. "8.3"
  int group = 0;
  int index = 0;
  std::string description;
  Side side = Side::center;
  std::vector<int> faps;  // FAP numbers that move it
  std::string mirror;     // id of the left/right twin; empty on the midline
};

// All 68 FAPs; entry i is FAP i + 1.
const std::vector<FapInfo>& fap_table();
// FAP by number (1..68); throws InvalidArgument otherwise.
const FapInfo& fap_info(int number);
// FAP by name (case-insensitive); nullptr when unknown.
const FapInfo* find_fap(std::string_view name);

// All 84 feature points, by group then index; the position in this vector is the point's
// dense index used throughout the library.
const std::vector<FeaturePointInfo>& feature_point_table();
// Dense index 0..83 of a feature point id, -1 when there is no such point. "9.1" and
// "9.10" are different points; "09.1" or "9.01" are not ids.
int feature_point_index(std::string_view id);
const FeaturePointInfo* find_feature_point(std::string_view id);

std::string_view to_string(Fapu unit);      // "IRISD", "ES", ... "AU"; "na" for none
std::string_view to_string(Side side);      // "left", "right", "center"
std::string_view to_string(Axis axis);      // "x", "y", "z"; "none"
std::string_view to_string(Motion motion);  // "high_level", "translation", "rotation", "dilation"

// The two tables parsed from the texts of faps.xml and feature_points.xml and checked
// against each other (numbering, sides, mirrors, which FAP moves which point). Throws Error
// naming the file and element of the first inconsistency. The functions above use the
// copies embedded in the library; this is for checking an edited copy.
struct SpecTables {
  std::vector<FapInfo> faps;
  std::vector<FeaturePointInfo> feature_points;
};
SpecTables parse_spec_tables(std::string_view faps_xml, std::string_view feature_points_xml);

}  // namespace fapkit
