// FAP <-> FDT conversion: the checks of the issue (a smile comes out of Table I, Xface
// emotions survive FAP -> FDT -> FAP, mirror, transfer, intensity) and the rules behind them.
#include <algorithm>
#include <cmath>

#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "support.hpp"

#include <fmt/format.h>

using namespace fapkit;

namespace {

Fdt smile() { return read_fdt((test::source_dir() / "samples" / "smile.fdt").string()); }

FapFrame fdt_to_faps(const Fdt& table, const FaceRig& rig = default_rig()) { return FdtToFapConverter(rig).convert(table); }

RoundTrip round_trip(const FapFrame& frame, const FapToFdtConverter& to_fdt) {
  return fapkit::round_trip(frame, to_fdt, FdtToFapConverter(to_fdt.rig()));
}

// A frame with every representable FAP of the default face set to a spread of values.
// The paper's plain least squares: the algebra of the round trip, without the fold bound.
ConvertOptions exact_fits() {
  ConvertOptions options;
  options.fit = options.fit.exact();
  return options;
}

FapFrame busy_frame() {
  FapFrame frame;
  int k = 0;
  for (int fap : default_rig().representable_faps()) frame.set(fap, ((k++ * 37) % 200) - 60);
  return frame;
}

double mean_corner_motion(const FapFrame& apex) {
  return (apex.value(53) + apex.value(54) + apex.value(59) + apex.value(60)) / 4;
}

}  // namespace

TEST_CASE("Table I on the default face is a smile") {
  FapFrame apex = fdt_to_faps(smile());
  for (int fap : {53, 54, 59, 60, 6, 7, 12, 13}) {
    CAPTURE(fap);
    REQUIRE(apex.has(fap));
    CHECK(apex.value(fap) > 0);
  }
  double limit = mean_corner_motion(apex) / 10;
  for (int fap = 31; fap <= 38; ++fap) {
    CAPTURE(fap);
    CHECK(std::abs(apex.value(fap)) <= limit);
  }
  // A 2D model cannot give depth or rotations: those stay unmasked.
  for (int fap : {14, 16, 17, 23, 24, 25, 26, 27, 28, 48, 49, 50}) CHECK_FALSE(apex.has(fap));
}

TEST_CASE("fdt2fap animates the smile: neutral, apex, neutral, validate --strict passes") {
  test::TempDir dir;
  auto out = (dir / "smile.fap").string();
  auto result = test::run_fapkit({"fdt2fap", (test::source_dir() / "samples" / "smile.fdt").string(), "-o", out});
  REQUIRE(result.exit_code == 0);
  FapStream stream = read_fap_file(out);
  REQUIRE(stream.frames.size() == 51);  // 2 s at 25 fps, both ends included
  CHECK(stream.header.fps == 25);
  FapFrame apex = fdt_to_faps(smile());
  CHECK(stream.frames.front().value(59) == 0);
  CHECK(stream.frames.back().value(59) == 0);
  CHECK(stream.frames[25].value(59) == std::round(apex.value(59)));
  CHECK(stream.frames[5].value(59) > 0);
  CHECK(stream.frames[5].value(59) < stream.frames[12].value(59));

  auto validate = test::run_fapkit({"validate", "--strict", out});
  CAPTURE(validate.out);
  CAPTURE(validate.err);
  CHECK(validate.exit_code == 0);
}

TEST_CASE("the envelope rises, holds and falls smoothly") {
  AnimationOptions options;
  CHECK(envelope(options, 0) == 0);
  CHECK(envelope(options, 0.25) == doctest::Approx(0.5));
  CHECK(envelope(options, 0.5) == 1);
  CHECK(envelope(options, 1.2) == 1);
  CHECK(envelope(options, 1.75) == doctest::Approx(0.5));
  CHECK(envelope(options, 2.0) == doctest::Approx(0).epsilon(1e-12));
  CHECK(envelope(options, 3.0) == 0);
  CHECK_THROWS_AS(animate_fdt(smile(), FdtToFapConverter(default_rig()), {.fps = 0}), InvalidArgument);
  CHECK_THROWS_AS(animate_fdt(smile(), FdtToFapConverter(default_rig()), {.onset = -1}), InvalidArgument);
}

TEST_CASE("animate_fdt_file writes the animation animate_fdt holds, its count declared, with progress") {
  test::TempDir dir;
  const std::string out = (dir / "smile.fap").string();
  const AnimationOptions options{.fps = 10, .onset = 0.3, .hold = 0.2, .offset = 0.3};
  std::vector<std::size_t> done;
  std::size_t total = 0;
  animate_fdt_file((test::source_dir() / "samples" / "smile.fdt").string(), out, default_rig(), options, {},
                   [&](std::size_t frames, std::size_t count) {
                     done.push_back(frames);
                     total = count;
                   });
  const FapStream expected = animate_fdt(smile(), FdtToFapConverter(default_rig()), options);
  const FapStream written = read_fap_file(out);
  REQUIRE(written.frames.size() == expected.frames.size());
  CHECK(written.header.declared_frames == std::optional<long long>(9));
  for (std::size_t i = 0; i < expected.frames.size(); ++i) CHECK(written.frames[i].value(59) == expected.frames[i].value(59));
  CHECK(total == 9);
  CHECK(done == std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7, 8, 9});
  CHECK_THROWS_AS(animate_fdt_file((dir / "none.fdt").string(), (dir / "x.fap").string(), default_rig(), options, {}),
                  IoError);
  CHECK_FALSE(test::fs::exists(dir / "x.fap"));
}

TEST_CASE("intensity is exactly linear: blending the table scales every FAP value") {
  Fdt table = smile();
  FapFrame full = fdt_to_faps(table);
  for (double t : {0.0, 0.25, 0.5, 1.5}) {
    Fdt blended = table;
    for (auto& map : blended.regions) map = map.blend(t);
    FapFrame scaled = fdt_to_faps(blended);
    for (int fap : default_rig().representable_faps()) {
      CAPTURE(fap);
      CHECK(scaled.value(fap) == doctest::Approx(t * full.value(fap)).epsilon(1e-9).scale(1));
    }
  }
  AnimationOptions half;
  half.intensity = 0.5;
  FapStream stream = animate_fdt(table, FdtToFapConverter(default_rig()), half);
  CHECK(stream.frames[25].value(60) == std::round(0.5 * full.value(60)));
}

TEST_CASE("FAP -> FDT -> FAP is exact on a frame that sets every representable FAP") {
  FapToFdtConverter converter(default_rig(), exact_fits());
  FapFrame frame = busy_frame();
  RoundTrip trip = round_trip(frame, converter);
  REQUIRE(trip.rows.size() == default_rig().representable_faps().size());
  CHECK(trip.relative_error() < 1e-9);
  // The frame's jumble of lip values turns the upper lip inside out between its points: by
  // default that fit is held to the fold bound, and says so.
  const FrameFdt bounded = FapToFdtConverter(default_rig()).convert(frame);
  CHECK(bounded.report[11].fold_limited());
  CHECK(bounded.report[11].min_jacobian >= default_min_jacobian - 1e-9);
  const auto warning = fold_warning(bounded, {"busy"});
  REQUIRE(warning);
  CHECK(warning->code == "W-FIT-FOLD");
  CHECK(warning->message.find("region 12") != std::string::npos);
  CHECK_FALSE(fold_warning(FapToFdtConverter(default_rig()).convert(FapFrame{}), {"still"}));
  CHECK(round_trip(frame, FapToFdtConverter(default_rig())).relative_error() < 0.1);
}

TEST_CASE("shared points pull a region toward its neighbour: off by default, and why") {
  FapFrame frame = busy_frame();
  FapToFdtConverter owned(default_rig(), exact_fits());
  ConvertOptions with_shared = exact_fits();
  with_shared.use_shared_points = true;
  FapToFdtConverter shared(default_rig(), with_shared);
  CHECK(round_trip(frame, owned).relative_error() < 1e-9);
  CHECK(round_trip(frame, shared).relative_error() > 0.05);
  test::TempDir dir;
  auto smile_fap = (dir / "smile.fap").string();
  REQUIRE(test::run_fapkit({"fdt2fap", (test::source_dir() / "samples" / "smile.fdt").string(), "-o", smile_fap}).exit_code == 0);
  CHECK(test::run_fapkit({"roundtrip", smile_fap, "--shared-points", "--max-error", "0.02"}).exit_code == 1);
  CHECK(test::run_fapkit({"roundtrip", smile_fap, "--max-error", "0.02"}).exit_code == 0);
}

TEST_CASE("the bulk path gives the same maps as the reported one, whatever the mask") {
  FapToFdtConverter converter(default_rig());
  FapFrame busy = busy_frame();
  FapFrame sparse;
  sparse.set(3, 120);
  sparse.set(59, -40);
  // The same maps; the bulk path leaves the reference out.
  for (const FapFrame* frame : {&busy, &sparse, &busy}) {
    Fdt reported = converter.convert(*frame).table;
    CHECK(has_reference(reported));
    reported.reference = {};
    CHECK(converter.convert_table(*frame) == reported);
  }
}

TEST_CASE("the fast path agrees with applying the FAPs to the face and normalising") {
  const Face& face = default_face();
  FapToFdtConverter converter(default_rig(), exact_fits());
  FapFrame frame = busy_frame();
  DisplacedFace moved = apply_faps(default_rig(), frame);
  PupilFrame pupils = pupil_frame(face);
  PupilFrame moved_pupils = pupil_frame(moved.face);
  FrameFdt fdt = converter.convert(frame);
  for (const Region& region : default_regions().regions) {
    for (int point : region.owned) {
      if (!face.points[std::size_t(point)]) continue;
      Vec2 expected = moved_pupils.forward(frontal(*moved.face.points[std::size_t(point)]));
      Vec2 got = fdt.table.region(region.number).apply(pupils.forward(frontal(*face.points[std::size_t(point)])));
      const auto& info = feature_point_table()[std::size_t(point)];
      bool observed = false;
      for (int fap : info.faps) observed = observed || (fap_info(fap).in_plane() && frame.has(fap));
      if (!observed) continue;
      CAPTURE(info.id);
      CHECK(got.x == doctest::Approx(expected.x).epsilon(1e-9));
      CHECK(got.y == doctest::Approx(expected.y).epsilon(1e-9));
    }
  }
}

TEST_CASE("points no present FAP moves stay out of the fit, a FAP present with 0 counts") {
  FapToFdtConverter converter(default_rig());
  FapFrame jaw;
  jaw.set(3, 300);  // open_jaw moves 2.1 only
  FrameFdt fdt = converter.convert(jaw);
  const RegionFitReport& chin = fdt.report[15];
  CHECK(chin.points == 1);  // 2.10 (FAP 18 absent) is unknown, not fixed
  CHECK(chin.model == FitModel::translation);
  jaw.set(18, 0);  // depress_chin present with 0: 2.10 stays put and counts
  fdt = converter.convert(jaw);
  CHECK(fdt.report[15].points == 2);
  CHECK(fdt.report[15].model == FitModel::similarity);
  // Regions the frame says nothing about stay the identity.
  CHECK(fdt.table.region(1) == QuadraticMap::identity());
}

TEST_CASE("the apex is chosen by in-plane motion, not by the sum of FAP values") {
  FapStream stream;
  FapFrame turn;
  turn.number = 0;
  turn.set(48, 20000);  // a head pitch of 0.2 rad: large numbers, no in-plane motion
  turn.set(23, 30000);
  FapFrame smile_frame;
  smile_frame.number = 1;
  smile_frame.set(59, 120);
  smile_frame.set(60, 120);
  FapFrame small;
  small.number = 2;
  small.set(59, 40);
  stream.frames = {turn, smile_frame, small};
  FapToFdtConverter converter(default_rig());
  CHECK(choose_frame(stream, converter, FrameChoice::apex).index == 1);
  CHECK(converter.displacement(turn) == 0);
}

TEST_CASE("the plateau is the per-FAP median of the frames near the apex") {
  FapStream stream;
  std::vector<double> values{0, 90, 100, 95, 92, 10};
  for (std::size_t k = 0; k < values.size(); ++k) {
    FapFrame frame;
    frame.number = static_cast<long long>(k);
    frame.set(59, values[k]);
    frame.set(51, k == 3 ? 24 : 20);  // a speech track over the plateau
    stream.frames.push_back(frame);
  }
  FapToFdtConverter converter(default_rig());
  Plateau plateau = *choose_frame(stream, converter, FrameChoice::plateau).plateau;
  CHECK(plateau.apex == 2);
  CHECK(plateau.first == 1);
  CHECK(plateau.last == 4);
  CHECK(plateau.median.value(59) == doctest::Approx(93.5));
  CHECK(plateau.median.value(51) == 20);
}

TEST_CASE("mirror: left and right FAPs exchanged give the mirrored FDT") {
  FapToFdtConverter converter(default_rig());
  FapFrame frame = busy_frame();
  frame.set(48, 1000);
  frame.set(23, 500);
  Fdt plain = converter.convert(frame).table;
  Fdt mirror = converter.convert(mirrored(frame)).table;
  for (int region = 1; region <= region_count; ++region) {
    CAPTURE(region);
    auto expected = plain.region(mirror_region(region)).mirror().parameters();
    auto got = mirror.region(region).parameters();
    for (std::size_t k = 0; k < expected.size(); ++k) CHECK(got[k] == doctest::Approx(expected[k]).scale(1).epsilon(1e-9));
  }
  FapFrame back = mirrored(mirrored(frame));
  CHECK(back == frame);
  CHECK(mirrored(frame).value(24) == -500);  // gaze to the left becomes gaze to the right
  CHECK(mirrored(frame).value(48) == 1000);  // nodding is its own mirror image
}

TEST_CASE("transfer: one FDT gives each face its own FAPs, which realise the table on that face") {
  Face wide = default_face();
  wide.name = "wide";
  for (auto& point : wide.points)
    if (point) point = Vec3{point->x * 1.25, point->y * 0.9 - 3, point->z};
  Fdt table = smile();
  for (const Face* face : std::vector<const Face*>{&default_face(), &wide}) {
    CAPTURE(face->name);
    const FaceRig rig(*face);
    FapFrame faps = fdt_to_faps(table, rig);
    DisplacedFace moved = apply_faps(rig, faps);
    PupilFrame pupils = pupil_frame(*face);
    for (int fap : rig.representable_faps()) {
      int point = feature_point_index(fap_info(fap).feature_points.front());
      Vec2 neutral = pupils.forward(frontal(*face->points[std::size_t(point)]));
      Vec2 target = table.region(default_regions().owner(point)).apply(neutral);
      Vec2 reached = pupils.forward(frontal(*moved.face.points[std::size_t(point)]));
      // Each FAP carries one axis of its point's motion; that axis must match.
      bool along_x = fap_info(fap).axis == Axis::x;
      CHECK((along_x ? reached.x : reached.y) == doctest::Approx(along_x ? target.x : target.y).epsilon(1e-9));
    }
  }
  FapFrame on_default = fdt_to_faps(table);
  FapFrame on_wide = fdt_to_faps(table, FaceRig(wide));
  CHECK(on_default.value(53) != doctest::Approx(on_wide.value(53)));  // the faces differ, so do their FAPs
}

TEST_CASE("compare_fdt measures tables by what they do to points") {
  Fdt table = smile();
  CHECK(compare_fdt(table, table, default_rig()).rms == 0);
  Fdt identity;
  auto difference = compare_fdt(table, identity, default_rig());
  CHECK(difference.rms > 0.05);
  CHECK(difference.region_rms[13] > difference.region_rms[0]);  // mouth corners move more than brows
  CHECK(difference.points == 60);
  CHECK(compare_fdt(table, identity, default_rig(), true).points == 35);
}

TEST_CASE("Xface emotion streams: FAP -> FDT -> FAP at the apex within 2%") {
  FAPKIT_REQUIRE_CORPUS();
  auto dir = test::corpus_dir() / "xface" / "Faps";
  FapToFdtConverter converter(default_rig());
  int streams = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".fap") continue;
    FapStream stream = read_fap_file(entry.path().string());
    for (FrameChoice choice : {FrameChoice::apex, FrameChoice::plateau}) {
      FapFrame frame = choose_frame(stream, converter, choice).frame;
      RoundTrip trip = round_trip(frame, converter);
      CAPTURE(entry.path().filename().string());
      CHECK(trip.rows.size() > 20);
      CHECK(trip.relative_error() < 0.02);
    }
    ++streams;
  }
  CHECK(streams == 8);
}

TEST_CASE("fap2fdt and roundtrip on the command line") {
  test::TempDir dir;
  auto fap = (dir / "smile.fap").string();
  auto smile_path = (test::source_dir() / "samples" / "smile.fdt").string();
  REQUIRE(test::run_fapkit({"fdt2fap", smile_path, "-o", fap}).exit_code == 0);

  auto fdt = (dir / "back.fdt").string();
  auto back = test::run_fapkit({"fap2fdt", fap, "--apex", "-o", fdt});
  REQUIRE(back.exit_code == 0);
  CHECK(back.err.find("region points rank") != std::string::npos);
  Fdt table = read_fdt(fdt);
  CHECK(table.expression == "smile");

  auto csv = test::run_fapkit({"roundtrip", fap, "--format", "csv"});
  REQUIRE(csv.exit_code == 0);
  CHECK(csv.out.rfind("fap,name,original,result,error\n", 0) == 0);
  CHECK(csv.out.find("\n53,stretch_l_cornerlip_o,") != std::string::npos);

  auto all = (dir / "all.csv").string();
  REQUIRE(test::run_fapkit({"fap2fdt", fap, "--all", "-q", "-o", all}).exit_code == 0);
  std::string text = test::read_text(all);
  CHECK(std::count(text.begin(), text.end(), '\n') == 1 + 51 * 16);
  // Frame 0 is neutral: every region is the identity, written in the shortest exact form.
  CHECK(text.find("\n0,1,0,0,0,1,0,0,0,0,0,0,1,0\n") != std::string::npos);
  Fdt apex = FapToFdtConverter(default_rig()).convert_table(read_fap_file(fap).frames[25]);
  CHECK(text.find(fmt::format("\n25,14,{},", apex.region(14).a[0] + 0.0)) != std::string::npos);

  auto mean = (dir / "mean.fdt").string();
  REQUIRE(test::run_fapkit({"fap2fdt", fap, fap, "-q", "-o", mean}).exit_code == 0);
  CHECK(read_fdt(mean).subjects == 2);

  auto bad = test::run_fapkit({"fap2fdt", fap, "--frame", "999", "-o", (dir / "none.fdt").string()});
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("frame 999") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir / "none.fdt"));
  CHECK(test::run_fapkit({"fap2fdt", fap, "--apex", "--all", "-o", "x.fdt"}).exit_code == 2);
}

TEST_CASE("FDT -> FAP -> FDT keeps about half of Table I's motion where FAPs carry it, over a third overall") {
  const Fdt table = smile();
  const FapToFdtConverter to_fdt(default_rig());
  const Fdt back = to_fdt.convert(fdt_to_faps(table)).table;
  // kept = 1 - |back - table| / |table - identity|, RMS over the points, in normalised units.
  auto kept = [&](bool fap_points_only) {
    return 1 - compare_fdt(table, back, default_rig(), fap_points_only).rms /
                   compare_fdt(table, Fdt{}, default_rig(), fap_points_only).rms;
  };
  MESSAGE("motion kept on owned points: " << kept(false) << ", on FAP-carried points: " << kept(true));
  // The points no FAP carries move as their region's nearest fitted points (the table's reference
  // hull), not as its map extrapolates them: 0.229 when the map continued to first order.
  CHECK(kept(false) == doctest::Approx(0.377).epsilon(0.02));
  CHECK(kept(true) == doctest::Approx(0.476).epsilon(0.02));
}
