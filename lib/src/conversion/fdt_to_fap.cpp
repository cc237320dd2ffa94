#include "fapkit/conversion/fdt_to_fap.hpp"

#include <cmath>
#include <numbers>

#include "fapkit/model/intensity.hpp"

namespace fapkit {

FdtToFapConverter::FdtToFapConverter(FaceRig rig) : rig_(std::move(rig)) {
  for (int fap : rig_.representable_faps()) {
    const FapStep& step = rig_.steps(fap).front();
    targets_.push_back({fap, step.point, (1 / dot(step.normalised, step.normalised)) * step.normalised});
  }
}

FapFrame FdtToFapConverter::convert(const Fdt& table) const {
  FapFrame frame;
  const RigMotion motion(rig_, table);
  for (const Target& target : targets_) frame.set(target.fap, dot(motion(target.point), target.weight));
  return frame;
}

double realisable_value(int fap, double value) {
  return !fap_info(fap).bidirectional && value < 0 ? 0.0 : value;
}

double envelope(const AnimationOptions& options, double t) {
  auto rise = [](double s) { return 0.5 - 0.5 * std::cos(std::numbers::pi * s); };
  if (t < 0) return 0;
  if (t < options.onset) return rise(t / options.onset);
  t -= options.onset;
  if (t <= options.hold) return 1;
  t -= options.hold;
  if (t < options.offset) return rise(1 - t / options.offset);
  return 0;
}

void check_animation_options(const AnimationOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    throw InvalidArgument({}, "fps must be a positive number");
  if (!(options.onset >= 0 && options.hold >= 0 && options.offset >= 0) ||
      !std::isfinite(options.onset + options.hold + options.offset))
    throw InvalidArgument({}, "onset, hold and offset must be non-negative seconds");
  check_intensity(options.intensity);
}

FapFrame weighted_faps(std::span<const WeightedFaps> parts, FapFrame base) {
  FapFrame sum = std::move(base);
  for (const WeightedFaps& part : parts)
    for (int fap = 3; fap <= fap_count; ++fap)
      if (part.faps->has(fap)) sum.set(fap, sum.value(fap) + part.weight * part.faps->value(fap));
  return sum;
}

void round_for_stream(FapFrame& frame) {
  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    frame.set(fap, realisable_value(fap, std::round(frame.value(fap))) + 0.0);  // + 0.0 turns -0 into 0
  }
}

FdtAnimation::FdtAnimation(const Fdt& table, const FdtToFapConverter& converter, const AnimationOptions& options)
    : options_(options) {
  check_animation_options(options);
  const double duration = options.onset + options.hold + options.offset;
  if (duration * options.fps > 1e8) throw InvalidArgument({}, "the animation would be longer than 10^8 frames");
  apex_ = converter.convert(table);
  header_.present = true;
  header_.name = table.expression.empty() ? "fdt2fap" : table.expression;
  header_.fps = options.fps;
  header_.declared_frames = std::llround(duration * options.fps) + 1;
}

bool FdtAnimation::next(FapFrame& frame) {
  if (next_ == frame_count()) return false;
  const WeightedFaps part{envelope(options_, static_cast<double>(next_) / options_.fps) * options_.intensity, &apex_};
  frame = weighted_faps({&part, 1});
  round_for_stream(frame);
  frame.number = next_++;
  return true;
}

FapStream animate_fdt(const Fdt& table, const FdtToFapConverter& converter, const AnimationOptions& options) {
  FdtAnimation animation(table, converter, options);
  FapStream stream;
  stream.header = animation.header();
  stream.frames.resize(static_cast<std::size_t>(animation.frame_count()));
  for (FapFrame& frame : stream.frames) animation.next(frame);
  return stream;
}

void animate_fdt_file(const std::string& input, const std::string& output, const FaceRig& rig,
                      const AnimationOptions& options, const WriteOptions& write, const CountedProgress& progress) {
  const Fdt table = read_fdt(input);
  FdtAnimation animation(table, FdtToFapConverter(rig), options);
  write_counted_frames(animation, output, animation.header(), write, progress);
}

}  // namespace fapkit
