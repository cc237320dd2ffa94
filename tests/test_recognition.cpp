// Recognition: intensity-fitted distances in the space of point positions, neutral input,
// segments, and fapkit classify.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fapkit/conversion/evaluation.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/expressions/recognition.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/streams/fap_writer.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

Fdt blended(const Fdt& table, double t) {
  Fdt result = table;
  for (auto& map : result.regions) map = map.blend(t);
  return result;
}

const ExpressionClassifier& classifier() {
  static const ExpressionClassifier instance(builtin_expression_library(), default_rig());
  return instance;
}

}  // namespace

TEST_CASE("each library table is recognised as itself at any intensity, with that intensity") {
  for (const Fdt& table : builtin_expression_library().tables()) {
    CAPTURE(table.expression);
    for (double t : {1.0, 0.5, 0.2, 1.7}) {
      CAPTURE(t);
      const Classification result = classifier().classify(blended(table, t));
      CHECK_FALSE(result.neutral);
      REQUIRE(result.ranking.size() == builtin_expression_library().tables().size());
      CHECK(result.ranking[0].expression == table.expression);
      CHECK(result.ranking[0].distance == doctest::Approx(0).epsilon(1e-9).scale(1));
      CHECK(result.ranking[0].intensity == doctest::Approx(t).epsilon(1e-9));
      CHECK(result.ranking[0].points == 35);  // the FAP-carried owned points of the built-in face
      CHECK(result.margin() > 0.3);
      for (std::size_t i = 1; i < result.ranking.size(); ++i) CHECK(result.ranking[i].distance >= result.ranking[i - 1].distance);
    }
  }
}

TEST_CASE("a FAP frame of a table is recognised from its FAPs alone, the neutral face is neutral") {
  const FdtToFapConverter to_fap(default_rig());
  const Fdt& surprise = builtin_expression_library().get("surprise");
  FapFrame frame = to_fap.convert(blended(surprise, 0.6));
  round_for_stream(frame);
  const Classification result = classifier().classify(frame);
  CHECK(result.ranking[0].expression == "surprise");
  CHECK(result.ranking[0].intensity == doctest::Approx(0.6).epsilon(0.02));  // FAP rounding
  CHECK(result.ranking[0].distance < 0.02);

  // The points a frame knows are those its FAPs move: a frame of the brows alone knows 6.
  FapFrame brows;
  for (int fap = 31; fap <= 36; ++fap) brows.set(fap, frame.value(fap));
  const PointMotion motion = frame_motion(default_rig(), brows);
  CHECK(motion.known.count() == 6);
  CHECK(classifier().classify(brows).ranking[0].points == 6);

  FapFrame still;
  for (int fap = 3; fap <= fap_count; ++fap) still.set(fap, 0);
  still.set(3, 5);  // open_jaw 5 FAPU: 5 x MNS0/1024 = 0.1 mm
  const Classification neutral = classifier().classify(still);
  CHECK(neutral.neutral);
  CHECK(neutral.motion < classifier().options().neutral_threshold);
  CHECK(classifier().classify(Fdt{}).neutral);
}

TEST_CASE("the intensity fit: s >= 0 by least squares, distance relative to the input, weights per region") {
  const FaceRig& rig = default_rig();
  PointMotion input, table;
  const int lip = feature_point_index("8.3"), brow = feature_point_index("4.1"), brow2 = feature_point_index("4.3");
  for (int p : {lip, brow, brow2}) input.known.set(std::size_t(p)), table.known.set(std::size_t(p));
  input.displacement[std::size_t(lip)] = {0.2, 0.1};
  table.displacement[std::size_t(lip)] = {0.1, 0.05};
  IntensityFit fit = fit_intensity(rig, input, table);
  CHECK(fit.intensity == doctest::Approx(2));
  CHECK(fit.distance == doctest::Approx(0));
  CHECK(fit.points == 3);
  // Opposite motion: no positive intensity helps, the table explains nothing.
  table.displacement[std::size_t(lip)] = {-0.1, -0.05};
  fit = fit_intensity(rig, input, table);
  CHECK(fit.intensity == 0);
  CHECK(fit.distance == 1);
  // Per region: the two brow points of region 2 together weigh as much as the lip corner of
  // region 15, each point alone half as much.
  table.displacement[std::size_t(lip)] = {0.2, 0.1};
  input.displacement[std::size_t(brow)] = {0, 0.1};
  input.displacement[std::size_t(brow2)] = {0, 0.1};
  const double lip2 = 0.05, brow2_sq = 0.01;
  CHECK(fit_intensity(rig, input, table).distance == doctest::Approx(std::sqrt((0.5 * brow2_sq + 0.5 * brow2_sq) / (lip2 + brow2_sq))));
  CHECK(fit_intensity(rig, input, table, PointWeights::per_point).distance ==
        doctest::Approx(std::sqrt(2 * brow2_sq / (lip2 + 2 * brow2_sq))));
  // Nothing in common.
  PointMotion elsewhere;
  elsewhere.known.set(std::size_t(feature_point_index("2.1")));
  CHECK(fit_intensity(rig, input, elsewhere).points == 0);
  CHECK(fit_intensity(rig, input, elsewhere).distance == 1);
}

TEST_CASE("scaled_match: the feature vectors' distance at the best s >= 0, the one every classifier uses") {
  const std::vector<double> x{2, 4, 0}, m{1, 2, 0};
  ScaledMatch match = scaled_match(x, m);
  CHECK(match.scale == doctest::Approx(2));
  CHECK(match.distance == doctest::Approx(0).epsilon(1e-12));
  // x = (4, 0, 3) against m = (4, 0, 0): s = 1, and (0, 0, 3) of |x| = 5 is left.
  match = scaled_match(std::vector<double>{4, 0, 3}, std::vector<double>{4, 0, 0});
  CHECK(match.scale == doctest::Approx(1));
  CHECK(match.distance == doctest::Approx(0.6));
  // Opposite: no s >= 0 helps. Nothing to explain: distance 1, scale 0.
  match = scaled_match(x, std::vector<double>{-1, -2, 0});
  CHECK(match.scale == 0);
  CHECK(match.distance == 1);
  match = scaled_match(std::vector<double>{0, 0, 0}, m);
  CHECK(match.scale == 0);
  CHECK(match.distance == 1);
  // A near-perfect match keeps its digits (the residual is summed term by term).
  CHECK(scaled_match(std::vector<double>{1, 1e-9}, std::vector<double>{1, 0}).distance == doctest::Approx(1e-9).epsilon(1e-6));
  CHECK_THROWS_AS(scaled_match(x, std::vector<double>{1, 2}), InvalidArgument);
}

TEST_CASE("region_weights: every region counts once") {
  const std::vector<double> weights = region_weights(std::vector<int>{2, 2, 15, 2, 4, 4});
  CHECK(weights == std::vector<double>{1.0 / 3, 1.0 / 3, 1, 1.0 / 3, 0.5, 0.5});
  CHECK(region_weights(std::vector<int>{}).empty());
  CHECK_THROWS(region_weights(std::vector<int>{region_count + 1}));
}

TEST_CASE("fapkit classify: tables and streams, csv header, --all segments") {
  const TempDir dir;
  // Joy, a pause, then surprise: two segments.
  write_text(dir / "two.anim", "0.0 joy onset 0.3 hold 0.6 offset 0.3\n2.0 surprise intensity 0.6 onset 0.3 hold 0.6 offset 0.3\n");
  REQUIRE(run_fapkit({"animate", (dir / "two.anim").string(), "-o", (dir / "two.fap").string()}).exit_code == 0);
  write_fdt(builtin_expression_library().get("anger"), (dir / "anger.fdt").string());

  const auto csv = run_fapkit({"classify", "--all", "--format", "csv", (dir / "two.fap").string(), (dir / "anger.fdt").string()});
  REQUIRE(csv.exit_code == 0);
  const auto rows = lines_of(csv.out);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0] == "input,expression,distance,intensity,second,second_distance");
  const auto fields = [&](std::size_t row) {
    std::vector<std::string> parts;
    std::istringstream in(rows[row]);
    for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
    return parts;
  };
  // Frames 2..28 move more than 0.02: joy's onset of 0.3 s reaches it at its third frame. A
  // FAP stream carries one axis per FAP, so the joy of the stream is the table less what its
  // FAPs cannot carry (the table moves some points across their FAP's axis); surprise's sources
  // were all fitted from FAPs and it comes back whole.
  CHECK(fields(1).at(0) == (dir / "two.fap").string() + "[2..28]");
  CHECK(fields(1).at(1) == "joy");
  CHECK(std::stod(fields(1).at(2)) < 0.25);
  CHECK(std::stod(fields(1).at(3)) == doctest::Approx(1).epsilon(0.05));
  CHECK(fields(2).at(0) == (dir / "two.fap").string() + "[52..78]");
  CHECK(fields(2).at(1) == "surprise");
  CHECK(std::stod(fields(2).at(2)) < 0.01);
  CHECK(std::stod(fields(2).at(3)) == doctest::Approx(0.6).epsilon(0.005));  // FAP rounding
  CHECK(rows[3].starts_with((dir / "anger.fdt").string() + ",anger,0.0000,1.000,"));

  // Without --all: the plateau of the stream's apex (surprise moves the most, even at 0.6).
  const auto table = run_fapkit({"classify", (dir / "two.fap").string()});
  REQUIRE(table.exit_code == 0);
  CHECK(table.out.find(": surprise; plateau median of frames") != std::string::npos);
  CHECK(table.out.find("margin to the second:") != std::string::npos);

  // A still stream: neutral, with or without --all.
  FapStream still;
  still.header.present = true;
  for (int i = 0; i < 10; ++i) {
    FapFrame frame;
    frame.number = i;
    frame.set(31, 1);
    still.frames.push_back(frame);
  }
  write_fap_file((dir / "still.fap").string(), still);
  for (bool all : {false, true}) {
    std::vector<std::string> args{"classify", "--format", "csv", (dir / "still.fap").string()};
    if (all) args.push_back("--all");
    const auto neutral = run_fapkit(args);
    REQUIRE(neutral.exit_code == 0);
    CHECK(lines_of(neutral.out).at(1).starts_with((dir / "still.fap").string() + ",neutral,0.0000,0.000,"));
  }

  // A face is no input; a bad stream is an error at its line.
  const auto face = run_fapkit({"classify", (source_dir() / "specs" / "neutral_face.xml").string()});
  CHECK(face.exit_code == 1);
  CHECK(face.err.find("is a face") != std::string::npos);
  write_text(dir / "bad.fap", "2.1 x 25 1\n0 0 1\n");
  const auto bad = run_fapkit({"classify", (dir / "bad.fap").string()});
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("bad.fap:2") != std::string::npos);
}

TEST_CASE("fapkit classify --pair: a landmark pair, fitted on every landmark (dense), is recognised") {
  const TempDir dir;
  const auto write_points = [&](const Face& face, const std::string& name) {
    std::string text = "fp,x,y\n";
    for (int p = 0; p < feature_point_count; ++p)
      if (const auto& point = face.points[std::size_t(p)])
        text += feature_point_table()[std::size_t(p)].id + "," + std::to_string(point->x) + "," + std::to_string(point->y) + "\n";
    write_text(dir / name, text);
    return (dir / name).string();
  };
  const std::string neutral = write_points(default_face(), "neutral.csv");
  const std::string sad = write_points(deformed_face(default_rig(), blended(builtin_expression_library().get("sadness"), 0.8)), "sad.csv");
  const auto result = run_fapkit({"classify", "--format", "csv", "--exact", "--pair", neutral, sad});
  REQUIRE(result.exit_code == 0);
  INFO(result.out);
  // The pair's table, fitted by plain least squares, moves the 35 FAP-carried points as the
  // library's sadness at 0.8 does.
  CHECK(lines_of(result.out).at(1).starts_with(sad + ",sadness,0.0000,0.800,"));
  CHECK(run_fapkit({"classify"}).exit_code == 2);  // no input at all
}

TEST_CASE("segments: runs of moving frames, short runs dropped, the plateau counted in the stream") {
  const FapToFdtConverter converter(default_rig());
  std::vector<Segment> found;
  SegmentFinder finder(converter, {}, [&](const Segment& s) { found.push_back(s); });
  const auto frame = [](double jaw) {
    FapFrame f;
    f.set(3, jaw);
    return f;
  };
  // 3 still, 2 moving (too short), 2 still, 6 moving with a peak, still to the end.
  for (double jaw : {0, 0, 0, 300, 300, 0, 0, 100, 200, 400, 400, 200, 100, 0}) finder.add(frame(jaw));
  finder.finish();
  REQUIRE(found.size() == 1);
  CHECK(found[0].first == 7);
  CHECK(found[0].last == 12);
  CHECK(found[0].plateau.apex == 9);
  CHECK(found[0].plateau.first == 8);  // >= half of 400
  CHECK(found[0].plateau.last == 11);
  CHECK(found[0].plateau.median.value(3) == 300);
}
