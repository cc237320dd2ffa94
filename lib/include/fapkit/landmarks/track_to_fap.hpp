#pragma once
// A tracked landmark sequence to a FAP stream on a target face (fapkit track2fap).
//
// transfer (default): per frame, the FDT of neutral -> frame on the tracked subject (each
//   region fitted on its landmarks, landmark_fdt.hpp), applied to the target face
//   (FdtToFapConverter): expression transfer, the paper's claim. The FAPs set are those the
//   target's regions can give whose feature point the layout observes (a landmark or derived
//   point): elsewhere a region's map would be extrapolated beyond its landmarks (the 68 layout's
//   cheek regions hold only outline points, so on a tracked face with 0.2 mm of jitter the map
//   at the cheek centres 5.1 / 5.2 is off by a whole pupil distance and more).
// direct: FAP values straight from the displacements of the subject's own feature points (the
//   layout's feature-point landmarks and derived points), in the subject's own FAPU, measured
//   on its neutral set: what MPEG-4 encoders do. Only the FAPs of points the layout gives.
// Both: head rotation (FAPs 48-50) where the track has the pose, eye rotations relative to the
// head (23-26) where it has gaze; a frame without gaze holds the last eye values. Values are
// rounded; a unidirectional FAP's negative value becomes 0 and a value beyond a FAP's coding
// range is clamped to it (counted), so that the stream passes `fapkit validate --strict`.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fapkit/conversion/face_rig.hpp"
#include "fapkit/conversion/fdt_to_fap.hpp"
#include "fapkit/landmarks/landmark_fdt.hpp"
#include "fapkit/landmarks/track_source.hpp"
#include "fapkit/streams/fap_stream.hpp"

namespace fapkit {

enum class TrackRoute { transfer, direct };

// Frames of one subject (its neutral set) to FAP values on a target face.
class TrackToFap {
 public:
  // Throws ParseError when the neutral does not fit the layout; InvalidArgument for the direct
  // route when the neutral's feature points give no FAPU (a pupil or a FAPU point missing).
  TrackToFap(const LandmarkFrame& neutral, const LandmarkLayout& layout, FaceRig target, TrackRoute route,
             LandmarkFitOptions fit = {});

  // The frame's FAP values, unrounded and unclamped.
  FapFrame convert(const LandmarkFrame& frame) const;
  // The in-plane FAPs convert() sets, ascending.
  const std::vector<int>& in_plane_faps() const { return faps_; }
  const LandmarkFdtFitter& fitter() const { return fitter_; }

 private:
  LandmarkFdtFitter fitter_;
  FdtToFapConverter target_;
  TrackRoute route_;
  std::optional<FaceRig> subject_;  // direct: the neutral's feature points, in its pupil frame
  std::vector<int> faps_;
};

// Rounds, clamps unidirectional FAPs at 0 and every FAP to its coding range (range x quant step),
// and counts the values it changed beyond rounding.
class FapValueLimiter {
 public:
  void apply(FapFrame& frame);
  long long negative() const { return negative_; }  // unidirectional values below 0, set to 0
  long long beyond() const { return beyond_; }      // values beyond the coding range, clamped

 private:
  long long negative_ = 0, beyond_ = 0;
};

struct TrackFapOptions {
  TrackSourceOptions source;
  LandmarkFitOptions fit;
  TrackRoute route = TrackRoute::transfer;
  std::string name;  // the stream's header name; empty: the track's file stem
};

struct TrackFapSummary {
  TrackInfo track;  // its frames: those written
  std::vector<int> in_plane_faps;
  bool head = false, eyes = false;  // the stream carries FAPs 48-50 / 23-26
  long long negative = 0, beyond = 0;  // FapValueLimiter's counts
};

// The one track -> FAP pipeline, a frame at a time in constant memory: each landmark frame
// through TrackToFap, the eyes held where a frame has no gaze, FapValueLimiter; frames numbered
// 0..n-1. fapkit track2fap writes its frames to a file, the Python module fills arrays from it.
class TrackFapSource {
 public:
  // Gives the next landmark frame; false at the end.
  using LandmarkFrames = std::function<bool(LandmarkFrame&)>;

  // A track file read by TrackSource (its neutral, layout and rate). Throws as TrackSource and
  // TrackToFap do.
  TrackFapSource(const std::string& track, const FaceRig& target, const TrackFapOptions& options);
  // Frames from elsewhere (sets in memory), of one subject whose neutral is given.
  TrackFapSource(LandmarkFrames frames, const LandmarkFrame& neutral, const LandmarkLayout& layout, const FaceRig& target,
                 TrackRoute route, LandmarkFitOptions fit = {});
  ~TrackFapSource();
  TrackFapSource(const TrackFapSource&) = delete;
  TrackFapSource& operator=(const TrackFapSource&) = delete;

  // The next frame's FAP values, rounded and limited; false at the end.
  bool next(FapFrame& frame);
  // So far: the FAPs, rotations and limiter counts; for a track file its TrackInfo too.
  TrackFapSummary summary() const;
  // For a track file: the stream's header (its name or the file's stem, the track's rate).
  FapHeader header() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Streams the track into a FAP file (TrackFapSource's frames), whole or not at all. Throws
// ParseError, IoError, InvalidArgument as TrackSource and TrackToFap do.
TrackFapSummary track_to_fap(const std::string& track, const std::string& output, const FaceRig& target,
                             const TrackFapOptions& options);

}  // namespace fapkit
