#pragma once
// A table applied to a person's own landmarks: expression synthesis on a landmark set, as the
// follow-up papers deform a subject's neutral by an expression's table (recognition,
// caricatures). The set is normalised by its own pupils; each region landmark moves by its
// region's motion (region_transfer.hpp: the table is evaluated where it was fitted, the set's
// region landmarks named by landmark_name as the target), scaled by the intensity; landmarks in
// no region stay. The result is in the set's own frame.
#include <optional>
#include <vector>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/fdt.hpp"

namespace fapkit {

// Throws ParseError (at the set's place) when the set does not fit the layout
// (check_landmarks), InvalidArgument for an intensity check_intensity refuses.
LandmarkFrame apply_fdt(const Fdt& table, const LandmarkFrame& set, const LandmarkLayout& layout, double intensity = 1);

// What apply_fdt adds at intensity 1, in the set's pupil frame (normalised units), by landmark
// index; empty where the set has no point or the landmark is in no region. apply_fdt at
// intensity s moves landmark i to pupils.inverse(normalised + s * displacement[i]), so an
// intensity can be fitted to an observed motion by least squares over these. Throws as
// apply_fdt.
std::vector<std::optional<Vec2>> fdt_landmark_displacements(const Fdt& table, const LandmarkFrame& set,
                                                            const LandmarkLayout& layout);

}  // namespace fapkit
