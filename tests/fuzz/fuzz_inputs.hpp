#pragma once
// What each fuzz target does with one input, shared by the libFuzzer targets and by
// tests/test_fuzz_regressions.cpp (which replays tests/data/fuzz/<target>/*).
//
// fapkit::Error is the expected answer to bad input and is swallowed here. Anything else is
// a finding: another exception escapes (libFuzzer reports it as a crash, doctest as a
// failure), and so does a broken promise of the API that an accepted input reveals
// (violated() throws std::logic_error).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/core/error.hpp"
#include "fapkit/expressions/animation_script.hpp"
#include "fapkit/expressions/au_intensities.hpp"
#include "fapkit/expressions/expression_discriminant.hpp"
#include "fapkit/expressions/labelled_pairs.hpp"
#include "fapkit/expressions/greta_lexicon.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/faces/regions.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/pictures/image.hpp"
#include "fapkit/tracking/video_reader.hpp"

namespace fapkit::fuzz {

[[noreturn]] inline void violated(const std::string& promise) { throw std::logic_error("fuzz finding: " + promise); }

// Runs one step that bad input may legitimately refuse; false when it did.
template <class Step>
bool accepted(Step&& step) {
  try {
    step();
    return true;
  } catch (const Error&) {
    return false;
  }
}

// "Each code once per stream" (fap_reader.hpp).
inline WarningSink unique_warning_codes(std::set<std::string>& seen) {
  return [&seen](const Warning& warning) {
    if (!seen.insert(warning.code).second) violated("warning " + warning.code + " given twice in one stream");
  };
}

// A frame that moves every point a FAP can move, to drive the conversions of what was parsed.
inline FapFrame every_fap_frame(double value) {
  FapFrame frame;
  for (int fap = 3; fap <= fap_count; ++fap) frame.set(fap, fap % 2 ? value : -value);
  return frame;
}

// A table that moves every region a little, for the FDT -> FAP direction.
inline Fdt gentle_fdt() {
  Fdt table;
  for (auto& map : table.regions) {
    map.a = {0.01, 0, -0.02, 1.02, 0.01, 0.005};
    map.b = {0, 0.01, 0.01, -0.01, 0.98, -0.004};
  }
  return table;
}

// Converts both ways on a parsed face and regions; refusals (a face lacking its pupils, ...)
// are fine, crashes and undefined behaviour are not.
inline void exercise_conversions(const Face& face, const RegionSet& regions) {
  accepted([&] {
    const FaceRig rig(face, regions);
    FapToFdtConverter converter(rig);
    converter.convert(every_fap_frame(120));
    converter.displacement(every_fap_frame(-40));
    FdtToFapConverter(rig).convert(gentle_fdt());
  });
}

inline const FapToFdtConverter& default_converter() {
  static const FapToFdtConverter converter(default_rig());
  return converter;
}

// --- one function per target ---

// The whole stream in memory, as written (no unmasked policy): unmasked FAPs read 0.
inline void fap_text(std::string_view input) {
  std::set<std::string> codes;
  ReadOptions options;
  options.warnings = unique_warning_codes(codes);
  FapStream stream;
  if (!accepted([&] { stream = read_fap_text(std::string(input), "fuzz.fap", options); })) return;
  for (const FapFrame& frame : stream.frames)
    for (int fap = 1; fap <= fap_count; ++fap)
      if (!frame.has(fap) && frame.value(fap) != 0) violated("an unmasked FAP has a value");
  const std::size_t converted = std::min<std::size_t>(stream.frames.size(), 4);
  for (std::size_t i = 0; i < converted; ++i) accepted([&] { default_converter().convert(stream.frames[i]); });
}

// Frame at a time over a stream, with unmasked FAPs resolved: every low-level FAP is set.
inline void fap_reader(std::string_view input) {
  std::istringstream in{std::string(input)};
  std::set<std::string> codes;
  ReadOptions options;
  options.warnings = unique_warning_codes(codes);
  options.unmasked = UnmaskedPolicy::hold;
  accepted([&] {
    FapReader reader(in, "fuzz.fap", options);
    FapFrame frame;
    long long count = 0;
    while (reader.next(frame)) {
      if (reader.frames_read() != ++count) violated("frames_read() does not count the frames");
      for (int fap = 3; fap <= fap_count; ++fap)
        if (!frame.has(fap)) violated("a low-level FAP stays unmasked under an unmasked policy");
      if (count <= 4) accepted([&] { default_converter().convert(frame); });
    }
  });
}

// A table that parses writes back in its own format and reads back the same.
inline void fdt(std::string_view input, FdtFormat format) {
  const std::string name = std::string("fuzz.") + std::string(to_string(format));
  Fdt table;
  if (!accepted([&] { table = parse_fdt(input, name, format); })) return;
  const std::string written = format_fdt(table, format);
  Fdt again;
  try {
    again = parse_fdt(written, name, format);
  } catch (const Error& error) {
    violated(std::string("a table read from ") + name + " does not read back once written: " + error.what());
  }
  if (!(again == table)) violated(std::string("a table read from ") + name + " reads back different once written");
  accepted([&] { animate_fdt(table, FdtToFapConverter(default_rig()), {}); });
}
inline void fdt_xml(std::string_view input) { fdt(input, FdtFormat::xml); }
inline void fdt_csv(std::string_view input) { fdt(input, FdtFormat::csv); }
inline void fdt_table(std::string_view input) { fdt(input, FdtFormat::table); }

inline void face_parsed(std::function<Face()> parse) {
  Face face;
  if (!accepted([&] { face = parse(); })) return;
  face_problems(face);
  exercise_conversions(face, default_regions());
}
inline void face_xml(std::string_view input) { face_parsed([&] { return parse_face_xml(input, "fuzz.xml"); }); }
inline void face_csv(std::string_view input) { face_parsed([&] { return parse_face_csv(input, "fuzz.csv"); }); }
inline void visage_fdp(std::string_view input) {
  face_parsed([&] { return parse_visage_fdp(input, "fuzz.fdp", [](const Warning&) {}); });
}
// Both ways Greta points are placed: from the written coordinates, and from a mesh.
inline void greta_fdps(std::string_view input) {
  static const std::vector<Vec3> mesh = [] {
    std::vector<Vec3> vertices;
    for (int i = 0; i < 400; ++i) vertices.push_back({0.01 * (i % 20) - 0.1, 0.01 * (i / 20) - 0.1, 0.001 * i});
    return vertices;
  }();
  const WarningSink ignore = [](const Warning&) {};
  face_parsed([&] { return parse_greta_fdps(input, "fuzz_FDPs.txt", ignore); });
  face_parsed([&] { return parse_greta_fdps(input, "fuzz_FDPs.txt", ignore, &mesh); });
}
inline void greta_vertices(std::string_view input) {
  std::vector<Vec3> vertices;
  if (!accepted([&] { vertices = parse_greta_vertices(input, "fuzz_vertices.vtx"); })) return;
  if (vertices.empty()) violated("a mesh with no vertices was accepted");
}

inline void regions(std::string_view input) {
  RegionSet set;
  if (!accepted([&] { set = parse_regions(input, "fuzz_regions.xml"); })) return;
  for (int point = 0; point < feature_point_count; ++point) {
    const int owner = set.owner(point);
    if (owner == -1) continue;
    const auto& owned = set.region(owner).owned;
    if (std::find(owned.begin(), owned.end(), point) == owned.end()) violated("owners[] names a region that does not own the point");
  }
  exercise_conversions(default_face(), set);
}

// A landmark layout: what the loader accepts has its landmarks, derived, pupil and rigid indices
// inside its largest point count, and a pupil rule for each eye.
inline void layout(std::string_view input) {
  LandmarkLayout parsed;
  if (!accepted([&] { parsed = parse_layout(input, "fuzz_layout.xml"); })) return;
  const std::size_t size = parsed.landmarks.size();
  const auto inside = [&](const std::vector<int>& indices) {
    return std::all_of(indices.begin(), indices.end(), [&](int i) { return i >= 0 && std::size_t(i) < size; });
  };
  for (const DerivedPoint& derived : parsed.derived)
    if (!inside(derived.from)) violated("a derived point's landmark outside the layout was accepted");
  for (const PupilRule& rule : parsed.pupils)
    if (!inside(rule.from)) violated("a pupil's landmark outside the layout was accepted");
  if (!inside(parsed.rigid) || parsed.rigid.size() == 1) violated("a rigid landmark outside the layout, or one alone, was accepted");
  for (const char* id : {"3.5", "3.6"})
    if (std::none_of(parsed.pupils.begin(), parsed.pupils.end(),
                     [&](const PupilRule& rule) { return rule.feature_point == feature_point_index(id); }))
      violated("a layout without a rule for one pupil was accepted");
}

// A landmark file read as one format, frame at a time: what the reader accepts has finite points,
// increasing frame numbers in feature-point sequences and a count the reader kept; a set that
// passes its layout's checks normalises its pupils onto (-1, 0) and (1, 0).
inline void landmarks(std::string_view input, LandmarkFormat format) {
  LandmarkReadOptions options;
  options.format = format;
  options.image_size = ImageSize{640, 480};
  options.warnings = [](const Warning&) {};
  std::istringstream in{std::string(input)};
  accepted([&] {
    LandmarkReader reader(in, "fuzz", options);
    LandmarkFrame frame;
    long long count = 0;
    std::optional<long long> previous;
    while (reader.next(frame)) {
      ++count;
      for (const auto& p : frame.points)
        if (p && !(std::isfinite(p->x) && std::isfinite(p->y))) violated("a landmark is not finite");
      if (format == LandmarkFormat::fp_sequence && previous && frame.number <= *previous)
        violated("feature-point sequence frames do not increase");
      previous = frame.number;
      if (count > 4) continue;
      accepted([&] {
        const LandmarkLayout layout = resolve_layout(std::nullopt, format, frame);
        check_landmarks(frame, layout);
        const auto pupils = landmark_pupils(frame, layout);
        const PupilFrame normalised = landmark_pupil_frame(frame, layout);
        if (norm(normalised.forward(pupils[0]) - Vec2{-1, 0}) > 1e-6 || norm(normalised.forward(pupils[1]) - Vec2{1, 0}) > 1e-6)
          violated("a checked set's pupils do not normalise onto (-1, 0) and (1, 0)");
      });
    }
    if (reader.frames_read() != count) violated("frames_read() does not count the sets");
  });
}
inline void landmarks_pts(std::string_view input) { landmarks(input, LandmarkFormat::pts); }
inline void landmarks_xy(std::string_view input) { landmarks(input, LandmarkFormat::xy); }
inline void landmarks_fp_csv(std::string_view input) { landmarks(input, LandmarkFormat::fp_csv); }
inline void landmarks_fp_sequence(std::string_view input) { landmarks(input, LandmarkFormat::fp_sequence); }
inline void landmarks_openface(std::string_view input) { landmarks(input, LandmarkFormat::openface); }
inline void landmarks_mediapipe_text(std::string_view input) { landmarks(input, LandmarkFormat::mediapipe_text); }
inline void landmarks_mediapipe_json(std::string_view input) { landmarks(input, LandmarkFormat::mediapipe_json); }

// An image that decodes has the promised layout, and reads back the same once written as PNG. The
// pixel cap is lower than the library's default so that each input stays fast.
inline void image(std::string_view input) {
  Image decoded;
  if (!accepted([&] { decoded = decode_image(input, "fuzz.img", {.max_pixels = std::size_t(1) << 22}); })) return;
  if (decoded.width < 1 || decoded.height < 1 || decoded.channels < 1 || decoded.channels > 4 ||
      decoded.pixels.size() != std::size_t(decoded.width) * std::size_t(decoded.height) * std::size_t(decoded.channels))
    violated("a decoded image's size, channels and bytes disagree");
  if (!(decode_image(encode_png(decoded), "again.png") == decoded)) violated("a decoded image reads back different as PNG");
}

// A video's container and stream as FFmpeg reads them from memory (truncated files, damaged
// data, any bytes under any name): a frame that decodes is grey with the promised size and
// bytes, its index counts from 0 and its time is finite. The pixel cap and the frame count keep
// each input fast.
inline void video(std::string_view input) {
  accepted([&] {
    VideoReader reader(input, "fuzz.mp4", {.max_pixels = std::size_t(1) << 20});
    VideoFrame frame;
    for (long long count = 0; count < 16 && reader.next(frame); ++count) {
      if (frame.image.channels != 1 || frame.image.width < 1 || frame.image.height < 1 ||
          frame.image.pixels.size() != std::size_t(frame.image.width) * std::size_t(frame.image.height))
        violated("a decoded video frame's size and bytes disagree");
      if (frame.index != count) violated("video frames are not numbered from 0");
      if (!std::isfinite(frame.time)) violated("a video frame's time is not finite");
    }
  });
}

// A script that parses has events with finite, non-negative times; its named events (paths are
// not followed: a fuzzer must not read files) animate with the built-in library, every frame
// setting the same FAPs with finite values.
inline void animation_script(std::string_view input) {
  AnimationScript script;
  if (!accepted([&] { script = parse_animation_script(input, "fuzz.txt"); })) return;
  if (script.events.empty()) violated("a script without events was accepted");
  for (const ScriptEvent& event : script.events)
    if (!(event.start >= 0) || !std::isfinite(event.end())) violated("an event starts before 0 or never ends");
  std::erase_if(script.events, [](const ScriptEvent& event) { return event.is_path; });
  if (script.events.empty()) return;
  static const FdtToFapConverter converter(default_rig());
  accepted([&] {
    ScriptAnimator animator(script, builtin_expression_library(), converter, 25);
    FapFrame frame;
    for (int i = 0; i < 4 && animator.next(frame); ++i)
      for (int fap : default_rig().representable_faps())
        if (!frame.has(fap) || !std::isfinite(frame.value(fap))) violated("an animated frame lacks a FAP or is not finite");
  });
}

// The same text as both lexicons of Greta; what parses chains into a frame of every FAP 3..68.
inline void greta_lexicon(std::string_view input) {
  const WarningSink ignore = [](const Warning&) {};
  AuLexicon units;
  accepted([&] { units = parse_au_lexicon(input, "aulibrary.xml", ignore); });
  FaceLexicon lexicon;
  if (!accepted([&] { lexicon = parse_face_lexicon(input, "facelibrary.xml", ignore); })) return;
  for (const LexiconExpression& expression : lexicon.expressions) {
    const ChainedExpression chained = chain_expression(expression, units);
    for (int fap = 3; fap <= fap_count; ++fap)
      if (!chained.frame.has(fap)) violated("a chained expression leaves a low-level FAP unset");
    if (chained.frame.has(1) || chained.frame.has(2)) violated("a chained expression sets FAP 1 or 2");
  }
}

// The readers that take a path, not text: the input goes to a scratch file of this process first.
inline std::string scratch_file(std::string_view input, std::string_view name) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("fapkit-fuzz-" + std::to_string(::getpid()) + "-" + std::string(name));
  std::ofstream(path, std::ios::binary).write(input.data(), std::streamsize(input.size()));
  return path.string();
}

// Action-unit CSVs (OpenFace's AU columns, py-feat, plain): every row read has intensities in
// 0..1 and frames that count up by one, and no more units than the library has tables.
inline void au_csv(std::string_view input) {
  const std::string path = scratch_file(input, "aus.csv");
  accepted([&] {
    AuIntensityReader reader(path, [](const Warning&) {});
    if (reader.units().size() > library_action_unit_count) violated("more action units than the library has tables");
    AuIntensityFrame frame;
    std::optional<long long> previous;
    for (int row = 0; row < 64 && reader.next(frame); ++row) {
      for (double value : frame.intensity)
        if (!(value >= 0 && value <= 1)) violated("an intensity outside 0..1 was accepted");
      if (previous && frame.number != *previous + 1) violated("frames that do not count up by one were accepted");
      previous = frame.number;
    }
  });
  std::filesystem::remove(path);
}

// The pairs CSV of expressions train and evaluate: every row has its four fields, none empty.
inline void labelled_pairs(std::string_view input) {
  const std::string path = scratch_file(input, "pairs.csv");
  accepted([&] {
    for (const LabelledPairFiles& row : read_labelled_pairs(path))
      if (row.subject.empty() || row.neutral.empty() || row.expressive.empty() || row.label.empty())
        violated("a pair with an empty field was accepted");
  });
  std::filesystem::remove(path);
}

// A trained model's discriminant.xml: what parses has one offset, count and coefficient row per
// label, two coefficients per weighted landmark, and reads back the same from its own text.
inline void discriminant_xml(std::string_view input) {
  ExpressionDiscriminant discriminant;
  if (!accepted([&] { discriminant = parse_discriminant_xml(input, "discriminant.xml"); })) return;
  const std::size_t labels = discriminant.labels.size();
  if (discriminant.offsets.size() != labels || discriminant.label_pairs.size() != labels ||
      discriminant.coefficients.size() != labels)
    violated("a discriminant's labels, offsets, counts and coefficients disagree in number");
  for (const std::vector<double>& row : discriminant.coefficients)
    if (row.size() != 2 * discriminant.landmarks.size()) violated("a coefficient row of the wrong length was accepted");
  ExpressionDiscriminant again;
  if (!accepted([&] { again = parse_discriminant_xml(format_discriminant_xml(discriminant), "again.xml"); }))
    violated("a parsed discriminant's own text does not parse");
  if (again.labels != discriminant.labels || again.landmarks != discriminant.landmarks ||
      again.coefficients.size() != discriminant.coefficients.size())
    violated("a discriminant read back from its text differs");
}

struct Target {
  std::string_view name;  // also the folder of its reproducers under tests/data/fuzz/
  void (*run)(std::string_view input);
};

inline constexpr Target targets[] = {
    {"fap_text", fap_text},     {"fap_reader", fap_reader},         {"fdt_xml", fdt_xml},
    {"fdt_csv", fdt_csv},       {"fdt_table", fdt_table},           {"face_xml", face_xml},
    {"face_csv", face_csv},     {"greta_fdps", greta_fdps},         {"greta_vertices", greta_vertices},
    {"visage_fdp", visage_fdp}, {"regions", regions},   {"layout", layout},
    {"landmarks_pts", landmarks_pts}, {"landmarks_xy", landmarks_xy},
    {"landmarks_fp_csv", landmarks_fp_csv}, {"landmarks_fp_sequence", landmarks_fp_sequence},
    {"landmarks_openface", landmarks_openface}, {"landmarks_mediapipe_text", landmarks_mediapipe_text},
    {"landmarks_mediapipe_json", landmarks_mediapipe_json},
    {"animation_script", animation_script}, {"greta_lexicon", greta_lexicon}, {"image", image},
    {"video", video}, {"au_csv", au_csv}, {"labelled_pairs", labelled_pairs},
    {"discriminant_xml", discriminant_xml},
};

inline const Target* find_target(std::string_view name) {
  for (const Target& target : targets)
    if (target.name == name) return &target;
  return nullptr;
}

}  // namespace fapkit::fuzz
