#pragma once
// A table applied to a person's own landmarks: expression synthesis on a landmark set, as the
// follow-up papers deform a subject's neutral by an expression's table (recognition,
// caricatures). The set is normalised by its own pupils; each region landmark moves by its
// region's motion (region_transfer.hpp: the table is evaluated where it was fitted, the set's
// region landmarks named by landmark_name as the target), scaled by the intensity; landmarks in
// no region stay. The result is in the set's own frame.
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

// Throws ParseError (at the set's place) when the set does not fit the layout
// (check_landmarks), InvalidArgument for an intensity that is not finite.
LandmarkFrame apply_fdt(const Fdt& table, const LandmarkFrame& set, const LandmarkLayout& layout, double intensity = 1);

}  // namespace fapkit
