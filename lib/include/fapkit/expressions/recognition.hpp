#pragma once
// Which expression of a library an input shows (docs/recognition.md).
//
// Everything is compared where FDTs carry signal: the positions they give a face's points
// (the parameters themselves are nearly uncorrelated between subjects of one expression). An
// input (a FAP frame, an FDT) and each library table become point motions on one prepared
// face: the displacement of every point a region owns, in the pupil frame, and which of those
// points each side knows. Intensity is factored out: the table's motion is scaled by the s >= 0
// that brings it closest to the input's (least squares over the points both know), so an
// expression at half intensity is still that expression, with s = 0.5. The distance is what
// is left, relative to the input's own motion: |u - s v| / |u|, 0 for a perfect match, 1 when
// the table explains none of it (norms weighted per region, see PointWeights).
#include <bitset>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/core/enum_names.hpp"
#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fap_to_fdt.hpp"
#include "fapkit/conversion/frame_choice.hpp"
#include "fapkit/expressions/library.hpp"
#include "fapkit/model/point_alignment.hpp"
#include "fapkit/streams/fap_reader.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

// Where an input or a table moves the points that regions own, and which of them it knows.
struct PointMotion {
  RigPoints displacement{};  // normalised units; zero where unknown
  std::bitset<feature_point_count> known;

  // The largest displacement of a known point (0 when none is known).
  double largest() const;
  // The root mean square displacement over the known points that are also in `on`.
  double rms(const std::bitset<feature_point_count>& on) const;
};

// The owned points of the rig that an in-plane FAP moves: the points a FAP stream can carry.
std::bitset<feature_point_count> fap_carried_points(const FaceRig& rig);

// The owned points of the rig that a table's fit saw: with points="fap", those an in-plane FAP
// moves (elsewhere its maps extrapolate); otherwise all of them.
std::bitset<feature_point_count> known_points(const FaceRig& rig, const Fdt& table);
// A table's motion. It knows its known_points.
PointMotion table_motion(const FaceRig& rig, const Fdt& table);
// A frame's motion, exactly as its in-plane FAPs move the rig's points (no fit): it knows the
// owned points that a FAP present in the frame moves (observable_points).
PointMotion frame_motion(const FaceRig& rig, const FapFrame& frame);

struct IntensityFit {
  double distance = 1;   // |u - s v| / |u| over the common points
  double intensity = 0;  // s >= 0: the table's motion times s is nearest the input's
  std::size_t points = 0;  // points both know
  // What the residual says of measurement noise: sigma^2, the per-coordinate variance of noise
  // whose median point residual is the median of |u - s v| over the points (robust: a region the
  // table misses moves the median little), as a share of the input's weighted energy |u|^2
  // (the energy such noise leaves at every point, 2 sigma^2 times the weights' sum).
  double noise_share = 0;
  // Whether the table's motion stands out of the noise (the measured noise where
  // fit_weighted_intensity is given it, else the residual's): the input's projection on it, in
  // the metric of that noise (the test that sees it best in such noise), is at least
  // significant_z standard deviations of the noise's projection (`deviations` of them; standard
  // normal where the input is that noise alone; 0 where the noise is none).
  bool significant = true;
  double deviations = 0;
};

// A table's motion is in the input when its projection stands this many noise deviations out:
// one-sided, for Gaussian noise of known size once in 30,000 for one table; a noise measured on
// 11 rigid landmarks (18 degrees of freedom) is itself uncertain, which makes it once in about
// 2,400. On the synthetic population (docs/recognition.md) 1 of 210 neutral pairs is named at 4
// (0.6 expected over its 7 tables).
inline constexpr double significant_z = 4;
// The noise a residual may hold, in multiples of what its median says: the median of some
// dozens of points is known to about a fifth, and real trackers' noise is not Gaussian.
inline constexpr double noise_allowance = 2;
// The spread assumed for a table that says nothing of its sources' distances (a user's or a
// trained library): the distance the limit had before tables knew theirs.
inline constexpr double default_spread = 0.9;

// The spread of a table: how far its sources' displays lie from it (FdtSource::distance), their
// median: half the sources lie within it, and a source that its expression's other sources
// contradict everywhere does not set it alone; default_spread when no source says.
double table_spread(const Fdt& table);
// The distance above which an input that `fit` compared with a table of that spread is not the
// table's expression: a display of the expression lies within the spread of it, and noise of the
// residual's size on top (limit^2 = rho^2 (1 - distance^2) + noise_allowance * noise_share with
// rho = spread / sqrt(1 - spread^2), the deviation that puts a display at the spread). Noise-free,
// exactly the spread. Below 0 (always unknown) when the table's part is not significant.
double unknown_limit(const IntensityFit& fit, double spread);
// How the points count in a distance. per_region: each point weighs 1 / (the number of points
// of its region that both sides know), so that every region the paper fits counts once and the
// lips' sixteen points do not outvote the brows' six. per_point: every point counts once.
enum class PointWeights { per_region, per_point };
inline constexpr EnumName<PointWeights> point_weights_names[] = {{PointWeights::per_region, "per_region"},
                                                                 {PointWeights::per_point, "per_point"}};
constexpr std::span<const EnumName<PointWeights>> enum_names(PointWeights) { return point_weights_names; }

IntensityFit fit_intensity(const FaceRig& rig, const PointMotion& input, const PointMotion& table,
                           PointWeights weights = PointWeights::per_region);

// Each point's weight when every region counts once (PointWeights::per_region): one over the
// number of the points in its region; `point_regions` holds each point's region.
std::vector<double> region_weights(std::span<const int> point_regions);

// One point of a comparison: the input's and the table's displacement, and the point's weight;
// for the significance test against a measured noise, where the point is (in the frame the
// noise's alignment is in) and its share of that noise's variance (1 / k for the mean of k
// landmarks).
struct WeightedMotion {
  Vec2 input, table;
  double weight = 1;
  Vec2 at{};
  double variance_share = 1;
};
// The intensity fit over the points (fit_intensity and fit_landmark_intensity weigh them).
// `noise`: the input's measurement noise where something else measured it (a landmark pair's
// rigid landmarks), with the error of the alignment that put its sets in one frame: the
// significance test then weighs the points by that noise (generalised least squares: a part of
// the table's motion that the alignment's error could make counts less) instead of taking the
// residual's median, which also holds how a display differs from the table and so stays the
// noise_share, the limit's allowance (unknown_limit).
IntensityFit fit_weighted_intensity(std::span<const WeightedMotion> points, const std::optional<AlignedNoise>& noise = {});
// The same with the weights `weights` gives the points of `point_regions` (each point's region).
IntensityFit fit_weighted_intensity(std::vector<WeightedMotion> points, std::span<const int> point_regions,
                                    PointWeights weights, const std::optional<AlignedNoise>& noise = {});

// The same distance between feature vectors (a discriminant's features, action units): for the
// input x and the reference m, |x - s m| / |x| at the best s >= 0, summed term by term as
// fit_weighted_intensity does; distance 1 and scale 0 for x = 0.
struct ScaledMatch {
  double distance = 1;
  double scale = 0;
};
ScaledMatch scaled_match(std::span<const double> input, std::span<const double> reference);

struct ClassifyOptions {
  PointWeights weights = PointWeights::per_region;
  // An input whose known points all move less than this (normalised units: 1 = half the
  // pupil distance, so 0.02 is 0.63 mm on the built-in face) is neutral.
  double neutral_threshold = 0.02;
  // An input is unknown (the library has no expression for it) when its nearest table leaves
  // more of its motion unexplained than that table's own limit (ExpressionMatch::limit: the
  // table's spread and the input's noise, unknown_limit), or, when given, than this one fixed
  // distance for every table.
  std::optional<double> unknown_above{};
};

struct ExpressionMatch {
  std::string expression;
  double distance = 1;
  double intensity = 0;
  std::size_t points = 0;
  // The distance above which the input is not this expression (unknown_limit); a classifier
  // that knows no spread leaves the fixed default.
  double limit = default_spread;
};

// Distances this close (absolute) are equal: a tie, which no name order resolves.
inline constexpr double tie_tolerance = 1e-9;

struct Classification {
  bool neutral = false;
  bool unknown = false;  // not neutral, and the nearest distance is above its limit (ClassifyOptions::unknown_above)
  double motion = 0;  // PointMotion::largest of the input
  std::vector<ExpressionMatch> ranking;  // nearest first; equal distances in name order (see tied)
  // The second-nearest distance less the nearest (0 with fewer than two tables).
  double margin() const;
  // How many tables share the nearest distance (within tie_tolerance): 1 when one is nearest,
  // 0 with no table. With 2 or more the input is a tie between ranking[0..tied()).
  std::size_t tied() const;
  // What the input shows: "neutral", "unknown", the nearest expression, or for a tie the tied
  // expressions joined by '|' ("anger|fear").
  std::string verdict() const;
};

// Sorts `matches` nearest first (name order among equal distances, for a stable listing) and
// tells neutral (motion below options.neutral_threshold) and unknown.
Classification ranked_classification(std::vector<ExpressionMatch> matches, double motion, const ClassifyOptions& options);

// Prepares every table's motion once; classify() is then a few dot products per table.
class ExpressionClassifier {
 public:
  ExpressionClassifier(const ExpressionLibrary& library, FaceRig rig, ClassifyOptions options = {});

  Classification classify(const PointMotion& input) const;
  Classification classify(const FapFrame& frame) const { return classify(frame_motion(rig_, frame)); }
  Classification classify(const Fdt& table) const { return classify(table_motion(rig_, table)); }

  const FaceRig& rig() const { return rig_; }
  const ClassifyOptions& options() const { return options_; }

 private:
  FaceRig rig_;
  ClassifyOptions options_;
  struct Table {
    std::string name;
    PointMotion motion;
    double spread = default_spread;
  };
  std::vector<Table> tables_;
};

// The plateau that recognition and the library take from a stream: the frames around the
// apex with at least half its motion (the peak's full width at half maximum). An expression
// is held while speech moves the mouth over it; at 80% of the apex the run shrinks to the few
// frames where the jaw opens widest, at half it spans the held expression and its per-FAP
// median keeps the expression rather than one syllable.
inline constexpr PlateauOptions expression_plateau{.fraction = 0.5};

struct SegmentOptions {
  double threshold = ClassifyOptions{}.neutral_threshold;  // motion that starts a segment
  std::size_t min_frames = 5;  // shorter runs are blinks and twitches, not expressions
  PlateauOptions plateau = expression_plateau;
};

// A run of consecutive frames whose motion (PointMotion::largest) is at least the threshold,
// and its plateau. Indices count frames from 0.
struct Segment {
  std::size_t first = 0, last = 0;
  Plateau plateau;
};

// Finds segments in one pass over a stream read a frame at a time: the frames of a segment go
// into a PlateauFinder (bounded memory), and each segment is handed to `visit` when it ends.
class SegmentFinder {
 public:
  using Visit = std::function<void(const Segment&)>;
  SegmentFinder(const FapToFdtConverter& converter, SegmentOptions options, Visit visit);
  void add(const FapFrame& frame);
  // Ends the segment still open at the end of the stream.
  void finish();

 private:
  void close();
  const FapToFdtConverter* converter_;
  SegmentOptions options_;
  Visit visit_;
  std::size_t frames_ = 0, first_ = 0;
  std::optional<PlateauFinder> open_;
};

// What a stream shows, read in one pass: its plateau, or each of its segments.
struct StreamMatch {
  enum class Part {
    plateau,     // the stream's expression_plateau around its apex
    segment,     // a segment's plateau
    no_segment,  // a stream with no segment: its apex, classified but called neutral
  };
  Part part = Part::plateau;
  std::size_t first = 0, last = 0;  // the frames (from 0) of the plateau or the segment; the apex twice
  Plateau plateau;                  // the frames the classification took (not for no_segment)
  long long apex_number = 0;        // the frame number of the apex (plateau, no_segment)
  Classification result;
};

// The stream's expression_plateau, classified (`fapkit classify STREAM`). Throws what
// choose_frame throws.
StreamMatch classify_plateau(FapReader& reader, const ExpressionClassifier& classifier);
// Each segment's plateau in stream order (`fapkit classify --all`); a stream without a segment
// gives one no_segment match, none for an empty stream.
std::vector<StreamMatch> classify_segments(FapReader& reader, const ExpressionClassifier& classifier,
                                           const SegmentOptions& options = {});

// The same with any classifier of frames on the rig (classify --by aus).
using FrameClassifier = std::function<Classification(const FapFrame&)>;
StreamMatch classify_plateau(FapReader& reader, const FaceRig& rig, const FrameClassifier& classify);
std::vector<StreamMatch> classify_segments(FapReader& reader, const FaceRig& rig, const FrameClassifier& classify,
                                           const SegmentOptions& options = {});

}  // namespace fapkit
