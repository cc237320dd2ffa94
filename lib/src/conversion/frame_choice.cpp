#include "fapkit/conversion/frame_choice.hpp"

#include "core/median.hpp"

namespace fapkit {
namespace {

FrameChooser<FapFrame> fap_chooser(const FapToFdtConverter& converter, FrameChoice choice, std::size_t index,
                                   const PlateauOptions& plateau) {
  return {[&converter](const FapFrame& frame) { return converter.displacement(frame); }, median_fap_frame, choice,
          index, plateau};
}

}  // namespace

FapFrame median_fap_frame(const std::vector<const FapFrame*>& run, const FapFrame& apex) {
  FapFrame median;
  median.number = apex.number;
  std::vector<double> values;
  for (int fap = 3; fap <= fap_count; ++fap) {
    values.clear();
    for (const FapFrame* frame : run)
      if (frame->has(fap)) values.push_back(frame->value(fap));
    if (!values.empty()) median.set(fap, detail::median(values));
  }
  return median;
}

ChosenFrame choose_frame(FapReader& reader, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index, const PlateauOptions& plateau) {
  FrameChooser<FapFrame> chooser = fap_chooser(converter, choice, index, plateau);
  FapFrame frame;
  while (reader.next(frame)) chooser.add(frame);
  return chooser.result(reader.name());
}

ChosenFrame choose_frame(const FapStream& stream, const FapToFdtConverter& converter, FrameChoice choice,
                         std::size_t index, const PlateauOptions& plateau) {
  FrameChooser<FapFrame> chooser = fap_chooser(converter, choice, index, plateau);
  for (const FapFrame& frame : stream.frames) chooser.add(frame);
  return chooser.result(stream.header.name);
}

}  // namespace fapkit
