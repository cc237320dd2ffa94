#pragma once
// A landmark set read against its layout: the checks that make it usable, its pupils and
// pupil frame (the paper's normalisation), and the feature points it gives.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/faces/face.hpp"
#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/landmarks/layout.hpp"
#include "fapkit/model/normalize.hpp"
#include "fapkit/model/point_alignment.hpp"

namespace fapkit {

// A set whose point count no known layout has: the caller names a layout (a program says how).
class UnknownLayout : public ParseError {
 public:
  using ParseError::ParseError;
};

// The layout of a file: `requested` ("ibug68", "mediapipe478", "fp" or a layout file) when
// given; otherwise from the file: a feature-point CSV is "fp", other formats go by their point
// count (layout_for_count; 84, every feature point, is "fp", as `fapkit portrait` writes
// .pts). Throws UnknownLayout at `where` naming the counts it knows.
LandmarkLayout resolve_layout(const std::optional<std::string>& requested, LandmarkFormat format,
                              const LandmarkFrame& first, const RegionSet& regions = default_regions());

// Throws ParseError at frame.where when the set does not fit the layout or cannot be
// normalised: a point count the layout does not have ("ibug68 expects 68 points, the set has
// 67"), a dense layout's point missing, the landmarks a pupil needs missing, all points in one
// place, pupils that coincide, or a face upside down after normalisation (mouth and chin above
// the eyes: image coordinates read as y up, or the other way round).
void check_landmarks(const LandmarkFrame& frame, const LandmarkLayout& layout);

// The pupils the layout gives the set: [0] = 3.6 (the subject's right), [1] = 3.5. Throws
// ParseError at frame.where when the landmarks of every rule are missing.
std::array<Vec2, 2> landmark_pupils(const LandmarkFrame& frame, const LandmarkLayout& layout);
// PupilFrame(3.6, 3.5) of the set. Throws ParseError at frame.where when the pupils coincide.
PupilFrame landmark_pupil_frame(const LandmarkFrame& frame, const LandmarkLayout& layout);

// The frame that normalises `expressive` as PupilSource::aligned says: the neutral set's pupils
// carried onto the expressive set by the least-squares similarity from the neutral's rigid
// landmarks (LandmarkLayout::rigid) to the expressive's, over those both sets have; the
// expressive set's own pupil frame where they share fewer than two. Throws as
// landmark_pupil_frame.
PupilFrame aligned_pupil_frame(const LandmarkFrame& expressive, const LandmarkFrame& neutral, const LandmarkLayout& layout);
// The pair's landmark noise as its rigid landmarks show it: what the similarity of
// aligned_pupil_frame leaves of them, over its 2n - 4 degrees of freedom, is the variance per
// coordinate of a landmark's motion (both sets' noise); that similarity's own error is of the
// rigid landmarks' number and spread about their centre. All in the neutral's normalised units.
// None where the sets share fewer than three rigid landmarks. An expression that moves them makes
// the variance larger.
std::optional<AlignedNoise> rigid_landmark_noise(const LandmarkFrame& expressive, const LandmarkFrame& neutral,
                                                 const LandmarkLayout& layout);

// Values by landmark index (positions, displacements) as values by dense feature-point index:
// each landmark that is a feature point, and each derived point (the mean of its landmarks)
// where all of its landmarks have a value; empty elsewhere. The pupils are not among them.
std::vector<std::optional<Vec2>> feature_point_values(const std::vector<std::optional<Vec2>>& by_landmark,
                                                      const LandmarkLayout& layout);

// How many landmarks each feature point's value of feature_point_values is the mean of, by dense
// feature-point index: 1 for a feature-point landmark, a derived point's landmarks, 0 where the
// layout gives no value.
std::vector<std::size_t> feature_point_landmark_counts(const LandmarkLayout& layout);

// The feature points the set gives (its feature-point landmarks, derived points and pupils) as a
// face with z = 0, named `name` and located at the set's file.
Face landmark_face(const LandmarkFrame& frame, const LandmarkLayout& layout, const std::string& name = {});

}  // namespace fapkit
