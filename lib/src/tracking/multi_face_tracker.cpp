#include "fapkit/tracking/multi_face_tracker.hpp"

#include <algorithm>

namespace fapkit {

MultiFaceTracker::MultiFaceTracker(const FaceTrackerOptions& options)
    : options_(options),
      detector_(std::make_shared<const FaceDetector>(options.model)),
      searcher_(options, detector_) {}

std::vector<IdentifiedFace> MultiFaceTracker::track(const Image& picture, long long index, double time) {
  Image converted;
  const Image& frame = picture.channels == 1 ? picture : (converted = to_grey(picture));
  std::vector<IdentifiedFace> faces;
  // Each face is kept from the others' boxes: those already placed on this frame, and those of
  // the last frame for the faces still to come.
  std::vector<FaceBox> taken;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    std::vector<FaceBox> others = taken;
    for (std::size_t later = k + 1; later < tracks_.size(); ++later) others.push_back(tracks_[later].box);
    TrackedFace face = tracks_[k].tracker.track(frame, index, time, {.elsewhere = others, .start = {}, .restart = false});
    if (!face.success) {
      tracks_[k].id = -1;  // lost: its track ends
      continue;
    }
    tracks_[k].box = face.box;
    taken.push_back(face.box);
    faces.push_back({tracks_[k].id, std::move(face)});
  }
  std::erase_if(tracks_, [](const Track& track) { return track.id < 0; });

  const int every = options_.detect_every > 0 ? options_.detect_every : default_new_face_search;
  if (frames_++ % every == 0)
    for (const FaceDetection& found : searcher_.sure_faces(frame)) {
      const FaceBox& box = found.box;
      // A face a track holds: its box centred in this one, or this one's centred in its box.
      const bool held = std::any_of(taken.begin(), taken.end(), [&](const FaceBox& held_box) {
        return held_box.contains(box.centre()) || box.contains(held_box.centre());
      });
      if (held) continue;
      Track track{next_id_, FaceTracker(options_, detector_), box};
      TrackedFace face = track.tracker.track(frame, index, time, {.elsewhere = taken, .start = found, .restart = false});
      if (!face.success) continue;
      ++next_id_;
      track.box = face.box;
      taken.push_back(face.box);
      faces.push_back({track.id, std::move(face)});
      tracks_.push_back(std::move(track));
    }
  return faces;
}

}  // namespace fapkit
