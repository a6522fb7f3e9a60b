// What the agent's camera delivers each step: RGB, metric depth and instance ids.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/agent/pose.h"

namespace cogddn::core {

// One rendered view. Row 0 is the top of the image.
struct Frame {
  int width = 0, height = 0;
  double fov_deg = 90.0;       // vertical field of view; pixels are square
  std::vector<uint8_t> rgb;    // width * height * 3
  std::vector<float> depth_m;  // distance along the optical axis, metres; +inf where empty
  std::vector<uint32_t> ids;   // instance id per pixel, 0 = nothing (sky)

  size_t pixel_count() const { return size_t(width) * size_t(height); }
  // focal length in pixels for the vertical field of view
  double focal_px() const;
};

// What kind of thing an instance id is.
enum class InstanceKind { Object, Wall, Floor, Ceiling, Door, Window };

// The simulator's label for an instance id (the semantic half of its segmentation).
struct InstanceLabel {
  uint32_t id = 0;
  InstanceKind kind = InstanceKind::Object;
  std::string category;   // object category ("Mug"), or "Wall", "Floor", ...
  std::string object_id;  // the house's id ("Mug|2|3"); empty for structure
};

// Everything the agent receives after a reset or an action.
struct Observation {
  int step = 0;  // 0 after reset, n after the n-th action
  Pose pose;     // odometry: exact, the simulator's motion is noise-free
  double camera_height_m = 1.576;
  std::shared_ptr<const Frame> frame;  // shared so records can keep it without copying
  std::vector<InstanceLabel> labels;   // labels of the ids present in `frame`
  bool last_action_success = true;     // false when the last MoveAhead was blocked
};

const char* instance_kind_name(InstanceKind k);

}  // namespace cogddn::core
