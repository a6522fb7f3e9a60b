// Track ids for detections that come without the renderer's instance ids (learned
// perception): a detection continues the track of its category whose remembered world
// position is nearest, within a gate that widens with distance (monocular depth errors grow
// with it); otherwise it starts a track of its own. Odometry places every detection in the
// world frame, so a track survives turning away and back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/agent/pose.h"
#include "core/perception/detection.h"

namespace cogddn::core {

struct TrackGate {
  double base_m = 0.5;              // the gate at the camera
  double per_metre = 0.15;          // and its growth with the detection's distance
  double position_smoothing = 0.5;  // a matched track moves this share toward the detection
};

class DetectionTracker {
 public:
  explicit DetectionTracker(TrackGate gate = {}) : gate_(gate) {}

  void reset();
  // Sets `instance_id` of each detection (1, 2, ... per episode); each track takes at most one
  // detection of a frame, the nearest pairs first.
  void assign(std::vector<Detection>& detections, const Pose& pose, double camera_height_m);

  size_t tracks() const { return tracks_.size(); }

 private:
  struct Track {
    uint32_t id = 0;
    std::string category;
    Vec3 world;
  };
  TrackGate gate_;
  std::vector<Track> tracks_;
  uint32_t next_id_ = 1;
};

}  // namespace cogddn::core
