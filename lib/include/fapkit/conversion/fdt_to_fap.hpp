#pragma once
// Facial Deformation Tables to FAP values on a prepared face, and animations of a table.
//
// Each region's map moves the region's owned points of the normalised neutral face
// (point_motion); each representable FAP reads its point's displacement along its step.
// FAPs a 2D model cannot give (depth, rotations) stay unmasked.
#include <span>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/model/fdt.hpp"
#include "fapkit/streams/counted_stream.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

// A FAP's value is linear in its point's normalised displacement d: value = d . step / |step|^2
// with the FAP's normalised step, so the weights come from the rig once and a table costs one
// map application per representable FAP. Thread-safe (no state changes after construction).
class FdtToFapConverter {
 public:
  explicit FdtToFapConverter(FaceRig rig);

  // The FAP values (unrounded) that the table gives: one per representable FAP.
  // Unidirectional FAPs (open_jaw, lift cheek) are not clamped here.
  FapFrame convert(const Fdt& table) const;

  const FaceRig& rig() const { return rig_; }

 private:
  struct Target {
    int fap = 0;
    int point = 0;
    Vec2 weight;  // FAP value per unit of normalised displacement
  };
  FaceRig rig_;
  std::vector<Target> targets_;
};

// A value a FAP can take: negative values of unidirectional FAPs (open_jaw, lift_cheek, ...)
// become 0, the end of their only direction; others pass unchanged.
double realisable_value(int fap, double value);

struct AnimationOptions {
  double fps = 25;
  double onset = 0.5;   // seconds from neutral to apex
  double hold = 1.0;    // seconds at the apex
  double offset = 0.5;  // seconds back to neutral
  double intensity = 1; // how much of the table (model/intensity.hpp): 0 neutral, 1 the table
};

// The envelope weight (0..1) at time t seconds: a raised-cosine onset, a hold, a
// raised-cosine offset.
double envelope(const AnimationOptions& options, double t);

// Throws InvalidArgument for fps <= 0 or not finite, negative durations or an intensity that
// check_intensity refuses (model/intensity.hpp), naming the option.
void check_animation_options(const AnimationOptions& options);

// A table's FAP values (FdtToFapConverter::convert) with the weight it takes in a frame.
struct WeightedFaps {
  double weight = 0;
  const FapFrame* faps = nullptr;
};
// base plus the weighted sum of the parts' values: every FAP 3..68 that base or a part sets,
// unrounded. Since a table's FAP values are linear in its displacements, this is the FAP frame
// of the blend P_identity + sum of weight x (P - P_identity): exactly linear in each weight.
// (A base of FdtToFapConverter::convert(Fdt{}), every FAP the converter gives at 0, keeps them
// all set where no part is.)
FapFrame weighted_faps(std::span<const WeightedFaps> parts, FapFrame base = {});
// Rounds every low-level value as a .fap file carries it; negative values of unidirectional
// FAPs (open_jaw, lift cheek) become 0.
void round_for_stream(FapFrame& frame);

// An animation of the table, a frame at a time in constant memory: round((onset + hold + offset)
// * fps) + 1 frames numbered from 0, each FAP value = round(envelope x intensity x apex value),
// which is exactly the FDT blended toward identity by that weight. Negative values of
// unidirectional FAPs become 0. The header (named after the table's expression) declares the
// exact count, so a writer told so streams it. Throws InvalidArgument as
// check_animation_options does, and for more than 10^8 frames.
class FdtAnimation {
 public:
  FdtAnimation(const Fdt& table, const FdtToFapConverter& converter, const AnimationOptions& options);
  const FapHeader& header() const { return header_; }
  long long frame_count() const { return *header_.declared_frames; }
  bool next(FapFrame& frame);

 private:
  AnimationOptions options_;
  FapFrame apex_;
  FapHeader header_;
  long long next_ = 0;
};

// The whole animation in memory.
FapStream animate_fdt(const Fdt& table, const FdtToFapConverter& converter, const AnimationOptions& options);

// The animation of the table file input (any FDT format) on the rig's face, written to the
// FAP stream output frame by frame (fapkit fdt2fap): its header declares the exact frame count.
void animate_fdt_file(const std::string& input, const std::string& output, const FaceRig& rig,
                      const AnimationOptions& options, const WriteOptions& write, const CountedProgress& progress = {});

}  // namespace fapkit
