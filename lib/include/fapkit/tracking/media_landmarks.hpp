#pragma once
// Pictures and videos read as landmark files: the face tracker as the landmark readers'
// detector (LandmarkReadOptions::detector), so that every command and function that reads
// landmarks or tracks also takes a photograph (its largest face) or a video (tracked a frame at a
// time; frames without a face, or below the reader's min_confidence, are skipped as an OpenFace
// reader skips failed rows). Sets are 68 points of the ibug68 layout in fapkit's frame, numbered
// from 1 with the container's times for a video.
#include <string>
#include <vector>

#include "fapkit/landmarks/landmark_frame.hpp"
#include "fapkit/landmarks/landmark_reader.hpp"
#include "fapkit/tracking/face_detector.hpp"
#include "fapkit/tracking/face_tracker.hpp"

namespace fapkit {

// The detector for LandmarkReadOptions. The model is loaded when the first image or video is
// read: a machine without it fails only there.
LandmarkDetector face_tracker_detector(const FaceTrackerOptions& options = {});

// Detected points (pixels, y down) as a landmark set in fapkit's frame.
LandmarkFrame landmark_frame_of(const std::vector<Vec2>& pixels, const std::string& name, long long number = 0);

// The faces of an image with their landmarks, largest first; with `all` false only the largest.
// Faces smaller than the detector's window are searched on the image enlarged (up to twice).
// Throws ParseError ("no face found") when there is none.
std::vector<DetectedFace> detect_image_faces(const FaceDetector& detector, const Image& image, const std::string& name,
                                             bool all = false);

}  // namespace fapkit
