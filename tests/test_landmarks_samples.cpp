// The landmark fixtures under tests/data/landmarks and the sample track samples/smile-track.csv
// are made by the generators of tests/landmark_*.hpp. This test checks that each shipped file is
// exactly what they make; FAPKIT_UPDATE_SAMPLES=1 rewrites them instead.
#include <cstdlib>

#include "fapkit/conversion/face_rig.hpp"
#include "landmark_track.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

const Fdt& smile() {
  static const Fdt table = read_fdt((source_dir() / "samples/smile.fdt").string());
  return table;
}

struct Generated {
  fs::path path;  // below the source folder
  std::string text;
};

std::vector<Generated> generated() {
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const LandmarkFrame neutral = ibug68_on(default_face());
  const LandmarkFrame smiling = deformed(neutral, layout, smile(), pupil_frame(default_face()));
  std::string sequence = "frame,fp,x,y\n";
  for (int frame = 0; frame <= 2; ++frame) {
    const Face face = deformed_face(default_rig(), blended(smile(), frame / 2.0));
    for (std::size_t i = 0; i < face.points.size(); ++i)
      if (const auto& p = face.points[i]) sequence += fmt::format("{},{},{:.9g},{:.9g}\n", frame, feature_point_table()[i].id, p->x, p->y);
  }
  // A short OpenFace 1.x file: ten frames a second, one failed row.
  SyntheticTrack brief;
  brief.table = &smile();
  brief.fps = 10;
  brief.lead = brief.tail = 0.2;
  brief.envelope = {.fps = 10, .onset = 0.2, .hold = 0.2, .offset = 0.2, .intensity = 1};
  auto rows = synthetic_rows(brief);
  rows[5].success = 0;
  OpenFaceColumns v1;
  v1.version = 1;
  std::string openface = openface_header(v1);
  for (const OpenFaceRow& row : rows) openface += openface_line(row, v1);
  const std::vector<Vec2> three = {{-30, 0}, {30, 0}, {0, -60}};
  SyntheticTrack sample;
  sample.table = &smile();
  const fs::path data = "tests/data/landmarks";
  return {
      {data / "default68.pts", pts_text(present(neutral))},
      {data / "smile68.pts", pts_text(present(smiling))},
      {data / "default68.txt", ckplus_text(present(neutral))},
      {data / "smile68.txt", ckplus_text(present(smiling))},
      {data / "default-fp.csv", fp_csv_text(default_face())},
      {data / "smile-fp.csv", fp_csv_text(deformed_face(default_rig(), smile()))},
      {data / "smile-fp-sequence.csv", sequence},
      {data / "smile68-openface1.csv", openface},
      {data / "three.pbtxt", mediapipe_text(three, 640, 480)},
      {data / "three.json", mediapipe_json(three, 640, 480)},
      {"samples/smile-track.csv", synthetic_track_csv(sample)},
  };
}

}  // namespace

TEST_CASE("the shipped landmark fixtures and the sample track are what the generators make") {
  const char* update = std::getenv("FAPKIT_UPDATE_SAMPLES");
  const bool rewrite = update && std::string(update) == "1";
  for (const Generated& file : generated()) {
    const fs::path path = source_dir() / file.path;
    INFO(file.path.string());
    if (rewrite) {
      fs::create_directories(path.parent_path());
      write_text(path, file.text);
    } else {
      REQUIRE(fs::exists(path));
      CHECK(read_text(path) == file.text);
    }
  }
}
