#pragma once
// Synthetic tracked sequences: a face's 68 landmarks in 3D performing a table (each region's map
// blended in by the animation envelope, z kept), under a slowly moving head pose, with Gaussian
// jitter, seen by OpenFace's default camera, as OpenFace CSV rows. The tests, the shipped sample
// track (samples/smile-track.csv) and its provenance note use this one generator.
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/model/fdt.hpp"
#include "landmark_faces.hpp"
#include "landmark_files.hpp"

namespace fapkit::test {

struct SyntheticTrack {
  const Face* face = &default_face();
  const Fdt* table = nullptr;  // required
  double fps = 30;
  // Seconds at rest before the onset and after the offset. The neutral of a track is the rest it
  // opens with (neutral_frame.hpp).
  double lead = 1.5, tail = 0.5;
  AnimationOptions envelope{.fps = 30, .onset = 0.5, .hold = 1.0, .offset = 0.5, .intensity = 1};
  double jitter = 0.2;          // mm, per coordinate (OpenFace on a still face: about 0.3)
  Vec3 head{0.05, 0.08, 0.03};  // pitch, yaw, roll amplitude, rad (OpenFace's pose_R)
  unsigned seed = 1;
};

inline double track_seconds(const SyntheticTrack& track) {
  return track.lead + track.tail + track.envelope.onset + track.envelope.hold + track.envelope.offset;
}

// The table blended toward the identity by w (0 neutral, 1 the table).
inline Fdt blended(const Fdt& table, double w) {
  Fdt out = table;
  for (auto& map : out.regions) map = map.blend(w);
  return out;
}

inline std::vector<OpenFaceRow> synthetic_rows(const SyntheticTrack& track) {
  std::mt19937 random(track.seed);
  std::normal_distribution<double> gauss;
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const PupilFrame pupils = pupil_frame(*track.face);
  const std::vector<Vec3> rest = ibug68_model(*track.face);
  const auto frames = static_cast<int>(std::lround(track_seconds(track) * track.fps)) + 1;
  std::vector<OpenFaceRow> rows;
  for (int i = 0; i < frames; ++i) {
    const double t = i / track.fps;
    const Fdt now = blended(*track.table, envelope(track.envelope, t - track.lead));
    OpenFaceRow row;
    row.frame = i + 1;
    row.timestamp = t;
    const double phase = 2 * std::numbers::pi * t / track_seconds(track);
    row.rotation = {track.head.x * std::sin(phase), track.head.y * std::sin(2 * phase), track.head.z * std::cos(phase)};
    row.translation = {5 + 3 * std::sin(phase), -10, 600 + 10 * std::cos(phase)};
    for (std::size_t k = 0; k < rest.size(); ++k) {
      Vec2 at = frontal(rest[k]);
      if (const int region = layout.landmarks[k].region; region > 0)
        at = pupils.inverse(now.region(region).apply(pupils.forward(at)));
      row.model.push_back(Vec3{at.x, at.y, rest[k].z} +
                          track.jitter * Vec3{gauss(random), gauss(random), gauss(random)});
    }
    // Both eyes look at the camera.
    for (std::size_t eye = 0; eye < 2; ++eye) {
      const Vec3 centre = openface_camera(row, *track.face->at(eye == 0 ? "3.6" : "3.5"));
      row.gaze[eye] = (-1 / norm(centre)) * centre;
    }
    rows.push_back(row);
  }
  return rows;
}

// The track as an OpenFace 2.x CSV with the -2Dfp -3Dfp -pose -gaze columns (no eye-region
// landmarks, shape parameters or AUs), each number with the decimals OpenFace writes, or with
// `decimals` for all.
inline std::string synthetic_track_csv(const SyntheticTrack& track, std::optional<int> decimals = {}) {
  OpenFaceColumns columns;
  columns.every_block = false;
  columns.openface_decimals = !decimals;
  columns.decimals = decimals.value_or(3);
  std::string text = openface_header(columns);
  for (const OpenFaceRow& row : synthetic_rows(track)) text += openface_line(row, columns);
  return text;
}

}  // namespace fapkit::test
