#include "fapkit/expressions/action_unit_blend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fapkit/core/output_path.hpp"
#include "fapkit/faces/spec.hpp"
#include "fapkit/model/fold.hpp"
#include "fapkit/landmarks/track_time.hpp"
#include "fapkit/streams/fap_writer.hpp"

namespace fapkit {

namespace {
constexpr double fold_slack = 1e-4;
}  // namespace

ActionUnitBlender::ActionUnitBlender(const ExpressionLibrary& units, FaceRig target)
    : hulls_(region_hulls(target)), converter_(std::move(target)) {
  const FdtParameters identity = QuadraticMap::identity().parameters();
  for (const Fdt& table : units.tables()) {
    auto& delta = deltas_.emplace_back();
    for (int region = 1; region <= region_count; ++region) {
      const FdtParameters p = table.region(region).parameters();
      for (std::size_t k = 0; k < p.size(); ++k) delta[std::size_t(region - 1)][k] = p[k] - identity[k];
    }
  }
}

Fdt ActionUnitBlender::table(std::span<const double> intensities, int* unfolded_regions) const {
  if (intensities.size() != deltas_.size())
    throw InvalidArgument({}, fmt::format("{} intensities for {} action units", intensities.size(), deltas_.size()));
  for (double w : intensities)
    if (!(w >= 0) || !std::isfinite(w)) throw InvalidArgument({}, fmt::format("intensity {} is not a non-negative number", w));
  const FdtParameters identity = QuadraticMap::identity().parameters();
  Fdt sum;
  int unfolded = 0;
  for (int region = 1; region <= region_count; ++region) {
    FdtParameters p = identity;
    for (std::size_t unit = 0; unit < deltas_.size(); ++unit) {
      if (intensities[unit] == 0) continue;
      const FdtParameters& delta = deltas_[unit][std::size_t(region - 1)];
      for (std::size_t k = 0; k < p.size(); ++k) p[k] += intensities[unit] * delta[k];
    }
    QuadraticMap map = QuadraticMap::from_parameters(p);
    const auto& hull = hulls_[std::size_t(region - 1)];
    // The tables' parameters are rounded to 6 decimals, which moves a bound that holds exactly by
    // up to 1e-4: only a region below that is blended.
    if (min_jacobian(map, hull).value < library_min_jacobian - fold_slack) {
      map = map.blend(fold_free_intensity(map, hull, library_min_jacobian));
      ++unfolded;
    }
    sum.region(region) = map;
  }
  if (unfolded_regions) *unfolded_regions = unfolded;
  return sum;
}

BlendedFrame ActionUnitBlender::frame(std::span<const double> intensities) const {
  BlendedFrame result;
  result.faps = converter_.convert(table(intensities, &result.unfolded_regions));
  for (int fap = 3; fap <= fap_count; ++fap) {
    if (!result.faps.has(fap)) continue;
    const FapInfo& info = fap_info(fap);
    const double plausible = double(info.range) * info.quant_step;
    const double value = result.faps.value(fap);
    if (plausible > 0 && std::abs(value) > plausible) {
      result.faps.set(fap, std::copysign(std::floor(plausible), value));
      ++result.clamped_values;
    }
  }
  round_for_stream(result.faps);
  return result;
}

AuFileReport au_file_to_fap(const std::string& input, const std::string& output, const ActionUnitBlender& blender,
                            const AuFileOptions& options) {
  check_fap_output_path(output);
  if (blender.units() != library_action_unit_count)
    throw InvalidArgument({}, fmt::format("the blender has {} units, the AU reader gives {}", blender.units(),
                                          library_action_unit_count));
  AuIntensityReader reader(input, options.warnings);
  AuFileReport report;
  report.kind = reader.kind();
  // The first rows give the rate of a file with timestamps, as a landmark track's (track_rate).
  std::vector<AuIntensityFrame> first;
  for (AuIntensityFrame row; first.size() < timestamp_frames && reader.next(row);) first.push_back(row);
  if (options.fps) {
    report.fps = *options.fps;
  } else {
    std::vector<LandmarkFrame> times(first.size());
    for (std::size_t i = 0; i < first.size(); ++i)
      if (report.kind == AuCsvKind::openface) times[i].time = first[i].time;
    const TrackRate rate = track_rate(times);
    report.fps = rate.fps;
    if (report.kind == AuCsvKind::openface && !rate.from_timestamps && options.warnings)
      options.warnings({"W-AU-RATE", {input}, fmt::format("{}: written at {:g} fps", rate.note, rate.fps)});
  }
  if (!(report.fps > 0) || !std::isfinite(report.fps)) throw InvalidArgument({}, "fps must be a positive number");

  FapHeader header;
  header.present = true;
  header.name = std::filesystem::path(output).filename().string();
  header.fps = report.fps;
  FapWriter writer(output, header, {.dialect = FapOutputDialect::mpeg4, .keep_frame_numbers = false, .warnings = options.warnings});
  BlendedFrame last = blender.frame(std::vector<double>(blender.units(), 0.0));
  int first_held = 0;
  std::vector<double> intensities(blender.units());
  const auto write = [&](const AuIntensityFrame& row) {
    if (row.face) {
      std::copy_n(row.intensity.begin(), intensities.size(), intensities.begin());
      last = blender.frame(intensities);
      report.unfolded_frames += last.unfolded_regions > 0;
      report.clamped_values += last.clamped_values;
    } else if (report.held++ == 0) {
      first_held = row.line;
    }
    last.faps.number = report.frames++;
    writer.write(last.faps);
  };
  for (const AuIntensityFrame& row : first) write(row);
  for (AuIntensityFrame row; reader.next(row);) write(row);
  writer.finish();
  if (report.held > 0 && options.warnings)
    options.warnings({"W-AU-NO-FACE", {input, first_held, 0},
                      fmt::format("{} row{} without a face (success 0) hold the frame before", report.held,
                                  report.held == 1 ? "" : "s")});
  return report;
}

std::string au_file_summary(const AuFileReport& report, const std::string& input, const std::string& output) {
  return fmt::format("{}: {} frames at {:g} fps from {} action units ({}){}{}", output, report.frames, report.fps,
                     to_string(report.kind), input,
                     report.unfolded_frames ? fmt::format("; {} frames kept from folding", report.unfolded_frames) : "",
                     report.clamped_values ? fmt::format("; {} values held at their range", report.clamped_values) : "");
}

}  // namespace fapkit
