#pragma once
// Every face of a video followed, each under its own identity (fapkit track --all-faces). Each
// face has a FaceTracker of its own (one detector shared), told where the others are so that it
// never takes their faces. New faces are looked for by a whole-frame search on the first frame
// and every `search_every` frames after; a face found there that no track holds starts a track
// with the next identity. A face the tracker loses (beyond FaceTrackerOptions::follow) ends its
// track: if it shows again, it is a new identity.
#include <memory>
#include <vector>

#include "fapkit/tracking/face_tracker.hpp"

namespace fapkit {

struct IdentifiedFace {
  int id = 0;  // from 0, in the order the faces were first found (largest first within a frame)
  TrackedFace face;
};

// How often the whole frame is searched for new faces when FaceTrackerOptions::detect_every is 0.
inline constexpr int default_new_face_search = 25;

class MultiFaceTracker {
 public:
  // Loads the model once (FaceDetector's errors); the options' detect_every, when set, is how
  // often new faces are looked for. Throws InvalidArgument as FaceTracker does.
  explicit MultiFaceTracker(const FaceTrackerOptions& options = {});
  // The faces of the next frame that are tracked, by identity; frames come in order.
  std::vector<IdentifiedFace> track(const Image& frame, long long index, double time);

 private:
  struct Track {
    int id = 0;
    FaceTracker tracker;
    FaceBox box;  // on the last frame
  };
  FaceTrackerOptions options_;
  std::shared_ptr<const FaceDetector> detector_;
  FaceTracker searcher_;  // the whole-frame search for new faces
  std::vector<Track> tracks_;
  int next_id_ = 0;
  long long frames_ = 0;
};

}  // namespace fapkit
