#include "fapkit/operations/track_table.hpp"

#include "fapkit/faces/regions.hpp"
#include "fapkit/model/expression_name.hpp"

namespace fapkit {
namespace {

RegionSet request_regions(const TrackTableRequest& request) {
  return request.regions ? load_regions(*request.regions) : default_regions();
}

}  // namespace

TrackFdtOptions TrackTableRequest::fdt_options(const RegionSet& regions, const WarningSink& warnings) const {
  if (neutral_frame && neutral_file)
    throw InvalidRequest({}, "the neutral is a frame of the track or a file of its own, not both");
  TrackFdtOptions options;
  options.source.input = landmarks.input(regions, warnings);
  options.source.neutral_frame = neutral_frame;
  options.source.neutral_file = neutral_file;
  options.source.fps = fps;
  options.fit = landmarks.fit;
  options.choice = choice;
  options.index = index;
  options.threads = jobs;
  return options;
}

TrackFdt track_table(const std::string& track, const TrackTableRequest& request, const WarningSink& warnings) {
  TrackFdt result = track_to_fdt(track, request.fdt_options(request_regions(request), warnings));
  result.fdt.table.expression = request.expression.empty() ? expression_from_file(track) : request.expression;
  return result;
}

TrackInfo track_tables(const std::string& track, FdtSequenceWriter& writer, const TrackTableRequest& request,
                       const WarningSink& warnings) {
  return track_to_fdt_frames(track, writer, request.fdt_options(request_regions(request), warnings));
}

}  // namespace fapkit
