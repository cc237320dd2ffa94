#include "fapkit/conversion/convert.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fapkit/conversion/fap_geometry.hpp"

namespace fapkit {

namespace {

std::size_t at(int index) { return static_cast<std::size_t>(index); }

// The model-space unit vector of a translation FAP's positive direction, in the frontal plane.
Vec2 frontal_direction(const FapInfo& info) {
  double sign = info.sign;
  return info.axis == Axis::x ? Vec2{sign, 0} : Vec2{0, sign};
}

double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }

bool usable_face_point(const Face& face, int point) { return face.points[at(point)].has_value(); }

}  // namespace

std::vector<int> representable_faps(const Face& face, const RegionSet& regions) {
  std::vector<int> faps;
  for (int fap : in_plane_faps(face)) {
    int point = feature_point_index(fap_info(fap).feature_points.front());
    if (regions.owner(point) > 0) faps.push_back(fap);
  }
  return faps;
}

FapToFdtConverter::FapToFdtConverter(const Face& face, const RegionSet& regions, ConvertOptions options)
    : regions_(regions),
      options_(options),
      pupils_(pupil_frame(face)),
      pupil_points_{feature_point_index("3.5"), feature_point_index("3.6")} {
  for (int point = 0; point < feature_point_count; ++point) {
    present_[at(point)] = usable_face_point(face, point);
    if (present_[at(point)]) neutral_[at(point)] = pupils_.forward(frontal(*face.points[at(point)]));
  }
  FapuDistances units = fapu(face);
  for (int fap : in_plane_faps(face)) {
    const FapInfo& info = fap_info(fap);
    int point = feature_point_index(info.feature_points.front());
    Vec2 model = frontal(*face.points[at(point)]);
    Vec2 step = units.unit(info.unit) * frontal_direction(info);
    steps_[at(fap)] = {point, pupils_.forward(model + step) - pupils_.forward(model)};
  }
  for (const Region& region : regions_.regions) {
    auto& candidates = candidates_[at(region.number - 1)];
    for (int point : region.owned)
      if (present_[at(point)]) candidates.push_back(point);
    if (options_.use_shared_points)
      for (int point : region.shared)
        if (present_[at(point)]) candidates.push_back(point);
    if (candidates.size() > 64) {
      throw InvalidArgument({}, "region " + std::to_string(region.number) + " has more than 64 points");
    }
  }
}

void FapToFdtConverter::targets(const FapFrame& frame, std::array<Vec2, feature_point_count>& moved) const {
  moved = neutral_;
  for (int fap = 3; fap <= fap_count; ++fap) {
    const Step& step = steps_[at(fap)];
    if (step.point < 0 || !frame.has(fap)) continue;
    moved[at(step.point)] = moved[at(step.point)] + frame.value(fap) * step.per_unit;
  }
}

std::array<bool, feature_point_count> FapToFdtConverter::observed(const FapFrame& frame) const {
  std::array<bool, feature_point_count> seen{};
  for (int fap = 3; fap <= fap_count; ++fap) {
    const Step& step = steps_[at(fap)];
    if (step.point >= 0 && frame.has(fap)) seen[at(step.point)] = true;
  }
  // In-plane FAPs never move the pupils, and the normalisation pins them: a shared pupil is
  // a known fixed point in every frame.
  for (int pupil : pupil_points_) seen[at(pupil)] = true;
  return seen;
}

const QuadraticFitter& FapToFdtConverter::fitter(int region, std::uint64_t observed_key,
                                                 std::span<const int> points) const {
  auto& last = last_[at(region - 1)];
  if (last.second && last.first == observed_key) return *last.second;
  auto& cache = fitters_[at(region - 1)];
  auto found = cache.find(observed_key);
  if (found == cache.end()) {
    std::vector<Vec2> sources;
    sources.reserve(points.size());
    for (int point : points) sources.push_back(neutral_[at(point)]);
    found = cache.emplace(observed_key, QuadraticFitter(sources, options_.fit)).first;
  }
  last = {observed_key, &found->second};
  return found->second;
}

template <class Visit>
void FapToFdtConverter::fit_regions(const FapFrame& frame, Visit&& visit) const {
  std::array<Vec2, feature_point_count> moved;
  targets(frame, moved);
  const auto seen = observed(frame);
  std::array<int, 64> points;
  std::array<Vec2, 64> goal;
  for (int region = 1; region <= region_count; ++region) {
    // The fit takes the region's observed candidates; the key names that subset for the cache.
    std::size_t count = 0;
    std::uint64_t key = 0;
    const auto& candidates = candidates_[at(region - 1)];
    for (std::size_t position = 0; position < candidates.size(); ++position) {
      int point = candidates[position];
      if (!seen[at(point)]) continue;
      key |= std::uint64_t{1} << position;
      points[count] = point;
      goal[count++] = moved[at(point)];
    }
    visit(region, fitter(region, key, {points.data(), count}), std::span<const Vec2>(goal.data(), count));
  }
}

FrameFdt FapToFdtConverter::convert(const FapFrame& frame) const {
  FrameFdt result;
  fit_regions(frame, [&](int region, const QuadraticFitter& fitter, std::span<const Vec2> goal) {
    FitResult fit = fitter.fit(goal);
    result.table.region(region) = fit.map;
    result.report[at(region - 1)] = {region, fit.points, fit.rank, fit.condition, fit.rms_residual, fit.model,
                                     fit.bounded};
  });
  return result;
}

Fdt FapToFdtConverter::convert_table(const FapFrame& frame) const {
  Fdt table;
  fit_regions(frame, [&](int region, const QuadraticFitter& fitter, std::span<const Vec2> goal) {
    table.region(region) = fitter.solve(goal);
  });
  return table;
}

double FapToFdtConverter::displacement(const FapFrame& frame) const {
  std::array<Vec2, feature_point_count> moved;
  targets(frame, moved);
  double sum = 0;
  for (int point = 0; point < feature_point_count; ++point) {
    Vec2 delta = moved[at(point)] - neutral_[at(point)];
    sum += dot(delta, delta);
  }
  return std::sqrt(sum);
}

std::optional<std::size_t> apex_frame(const FapStream& stream, const FapToFdtConverter& converter) {
  std::optional<std::size_t> apex;
  double largest = -1;
  for (std::size_t index = 0; index < stream.frames.size(); ++index) {
    double size = converter.displacement(stream.frames[index]);
    if (size > largest) {
      largest = size;
      apex = index;
    }
  }
  return apex;
}

namespace {
double median(std::vector<double>& values) {
  std::sort(values.begin(), values.end());
  std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}
}  // namespace

Plateau plateau_frame(const FapStream& stream, const FapToFdtConverter& converter, double fraction) {
  auto apex = apex_frame(stream, converter);
  if (!apex) throw InvalidArgument({stream.header.name}, "the stream has no frames");
  std::vector<double> sizes;
  sizes.reserve(stream.frames.size());
  for (const auto& frame : stream.frames) sizes.push_back(converter.displacement(frame));
  double threshold = fraction * sizes[*apex];
  Plateau plateau{*apex, *apex, *apex, {}};
  while (plateau.first > 0 && sizes[plateau.first - 1] >= threshold) --plateau.first;
  while (plateau.last + 1 < sizes.size() && sizes[plateau.last + 1] >= threshold) ++plateau.last;

  plateau.median.number = stream.frames[*apex].number;
  std::vector<double> values;
  for (int fap = 3; fap <= fap_count; ++fap) {
    values.clear();
    for (std::size_t index = plateau.first; index <= plateau.last; ++index)
      if (stream.frames[index].has(fap)) values.push_back(stream.frames[index].value(fap));
    if (!values.empty()) plateau.median.set(fap, median(values));
  }
  return plateau;
}

FapFrame select_frame(const FapStream& stream, const FapToFdtConverter& converter, FrameChoice choice,
                      std::size_t frame_index) {
  if (stream.frames.empty()) throw InvalidArgument({stream.header.name}, "the stream has no frames");
  switch (choice) {
    case FrameChoice::apex:
      return stream.frames[*apex_frame(stream, converter)];
    case FrameChoice::plateau:
      return plateau_frame(stream, converter).median;
    case FrameChoice::index:
      break;
  }
  if (frame_index >= stream.frames.size()) {
    throw InvalidArgument({stream.header.name}, "frame " + std::to_string(frame_index) + " is past the last frame (" +
                                                    std::to_string(stream.frames.size() - 1) + ")");
  }
  return stream.frames[frame_index];
}

FdtToFapConverter::FdtToFapConverter(const Face& face, const RegionSet& regions) {
  PupilFrame pupils = pupil_frame(face);
  FapuDistances units = fapu(face);
  for (int fap : representable_faps(face, regions)) {
    const FapInfo& info = fap_info(fap);
    int point = feature_point_index(info.feature_points.front());
    Vec2 model = frontal(*face.points[at(point)]);
    // A normalised displacement d moves the model point by inverse(p + d) - inverse(p), a
    // rotation and scale of d; the FAP reads its component along the FAP's direction.
    Vec2 origin = pupils.inverse({0, 0});
    Vec2 along_x = pupils.inverse({1, 0}) - origin;
    Vec2 along_y = pupils.inverse({0, 1}) - origin;
    Vec2 direction = (1 / units.unit(info.unit)) * frontal_direction(info);
    targets_.push_back({fap, regions.owner(point), pupils.forward(model), {dot(along_x, direction), dot(along_y, direction)}});
  }
}

FapFrame FdtToFapConverter::convert(const Fdt& table) const {
  FapFrame frame;
  for (const Target& target : targets_)
    frame.set(target.fap, dot(table.region(target.region).displacement(target.neutral), target.weight));
  return frame;
}

FapFrame fdt_to_faps(const Fdt& table, const Face& face, const RegionSet& regions) {
  return FdtToFapConverter(face, regions).convert(table);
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

FapStream animate_fdt(const Fdt& table, const Face& face, const RegionSet& regions, const AnimationOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    throw InvalidArgument({}, "fps must be a positive number");
  if (!(options.onset >= 0 && options.hold >= 0 && options.offset >= 0))
    throw InvalidArgument({}, "onset, hold and offset must be non-negative seconds");
  if (!std::isfinite(options.intensity)) throw InvalidArgument({}, "intensity must be a finite number");
  double duration = options.onset + options.hold + options.offset;
  if (!std::isfinite(duration) || duration * options.fps > 1e8)
    throw InvalidArgument({}, "the animation would be longer than 10^8 frames");

  FapFrame apex = fdt_to_faps(table, face, regions);
  FapStream stream;
  stream.header.present = true;
  stream.header.name = table.expression.empty() ? "fdt2fap" : table.expression;
  stream.header.fps = options.fps;
  auto last = static_cast<long long>(std::llround(duration * options.fps));
  stream.frames.reserve(static_cast<std::size_t>(last + 1));
  for (long long index = 0; index <= last; ++index) {
    double weight = envelope(options, static_cast<double>(index) / options.fps) * options.intensity;
    FapFrame frame;
    frame.number = index;
    for (int fap = 3; fap <= fap_count; ++fap) {
      if (!apex.has(fap)) continue;
      double value = std::round(weight * apex.value(fap));
      if (!fap_info(fap).bidirectional && value < 0) value = 0;
      frame.set(fap, value + 0.0);  // + 0.0 turns -0 into 0
    }
    stream.frames.push_back(frame);
  }
  stream.header.declared_frames = last + 1;
  return stream;
}

RoundTrip round_trip(const FapFrame& frame, const FapToFdtConverter& converter, const Face& face,
                     const RegionSet& regions) {
  RoundTrip trip;
  trip.fdt = converter.convert(frame);
  FapFrame result = fdt_to_faps(trip.fdt.table, face, regions);
  std::array<double, region_count> error_sum{}, original_sum{};
  double error_total = 0, original_total = 0;
  for (int fap : representable_faps(face, regions)) {
    if (!frame.has(fap)) continue;
    RoundTripRow row{fap, frame.value(fap), std::round(result.value(fap)) + 0.0};
    trip.rows.push_back(row);
    int region = regions.owner(feature_point_index(fap_info(fap).feature_points.front()));
    error_sum[at(region - 1)] += row.error() * row.error();
    original_sum[at(region - 1)] += row.original * row.original;
    error_total += row.error() * row.error();
    original_total += row.original * row.original;
  }
  if (!trip.rows.empty()) {
    trip.rms_error = std::sqrt(error_total / static_cast<double>(trip.rows.size()));
    trip.rms_original = std::sqrt(original_total / static_cast<double>(trip.rows.size()));
  }
  for (std::size_t k = 0; k < region_count; ++k)
    trip.region_relative_error[k] = original_sum[k] > 0 ? std::sqrt(error_sum[k] / original_sum[k]) : 0;
  return trip;
}

FdtDifference compare_fdt(const Fdt& a, const Fdt& b, const Face& face, const RegionSet& regions,
                          bool fap_points_only) {
  PupilFrame pupils = pupil_frame(face);
  FdtDifference difference;
  double total = 0;
  std::size_t total_points = 0;
  for (const Region& region : regions.regions) {
    double sum = 0;
    std::size_t points = 0;
    for (int point : region.owned) {
      if (!usable_face_point(face, point)) continue;
      const auto& faps = feature_point_table()[at(point)].faps;
      if (fap_points_only && std::none_of(faps.begin(), faps.end(), is_in_plane)) continue;
      Vec2 neutral = pupils.forward(frontal(*face.points[at(point)]));
      Vec2 gap = a.region(region.number).apply(neutral) - b.region(region.number).apply(neutral);
      sum += dot(gap, gap);
      ++points;
    }
    difference.region_rms[at(region.number - 1)] = points ? std::sqrt(sum / static_cast<double>(points)) : 0;
    total += sum;
    total_points += points;
  }
  difference.rms = total_points ? std::sqrt(total / static_cast<double>(total_points)) : 0;
  difference.points = total_points;
  return difference;
}

FapFrame mirrored(const FapFrame& frame) {
  FapFrame mirror;
  mirror.number = frame.number;
  mirror.viseme = frame.viseme;
  mirror.expression = frame.expression;
  for (int fap = 1; fap <= fap_count; ++fap) {
    if (!frame.has(fap)) continue;
    const FapInfo& info = fap_info(fap);
    int twin = info.mirror ? info.mirror : fap;
    const FapInfo& twin_info = fap_info(twin);
    // x -> -x flips a displacement's x component; a rotation's axial vector keeps its x
    // component and flips y and z. Each FAP's sign then says how its twin reads that.
    double factor = 1;
    if (info.sign != 0 && twin_info.sign != 0) {
      bool flips = info.motion == Motion::rotation ? info.axis != Axis::x : info.axis == Axis::x;
      factor = info.sign * twin_info.sign * (flips ? -1 : 1);
    }
    mirror.set(twin, factor * frame.value(fap) + 0.0);
  }
  return mirror;
}

}  // namespace fapkit
