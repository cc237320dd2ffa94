#pragma once
// A neutral face: the 3D positions of the 84 MPEG-4 feature points (some may be absent), in
// the MPEG-4 frame (+x the subject's left, +y up, +z forward), and its FAPU.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/core/error.hpp"
#include "fapkit/core/geometry.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/faces/spec.hpp"

namespace fapkit {

// The pupils anchor the paper's normalisation: FP 3.6 is the subject's right pupil (the image's
// left, p1), FP 3.5 the left one (p2).
inline constexpr std::string_view right_pupil_id = "3.6";
inline constexpr std::string_view left_pupil_id = "3.5";
// The path that names the built-in face wherever a face file is asked for.
inline constexpr std::string_view default_face_path = "default";

// The five FAPU distances of a neutral face (X0, in the face's own length unit).
struct FapuDistances {
  double irisd0 = 0, es0 = 0, ens0 = 0, mns0 = 0, mw0 = 0;

  // Length (or angle) of one FAP step: X0 / 1024, and 1e-5 rad for AU. Throws
  // InvalidArgument for Fapu::none.
  double unit(Fapu fapu) const;
  friend bool operator==(const FapuDistances&, const FapuDistances&) = default;
};

struct Face {
  std::string name;
  std::string source;  // the file it was read from, for messages; empty when built in memory
  // By dense index (feature_point_index()); empty = the point is absent.
  std::array<std::optional<Vec3>, feature_point_count> points;
  // The mesh vertex each point is bound to, as the file writes it ("0.9" and "0.90" are
  // different vertices); empty when the file gives none.
  std::array<std::string, feature_point_count> vertices;
  // FAPU distances the file declares, when it does.
  std::optional<FapuDistances> declared_fapu;

  // The point by id ("3.5"); throws InvalidArgument for an id that is no feature point.
  const std::optional<Vec3>& at(std::string_view id) const;
  std::optional<Vec3>& at(std::string_view id);
  int point_count() const;  // points present
};

// The FAPU distances by the standard's definitions: IRISD0 = 3.1.y - 3.3.y,
// ES0 = 3.5.x - 3.6.x, ENS0 = 3.5.y - 9.15.y, MNS0 = 9.15.y - 2.2.y, MW0 = 8.3.x - 8.4.x.
// Throws InvalidArgument naming the points that are missing.
FapuDistances measure_fapu(const Face& face);
// The distances a face animates with: those it declares, otherwise the measured ones.
FapuDistances fapu(const Face& face);

// What makes a face unusable: a pupil missing, a FAPU distance that is not positive or cannot
// be measured, left and right points swapped (with +x = the subject's left, each left point
// lies at larger x than its right twin).
struct FaceProblem {
  std::string message;
  std::vector<std::string> points;  // the feature points at fault
};
std::vector<FaceProblem> face_problems(const Face& face);
// Throws InvalidArgument (located at face.source) listing every problem.
void check_face(const Face& face);

// The paper's normalisation of this face: its frontal pupils 3.6 (p1) and 3.5 (p2). Throws
// InvalidArgument (located at face.source) when a pupil is missing.
PupilFrame pupil_frame(const Face& face);

// The face seen in a mirror: x -> -x, each point trading places with its left/right twin.
Face mirrored(const Face& face);

// The project's default face (specs/neutral_face.xml), parsed once.
const Face& default_face();

// --- Readers. All throw ParseError with file, line and column on malformed input. ---

// By extension and content: .xml (the project's format; an Xface .fdp in XML is refused),
// .csv, Greta *_FDPs.txt (with its *_vertices.vtx beside it when present), .fdp (visage
// text, or Xface XML, which is refused: it has no coordinates). default_face_path is default_face().
Face load_face(const std::string& path, const WarningSink& warn = {});

// <face name="..."><fapu .../>? <point id="2.1" x= y= z= [vertex=]/>...</face>
// (docs/face-format.md).
Face parse_face_xml(std::string_view text, const std::string& source = {});
// Header "fp,x,y,z", then one row per point.
Face parse_face_csv(std::string_view text, const std::string& source = {});
// Greta's *_FDPs.txt: group sizes between #START and END, then per group "#GROUP g" and one
// line "x y z #vertex" per point. Greta's player takes the position of a point from its
// mesh vertex and uses the written x y z only for "#-1" (not on the mesh); so does this
// reader when `mesh` is given (the vertices of *_vertices.vtx), otherwise it takes the
// written x y z. "0 0 0" written without a mesh, and vertex #0 (the heads' placeholder for
// points their mesh lacks) mean absent. Pupils the file lacks are placed midway between the
// eyelid centres (3.1/3.3, 3.2/3.4), as Greta itself measures the eyes, with a warning.
Face parse_greta_fdps(std::string_view text, const std::string& source = {}, const WarningSink& warn = {},
                      const std::vector<Vec3>* mesh = nullptr);
// The "coord i (x, y, z)" vertices of a Greta *_vertices.vtx mesh, by index.
std::vector<Vec3> parse_greta_vertices(std::string_view text, const std::string& source = {});
// visage text .fdp: a version line with "1.0", then "g.n x y z m.v" lines ("#" lines are
// comments; x, y, z all < -9999 = undefined; NUL/NLL lip-vertex blocks are skipped).
Face parse_visage_fdp(std::string_view text, const std::string& source = {}, const WarningSink& warn = {});

}  // namespace fapkit
