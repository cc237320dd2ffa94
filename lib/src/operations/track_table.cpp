#include "fapkit/operations/track_table.hpp"

#include "fapkit/faces/regions.hpp"
#include "fapkit/model/expression_name.hpp"

namespace fapkit {

TrackFdtOptions TrackTableRequest::fdt_options(const WarningSink& warnings) const {
  if (source.neutral_frame && source.neutral_file)
    throw InvalidRequest({}, "the neutral is a frame of the track or a file of its own, not both");
  TrackFdtOptions options;
  options.source = source;
  options.source.input = landmarks.input(regions ? load_regions(*regions) : default_regions(), warnings);
  options.fit = landmarks.fit;
  options.choice = choice;
  options.index = index;
  options.threads = jobs;
  return options;
}

TrackFdt track_table(const std::string& track, const TrackTableRequest& request, const WarningSink& warnings) {
  TrackFdt result = track_to_fdt(track, request.fdt_options(warnings));
  result.fdt.table.expression = request.expression.empty() ? expression_from_file(track) : request.expression;
  return result;
}

TrackInfo track_tables(const std::string& track, FdtSequenceWriter& writer, const TrackTableRequest& request,
                       const WarningSink& warnings) {
  return track_to_fdt_frames(track, writer, request.fdt_options(warnings));
}

}  // namespace fapkit
