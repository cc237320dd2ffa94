#include "fapkit/operations/render_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <functional>

#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/core/file_kind.hpp"
#include "fapkit/faces/face_label.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/landmark_input.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/pictures/render.hpp"
#include "fapkit/pictures/render_landmarks.hpp"
#include "fapkit/streams/fap_reader.hpp"

namespace fapkit {
namespace {

// The face and regions, prepared when the input first needs them, and the legend's name of it.
struct PreparedFace {
  std::function<const FaceRig&()> rig;
  std::function<RegionSet()> regions;
  std::function<std::string(const Face&)> label;
};

std::string render(const std::string& input, const RenderRequest& request, const PreparedFace& prepared,
                   const WarningSink& warnings) {
  const FileKind& kind = input == default_face_path ? file_kind_named("face_xml") : detect_file_kind_of(input);
  const FileFamily family = kind.family;
  if (request.field && family != FileFamily::fdt)
    throw InvalidRequest({}, fmt::format("--field draws an FDT; {} is {}", input, kind.description));
  Legend legend{std::filesystem::path(input).filename().string(), {}, {}, {}};
  if (family == FileFamily::landmarks) {
    if (request.choice != FrameChoice::index)
      throw InvalidRequest({}, fmt::format("--{} is for FAP streams; a landmark track's set is chosen with --frame N",
                                           request.choice == FrameChoice::apex ? "apex" : "plateau"));
    const RegionSet regions = prepared.regions();
    const LandmarkFileSet set = read_landmark_set(input, request.landmarks.input(regions, warnings), request.frame.value_or(0));
    if (set.frames > 1 || request.frame)
      legend.frame = fmt::format("set {} (frame {}, line {})", set.index, set.frame.number, set.frame.where.line);
    legend.face = fmt::format("layout {} ({} points)", set.layout.name, set.frame.count());
    return render_landmarks_svg(set.frame, set.layout, legend, {request.labels}, regions);
  }
  Scene scene;
  if (family == FileFamily::stream || family == FileFamily::fdt) {
    const FaceRig& rig = prepared.rig();
    legend.face = prepared.label(rig.face());
    if (family == FileFamily::fdt) {
      const Fdt table = read_fdt(input);
      legend.expression = table.expression;
      scene = request.field ? fdt_field_scene(rig, table) : fdt_scene(rig, table);
    } else {
      FapReader reader(input, {warnings, default_unmasked_policy});
      const ChosenFrame chosen = choose_frame(reader, FapToFdtConverter(rig), request.choice, request.frame.value_or(0));
      legend.frame = fmt::format("{} of {} (number {}){}", chosen.index, chosen.stream_frames, chosen.frame.number,
                                 chosen.plateau ? fmt::format(", plateau median of frames {}..{}", chosen.plateau->first,
                                                              chosen.plateau->last)
                                 : request.choice == FrameChoice::apex ? std::string(", apex")
                                                                       : std::string());
      legend.expression = reader.header().name;
      scene = frame_scene(rig, chosen.frame);
    }
  } else {
    // Not checked: a picture is how one finds what is wrong with a face. A file of another
    // kind is refused by the face reader, which names what it is.
    const Face face = load_face(input, warnings);
    legend.face = face_label(face.name, input);
    scene = face_scene(face);
  }
  return render_svg(scene, legend, {request.labels}, prepared.regions());
}

}  // namespace

std::string render_file_svg(const std::string& input, const RenderRequest& request, const WarningSink& warnings) {
  std::optional<FaceRig> rig;
  const auto regions = [&] { return request.regions ? load_regions(*request.regions) : default_regions(); };
  const PreparedFace prepared{[&]() -> const FaceRig& {
                                if (!rig) {
                                  Face face = load_face(request.face, warnings);
                                  check_face(face);
                                  rig.emplace(std::move(face), regions());
                                }
                                return *rig;
                              },
                              regions, [&](const Face& face) { return face_label(face.name, request.face); }};
  return render(input, request, prepared, warnings);
}

std::string render_file_svg(const std::string& input, const RenderRequest& request, const FaceRig& rig,
                            const std::string& face_label, const WarningSink& warnings) {
  const PreparedFace prepared{[&]() -> const FaceRig& { return rig; }, [&] { return rig.regions(); },
                              [&](const Face& face) { return face_label.empty() ? face.name : face_label; }};
  return render(input, request, prepared, warnings);
}

}  // namespace fapkit
