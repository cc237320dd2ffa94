// Warping a face image by an FDT: Table I (samples/smile.fdt) at intensity 0.9 on the default
// face's portrait at 512x512 and 1024x1024 (RGB). Per image: the dense field on its lattice (a
// 32nd of half the pupil distance), the fold check, and the backward resampling; PNG files are
// not read or written. Also the resampling alone, through a prepared field, and the fold check
// alone: the lattice's, and the warp's (the lattice, then the dense field again at pixel
// resolution where it changes fast), on the portrait's own lattice and on one of 4 px (the step of
// a photograph with half its pupil distance 128 px wide).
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

// range(0): the image's size; range(1): the lattice step in pixels, 0 for the face's own.
void fold_check(benchmark::State& state) {
  const Sample sample = portrait(int(state.range(0)));
  const PixelField field(DeformationField(sample.face.anchors(), smile(), 0.9), sample.face, double(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(field.check());
}

void lattice_check(benchmark::State& state) {
  const Sample sample = portrait(int(state.range(0)));
  const PixelField field(DeformationField(sample.face.anchors(), smile(), 0.9), sample.face, double(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(field.lattice_check());
}

}  // namespace

BENCHMARK(warp_whole)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(resample_only)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(fold_check)->Args({512, 0})->Args({1024, 0})->Args({1024, 4})->Unit(benchmark::kMillisecond);
BENCHMARK(lattice_check)->Args({512, 0})->Args({1024, 0})->Args({1024, 4})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
