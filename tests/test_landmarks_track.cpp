// Tracks to FAP streams and tables: synthetic tracks onto faces of other proportions, head and eye
// rotations, the neutral choice, the frame rate, the real OpenFace sequence (strictly valid, both
// routes compared, jitter), and track2fdt's apex and plateau.
#include <cmath>

#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/landmarks/landmark_set.hpp"
#include "fapkit/landmarks/neutral_frame.hpp"
#include "fapkit/landmarks/track_to_fap.hpp"
#include "fapkit/landmarks/track_to_fdt.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_validate.hpp"
#include "landmark_track.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::vector<LandmarkFrame> frames_of(const std::string& text) { return parse_landmarks(text, "track.csv"); }

// The default face 1.3 times larger and elsewhere: the same face in the pupil frame.
Face larger_face() {
  Face face = default_face();
  face.name = "larger";
  for (auto& p : face.points)
    if (p) *p = 1.3 * *p + Vec3{40, -25, 7};
  return face;
}

// How far the frame's rounded FAPs, applied to the target face, leave each FAP's point from where
// the table puts it, along the FAP's own axis (normalised units; the worst over the FAPs set).
double worst_axis_gap(const FaceRig& rig, const FapFrame& faps, const Fdt& table) {
  FapFrame rounded = faps;
  FapValueLimiter().apply(rounded);
  const Face moved = apply_faps(rig, rounded).face;
  double worst = 0;
  for (int fap : rig.representable_faps()) {
    if (!faps.has(fap)) continue;
    for (const FapStep& step : rig.steps(fap)) {
      const Vec2 reached = rig.pupils().forward(frontal(*moved.points[std::size_t(step.point)])) - rig.neutral(step.point);
      const Vec2 wanted = point_motion(rig, table, step.point);
      // Points moved by two FAPs of one axis (none on the built-in face) would mix: one FAP per point and axis here.
      worst = std::max(worst, std::abs(dot(reached - wanted, step.normalised)) / norm(step.normalised));
    }
  }
  return worst;
}

double rms(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0 : std::sqrt(sum / double(values.size()));
}

}  // namespace

TEST_CASE("a synthetic track onto faces of other proportions: each its own FAPs, the same deformation") {
  SyntheticTrack track;
  track.table = &table_one();
  track.jitter = 0;
  const auto frames = frames_of(synthetic_track_csv(track, 3));
  REQUIRE(frames.size() == 121);
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const std::size_t apex = 75;  // 1.5 s lead + 0.5 s onset + half the hold
  const FaceRig plain(default_face()), larger(larger_face()), wide(wide_face());
  const TrackToFap onto_plain(frames[0], layout, plain, TrackRoute::transfer), onto_larger(frames[0], layout, larger, TrackRoute::transfer),
      onto_wide(frames[0], layout, wide, TrackRoute::transfer);
  const Fdt table = onto_plain.fitter().fit_table(frames[apex]);
  const FapFrame a = onto_plain.convert(frames[apex]), b = onto_larger.convert(frames[apex]), c = onto_wide.convert(frames[apex]);
  // The larger face is the same face in its pupil frame: the same FAP values.
  for (int fap : plain.representable_faps()) CHECK(b.value(fap) == doctest::Approx(a.value(fap)).epsilon(1e-9));
  // The wide face is the default face stretched per region (in its pupil frame: the mouth 1.1
  // times wider, everything 0.75 times as tall); the table, carried onto it through its
  // reference neutral, stretches with it. In FAP units, which stretch with the face too, the
  // lip corners then stretch as much (MW) ...
  CHECK(c.value(53) == doctest::Approx(a.value(53)).epsilon(1e-6));
  // ... while the nose tip's sideways bend, measured in the eye-nose height ENS, is 1 / 0.75 as large.
  CHECK(c.value(64) == doctest::Approx(a.value(64) / 0.75).epsilon(1e-6));
  // Each FAP moves its point where the carried table puts it, to the rounding of FAP values.
  CHECK(worst_axis_gap(plain, a, table) < 2e-3);
  CHECK(worst_axis_gap(wide, c, table) < 2e-3);
  // FAPs of points the 68 layout does not observe (the cheeks 5.1-5.4) are left out.
  CHECK(onto_plain.in_plane_faps().size() < plain.representable_faps().size());
  CHECK(!a.has(41));
  CHECK(a.has(53));
  // A smile: outer lip corners out and up.
  CHECK(a.value(53) > 50);
  CHECK(a.value(54) > 50);
  CHECK(a.value(59) > 100);
  CHECK(a.value(60) > 100);
}

TEST_CASE("head and eye rotations come through as FAPs 48-50 and 23-26") {
  SyntheticTrack track;
  track.table = &table_one();
  const auto rows = synthetic_rows(track);
  const auto frames = frames_of(synthetic_track_csv(track));
  const TrackToFap converter(frames[0], builtin_layout("ibug68"), default_rig(), TrackRoute::transfer);
  for (std::size_t i : {std::size_t(15), std::size_t(45), std::size_t(105)}) {  // yaw at its extremes
    const FapFrame faps = converter.convert(frames[i]);
    // The CSV has pose_R to 0.001 rad: 100 AU.
    CHECK(std::abs(faps.value(48) - rows[i].rotation.x * 1e5) <= 50);
    CHECK(std::abs(faps.value(49) + rows[i].rotation.y * 1e5) <= 50);
    CHECK(std::abs(faps.value(50) + rows[i].rotation.z * 1e5) <= 50);
    REQUIRE(faps.has(23));
    // Looking at the camera from a turned head: the eyes turn against the head's yaw.
    CHECK(faps.value(23) * faps.value(49) < 0);
  }
}

TEST_CASE("a frame without gaze holds the eyes where the last frame with gaze had them") {
  SyntheticTrack track;
  track.table = &table_one();
  auto rows = synthetic_rows(track);
  rows[3].gaze = {};  // OpenFace writes 0 0 0 where it has no gaze
  OpenFaceColumns columns;
  columns.every_block = false;
  std::string text = openface_header(columns);
  for (const OpenFaceRow& row : rows) text += openface_line(row, columns);
  TempDir dir;
  write_text(dir / "gaze.csv", text);
  const TrackFapSummary summary = track_to_fap((dir / "gaze.csv").string(), (dir / "gaze.fap").string(), default_rig(), {});
  CHECK(summary.eyes);
  const FapStream stream = read_fap_file((dir / "gaze.fap").string());
  for (int fap : {23, 24, 25, 26}) {
    REQUIRE(stream.frames[3].has(fap));
    CHECK(stream.frames[3].value(fap) == stream.frames[2].value(fap));
    CHECK(stream.frames[4].value(fap) != stream.frames[3].value(fap));
  }
}

TEST_CASE("the track's FAP frames are one pipeline: sets in memory give what track2fap writes of their file") {
  SyntheticTrack track;
  track.table = &table_one();
  TempDir dir;
  const std::string csv = (dir / "smile.csv").string();
  write_text(csv, synthetic_track_csv(track));
  TrackFapOptions options;
  options.source.neutral_frame = 0;
  const TrackFapSummary summary = track_to_fap(csv, (dir / "smile.fap").string(), default_rig(), options);
  const FapStream written = read_fap_file((dir / "smile.fap").string());

  const auto frames = frames_of(synthetic_track_csv(track));
  std::size_t next = 0;
  TrackFapSource source(
      [&](LandmarkFrame& frame) {
        if (next == frames.size()) return false;
        frame = frames[next++];
        return true;
      },
      frames[0], builtin_layout("ibug68"), default_rig(), TrackRoute::transfer);
  FapFrame frame;
  std::size_t count = 0;
  while (source.next(frame)) {
    REQUIRE(count < written.frames.size());
    CHECK(frame == written.frames[count]);
    ++count;
  }
  CHECK(count == written.frames.size());
  CHECK(source.summary().in_plane_faps == summary.in_plane_faps);
  // Observed FAPs only (not the cheek centres 5.1 / 5.2: FAPs 39, 40), the rotations, whole values.
  CHECK(!frame.has(39));
  CHECK(!frame.has(40));
  CHECK(frame.has(48));
  CHECK(frame.has(23));
  for (int fap = 3; fap <= fap_count; ++fap)
    if (frame.has(fap)) CHECK(frame.value(fap) == std::round(frame.value(fap)));
}

TEST_CASE("the neutral is the rest the track opens with, however short, the rate comes from timestamps") {
  SyntheticTrack track;
  track.table = &table_one();
  track.lead = 0.2;
  const auto frames = frames_of(synthetic_track_csv(track));
  const TrackRate rate = track_rate(frames);
  CHECK(rate.from_timestamps);
  CHECK(rate.fps == doctest::Approx(30).epsilon(1e-3));
  // The first 2 s hold 0.2 s of rest (6 frames), the onset and most of the hold: the smile
  // holds their median shape (the frame nearest it smiles), but the rest they open with is found.
  const auto first = std::span(frames).first(frames_in(neutral_search_seconds, rate.fps, frames.size()));
  CHECK(first.size() == 60);
  const NeutralChoice choice = choose_neutral(first, builtin_layout("ibug68"));
  CHECK(choice.index < 6);
  // The rest runs into the onset's first frames (within a quarter of the way to the smile), not
  // past it (15 frames).
  CHECK(choice.resting >= 6);
  CHECK(choice.resting <= 6 + 15);
  // With a second of rest the neutral is found in it.
  track.lead = 1.2;
  const auto resting = frames_of(synthetic_track_csv(track));
  const NeutralChoice rest = choose_neutral(std::span(resting).first(60), builtin_layout("ibug68"));
  CHECK(rest.index < 36);
  CHECK(rest.resting >= 36);
  CHECK(rest.resting <= 36 + 15);
  // A first frame tracked badly (here: a frame of the hold in its place) opens no rest: the
  // neutral is the one of the first three nearest their median, a frame at rest.
  std::vector<LandmarkFrame> glitch(resting.begin(), resting.begin() + 60);
  glitch.front().points = resting[60].points;
  const NeutralChoice after_glitch = choose_neutral(glitch, builtin_layout("ibug68"));
  CHECK(after_glitch.resting == 3);
  CHECK((after_glitch.index == 1 || after_glitch.index == 2));
  // A track at rest throughout is all rest, and its neutral the frame nearest the median of all.
  track.lead = 5;
  const auto still = frames_of(synthetic_track_csv(track));
  CHECK(choose_neutral(std::span(still).first(60), builtin_layout("ibug68")).resting == 60);
  TrackRate none = track_rate(std::span(resting).first(1));
  CHECK(!none.from_timestamps);
  CHECK(none.fps == default_track_fps);
}

TEST_CASE("track2fdt: the apex and the plateau of a smile track give Table I's deformation") {
  SyntheticTrack track;
  track.table = &table_one();
  track.jitter = 0;
  TempDir dir;
  write_text(dir / "smile.csv", synthetic_track_csv(track, 3));
  TrackFdtOptions options;
  const TrackFdt apex = track_to_fdt((dir / "smile.csv").string(), options);
  options.choice = FrameChoice::plateau;
  const TrackFdt plateau = track_to_fdt((dir / "smile.csv").string(), options);
  CHECK(apex.track.frames == 121);
  CHECK(apex.track.neutral.index < 45);  // in the rest before the onset
  CHECK(apex.chosen.index >= 60);
  CHECK(apex.chosen.index <= 90);  // anywhere in the hold
  CHECK(!apex.chosen.plateau);
  REQUIRE(plateau.chosen.plateau);
  CHECK(plateau.chosen.plateau->first < plateau.chosen.index);
  CHECK(plateau.chosen.plateau->last > plateau.chosen.index);
  CHECK(!plateau.chosen.plateau->cut);
  // Estimated (corner) pupils: within a few hundredths of Table I on the lips (the cheeks, jaw-line
  // landmarks, are lines: they keep only the motion along them, which test_landmarks_fit checks).
  const LandmarkFdtFitter fitter(frames_of(synthetic_track_csv(track, 3))[0], builtin_layout("ibug68"));
  for (const TrackFdt* result : {&apex, &plateau})
    for (int region : {12, 13}) {
      double worst = 0;
      for (std::size_t i = 0; i < 68; ++i)
        if (builtin_layout("ibug68").landmarks[i].region == region) {
          const Vec2 p = *fitter.neutral()[i];
          worst = std::max(worst, norm(result->fdt.table.region(region).apply(p) - table_one().region(region).apply(p)));
        }
      CHECK(worst < 0.06);
    }
}

TEST_CASE("track2fdt chooses as fap2fdt does: set N by index, the first largest displacement, a plateau cut at its window") {
  SyntheticTrack track;
  track.table = &table_one();
  TempDir dir;
  const std::string csv = (dir / "smile.csv").string();
  write_text(csv, synthetic_track_csv(track, 3));
  const auto frames = frames_of(synthetic_track_csv(track, 3));
  TrackFdtOptions options;
  options.choice = FrameChoice::index;
  options.index = 30;
  const TrackFdt at = track_to_fdt(csv, options);
  CHECK(at.chosen.index == 30);
  CHECK(at.chosen.frame.number == frames[30].number);
  const LandmarkFdtFitter fitter(at.track.neutral.frame, builtin_layout("ibug68"));
  CHECK(at.fdt.table == fitter.fit(frames[30]).table);
  options.index = frames.size();
  CHECK_THROWS_WITH_AS(track_to_fdt(csv, options), doctest::Contains("is past the last frame"), InvalidArgument);

  options.choice = FrameChoice::apex;
  std::size_t largest = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (fitter.displacement(frames[i]) > fitter.displacement(frames[largest])) largest = i;
  CHECK(track_to_fdt(csv, options).chosen.index == largest);

  options.choice = FrameChoice::plateau;
  options.plateau.half_window = 5;  // the hold is 30 frames: the run reaches the window
  const TrackFdt cut = track_to_fdt(csv, options);
  REQUIRE(cut.chosen.plateau);
  CHECK(cut.chosen.plateau->cut);
  CHECK(cut.chosen.plateau->first + 5 == cut.chosen.index);
  CHECK(cut.chosen.plateau->last == cut.chosen.index + 5);
  CHECK(cut.chosen.frame.number == frames[cut.chosen.index].number);  // the median set is numbered as the apex
}

TEST_CASE("the real OpenFace sequence: a strictly valid stream, both routes, jitter") {
  FAPKIT_REQUIRE_CORPUS();
  const std::string csv = (corpus_dir() / "landmarks/py-feat/feat/tests/data/OpenFace_Test.csv").string();
  TempDir dir;
  TrackFapOptions options;
  const TrackFapSummary transfer = track_to_fap(csv, (dir / "transfer.fap").string(), default_rig(), options);
  options.route = TrackRoute::direct;
  const TrackFapSummary direct = track_to_fap(csv, (dir / "direct.fap").string(), default_rig(), options);
  for (const char* name : {"transfer.fap", "direct.fap"}) {
    const ValidationReport report = validate_fap_file((dir / name).string());
    INFO(summary_line(report, true));
    CHECK(report.valid(true));
    CHECK(report.frames == 100 - transfer.track.skipped);
  }
  CHECK(transfer.track.frames == 100);
  CHECK(transfer.track.skipped == 0);
  CHECK(transfer.head);
  CHECK(transfer.eyes);
  CHECK(!transfer.track.rate.from_timestamps);  // 1000 fps timestamps are refused
  const FapStream a = read_fap_file((dir / "transfer.fap").string()), b = read_fap_file((dir / "direct.fap").string());
  for (const FapFrame& frame : a.frames)
    for (int fap : {48, 49, 50}) CHECK(frame.has(fap));
  // The FAPs both routes set: their RMS difference, and each route's frame-to-frame jitter over
  // the first second (the face is nearly still).
  std::vector<int> common;
  for (int fap : transfer.in_plane_faps)
    if (std::count(direct.in_plane_faps.begin(), direct.in_plane_faps.end(), fap)) common.push_back(fap);
  CHECK(common.size() >= 20);
  std::vector<double> differences, jitter_a, jitter_b, values;
  for (std::size_t i = 0; i < a.frames.size(); ++i)
    for (int fap : common) {
      differences.push_back(a.frames[i].value(fap) - b.frames[i].value(fap));
      values.push_back(b.frames[i].value(fap));
      if (i > 0 && i < 30) {
        jitter_a.push_back(a.frames[i].value(fap) - a.frames[i - 1].value(fap));
        jitter_b.push_back(b.frames[i].value(fap) - b.frames[i - 1].value(fap));
      }
    }
  MESSAGE("OpenFace_Test.csv, " << common.size() << " FAPs both routes set, 100 frames: RMS difference transfer vs direct "
                                << rms(differences) << " FAP units (RMS of the direct values " << rms(values)
                                << "); frame-to-frame jitter over the first second: transfer " << rms(jitter_a)
                                << ", direct " << rms(jitter_b));
  CHECK(rms(differences) < rms(values));
}
