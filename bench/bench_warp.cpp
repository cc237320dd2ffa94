// Warping a face image by an FDT: Table I (samples/smile.fdt) at intensity 0.9 on the default
// face's portrait at 512x512 and 1024x1024 (RGB). Per image: the dense field on its lattice (a
// 32nd of half the pupil distance), the fold check, and the backward resampling; PNG files are
// not read or written. Also the resampling alone, through a prepared field.
#include <benchmark/benchmark.h>

#include <string>

#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/pictures/portrait.hpp"
#include "fapkit/pictures/warp.hpp"

using namespace fapkit;

namespace {

struct Sample {
  Image image;
  ImageFace face;
};

Sample portrait(int size) {
  Portrait drawn = draw_portrait(default_face(), size);
  LandmarkFrame frame;
  for (const auto& p : drawn.landmarks) frame.points.push_back(Vec2{p->x, -p->y});
  return {std::move(drawn.image), locate_face(frame, feature_point_layout(), size, size)};
}

const Fdt& smile() {
  static const Fdt table = read_fdt(std::string(FAPKIT_SOURCE_DIR) + "/samples/smile.fdt");
  return table;
}

void warp_whole(benchmark::State& state) {
  const Sample sample = portrait(int(state.range(0)));
  WarpOptions options;
  options.intensity = 0.9;
  for (auto _ : state) {
    const FaceWarp warp(sample.image, sample.face, smile(), options);
    benchmark::DoNotOptimize(warp.picture());
  }
  state.counters["px/s"] = benchmark::Counter(double(state.range(0) * state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}

void resample_only(benchmark::State& state) {
  const Sample sample = portrait(int(state.range(0)));
  const PixelField field(DeformationField(sample.face.anchors(), smile(), 0.9), sample.face);
  for (auto _ : state) benchmark::DoNotOptimize(warp_image(sample.image, field));
  state.counters["px/s"] = benchmark::Counter(double(state.range(0) * state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(warp_whole)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(resample_only)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
