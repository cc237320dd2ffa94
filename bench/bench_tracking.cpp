// The face tracker on videos of the default face's portrait smiling through Table I
// (samples/smile.fdt at up to 0.9) and back, 2 s a cycle at 30 fps, on a grey canvas, encoded as
// H.264 by the ffmpeg command (skipped without it): 640x480 with a face box of about 110 pixels
// (10 s and 60 s) and 1920x1080 with a face box of about 90 pixels (10 s). Frames per second of:
// decoding alone, tracking as `fapkit track` does by default (the face searched near its
// previous box), and with the whole frame searched on every frame (--every 1), with the frames
// that had a face (found) and its mean box width (face_px); and the peak resident
// memory of tracking the 10 s and the 60 s video, each in a fresh process, which must not grow
// with the length. FAPKIT_BENCH_DIR chooses where the generated videos go (default: the temp folder).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <cstring>
#include <filesystem>

#include "bench_files.hpp"
#include "generated_frames.hpp"
#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/pictures/portrait.hpp"
#include "fapkit/pictures/warp.hpp"
#include "fapkit/tracking/video_track.hpp"

namespace fs = std::filesystem;
using namespace fapkit;
using bench::bench_dir;

namespace {

constexpr int fps = 30, cycle_frames = 60;

struct Footage {
  int width, height;
  int portrait;  // pixels: the portrait's size, which sets the face's
};
// A face box of about 110 pixels in 640x480, of about 90 in 1920x1080 (face_px measures it).
constexpr Footage vga{640, 480, 230}, full_hd{1920, 1080, 190};

// One smile cycle as PNG frames, then the video; empty when ffmpeg is missing.
std::string video(int seconds, const Footage& footage = vga) {
  const fs::path folder = bench_dir() / fmt::format("tracking-{}", footage.portrait);
  const fs::path path = folder / fmt::format("smile-{}x{}-{}s.mp4", footage.width, footage.height, seconds);
  if (fs::exists(path)) return path.string();
  if (std::system("ffmpeg -version >/dev/null 2>&1") != 0) return {};
  fs::create_directories(folder);
  const int face_size = footage.portrait;
  if (!fs::exists(folder / "cycle-0000.png")) {
    Portrait drawn = draw_portrait(default_face(), face_size);
    LandmarkFrame frame;
    for (const auto& p : drawn.landmarks) frame.points.push_back(Vec2{p->x, -p->y});
    const ImageFace face = locate_face(frame, feature_point_layout(), face_size, face_size);
    WarpOptions options;
    options.intensity = 0.9;
    const FaceWarp warp(std::move(drawn.image), face, read_fdt(std::string(FAPKIT_SOURCE_DIR) + "/samples/smile.fdt"), options);
    for (int k = 0; k < cycle_frames; ++k)
      write_png(warp.picture(0.5 - 0.5 * std::cos(2 * M_PI * k / cycle_frames)),
                (folder / fmt::format("cycle-{:04d}.png", k)).string());
  }
  const std::string command = fmt::format(
      "ffmpeg -v error -y -stream_loop {} -framerate {} -i '{}/cycle-%04d.png' -vf 'pad={}:{}:(ow-iw)/2:(oh-ih)/2:gray' "
      "-c:v libx264 -pix_fmt yuv420p -movflags +faststart '{}'",
      seconds * fps / cycle_frames - 1, fps, folder.string(), footage.width, footage.height, path.string());
  if (std::system(command.c_str()) != 0) return {};
  return path.string();
}

// fps over the wall-clock time, and cpu_fps over this process's processor time (the tracker and
// the decoder run on one thread), which a machine shared with other work leaves unchanged.
void report(benchmark::State& state, long long frames, std::clock_t cpu) {
  state.counters["frames"] = double(frames);
  state.counters["fps"] = benchmark::Counter(double(frames), benchmark::Counter::kIsRate);
  state.counters["cpu_fps"] = double(frames) / (double(cpu) / CLOCKS_PER_SEC);
}

void decode_only(benchmark::State& state) {
  const std::string path = video(10);
  if (path.empty()) return state.SkipWithError("the ffmpeg command is not installed");
  long long frames = 0;
  const std::clock_t start = std::clock();
  for (auto _ : state) {
    VideoReader reader(path);
    VideoFrame frame;
    while (reader.next(frame)) ++frames;
  }
  report(state, frames, std::clock() - start);
}

// range(0): FaceTrackerOptions::detect_every (1: the whole frame every frame; 0: tracking);
// range(1): 0 the 640x480 video, 1 the 1920x1080 one; range(2): 1 the optical-flow refinement
// (the default), 0 without.
void track(benchmark::State& state) {
  const std::string path = video(10, state.range(1) ? full_hd : vga);
  if (path.empty()) return state.SkipWithError("the ffmpeg command is not installed");
  FaceTrackerOptions options;
  options.detect_every = int(state.range(0));
  options.flow = state.range(2) != 0;
  long long frames = 0, found = 0;
  double widths = 0;
  const std::clock_t start = std::clock();
  for (auto _ : state) {
    VideoTrack track(path, options);
    TrackedFace face;
    while (track.next(face)) {
      ++frames;
      if (face.success) ++found, widths += face.box.width();
    }
  }
  report(state, frames, std::clock() - start);
  state.counters["found"] = double(found);
  state.counters["face_px"] = found > 0 ? widths / double(found) : 0;
}

// The peak resident memory of tracking a video, in a fresh process (--track-rss FILE).
void track_peak_memory(benchmark::State& state) {
  const std::string path = video(int(state.range(0)));
  if (path.empty()) return state.SkipWithError("the ffmpeg command is not installed");
  double peak_kib = 0;
  for (auto _ : state)
    if ((peak_kib = bench::child_peak_kib("--track-rss", path)) < 0) state.SkipWithError("measuring child failed");
  state.counters["peak_rss_KiB"] = peak_kib;
  state.counters["seconds"] = double(state.range(0));
}

int measure_track_rss(const char* path) { return bench::print_peak(track_video_to_csv(path, "/dev/null").frames); }

}  // namespace

BENCHMARK(decode_only)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(track)
    ->Args({0, 0, 1})
    ->Args({0, 0, 0})
    ->Args({1, 0, 1})
    ->Args({0, 1, 1})
    ->Args({0, 1, 0})
    ->Args({1, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(track_peak_memory)->Arg(10)->Arg(60)->Iterations(1)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--track-rss") == 0) return measure_track_rss(argv[2]);
  return bench::run_benchmarks(argc, argv);
}
