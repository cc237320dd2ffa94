#pragma once
// A synthetic labelled population of 68-point landmark pairs, for the training and evaluation
// tests and the benchmark: several faces (the built-in one, the 20%-wider one, the corpus's
// Greta heads where given), randomly proportioned variants of each, every face showing each
// expression of the built-in library as its FAP frame (on the default face) at random
// intensities, applied to the face by apply_faps, and landmark noise of 0.5-2% of the pupil
// distance on both sets of a pair.
#include <fmt/format.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_geometry.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/expressions/expression_training.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "landmark_faces.hpp"

namespace fapkit::test {

struct PopulationOptions {
  std::size_t variants = 4;          // randomly proportioned variants of each base face
  std::size_t intensities = 2;       // pairs per expression and face
  double min_intensity = 0.4, max_intensity = 1.0;
  double min_noise = 0.005, max_noise = 0.02;  // landmark noise, times the pupil distance
  unsigned seed = 19;
};

// Each base face is a subject of its own, and so is each variant of it: x scaled by 0.85-1.15,
// y by 0.85-1.15, the mouth (groups 2 and 8) by 0.9-1.1 again in x.
inline std::vector<LabelledPair> labelled_population(const std::vector<Face>& bases, const PopulationOptions& options = {}) {
  std::mt19937 random(options.seed);
  std::uniform_real_distribution<double> proportion(0.85, 1.15), mouth(0.9, 1.1),
      intensity(options.min_intensity, options.max_intensity), noise(options.min_noise, options.max_noise);
  std::normal_distribution<double> gauss(0, 1);
  std::vector<Face> faces;
  for (const Face& base : bases) {
    faces.push_back(base);
    for (std::size_t v = 0; v < options.variants; ++v) {
      Face face = base;
      face.name = fmt::format("{}-{}", base.name, v + 1);
      const double sx = proportion(random), sy = proportion(random), sm = mouth(random);
      for (std::size_t i = 0; i < face.points.size(); ++i)
        if (auto& p = face.points[i]) {
          const int group = feature_point_table()[i].group;
          p->x *= (group == 2 || group == 8) ? sx * sm : sx;
          p->y *= sy;
        }
      faces.push_back(std::move(face));
    }
  }
  const LandmarkLayout& layout = builtin_layout("ibug68");
  const FdtToFapConverter to_fap(default_rig());
  std::vector<LabelledPair> pairs;
  for (const Face& face : faces) {
    const FaceRig rig(face);
    const double pupil_distance = norm(frontal(*face.at("3.5")) - frontal(*face.at("3.6")));
    const auto noisy = [&](LandmarkFrame set) {
      const double sigma = noise(random) * pupil_distance;
      for (auto& p : set.points) *p = *p + Vec2{sigma * gauss(random), sigma * gauss(random)};
      return set;
    };
    for (const Fdt& table : builtin_expression_library().tables()) {
      const FapFrame full = to_fap.convert(table);
      for (std::size_t k = 0; k < options.intensities; ++k) {
        const double s = intensity(random);
        FapFrame frame;
        for (int fap = 3; fap <= fap_count; ++fap)
          if (full.has(fap)) frame.set(fap, s * full.value(fap));
        pairs.push_back({face.name, table.expression, noisy(ibug68_on(face)), noisy(ibug68_on(apply_faps(rig, frame).face)),
                         layout});
      }
    }
  }
  return pairs;
}

}  // namespace fapkit::test
