// What 3D robot perception reports for one visible instance: the paper's O_a entries.
// Level camera frame: origin at the camera, x right, y up, z forward, the camera's pitch
// removed (gravity-aligned, so the floor is the plane y = -camera height), metres. It has
// the same handedness as the world frame (ProcTHOR's): a yaw turns clockwise seen from above.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "core/common/geometry.h"

namespace cogddn::core {

// A gravity-aligned box with a yaw. size.x is the extent along the box's local x axis
// (cos yaw, -sin yaw in x-z), size.z along its local z axis (sin yaw, cos yaw), size.y the
// height. A box seen only as points has no front, so perception reports yaw in [-45, 45).
struct Box3 {
  Vec3 center;
  Vec3 size;
  double yaw_deg = 0;
};

struct Detection {
  uint32_t instance_id = 0;  // a track handle: stable for one object across frames
  std::string category;
  PixelBox box;  // tight 2D box of its pixels
  long pixels = 0;
  Box3 box3d;              // level camera frame
  double distance_m = 0;   // horizontal distance from the camera to the box centre
  double bearing_deg = 0;  // horizontal angle of the box centre, + to the right
  double score = 1;        // the learned detector's confidence; 1 for oracle and noisy
  // noisy mode swapped its category (for analysis only; reasoners must not read it)
  bool category_confused = false;
};

// Horizontal distance and bearing (+ right) of a level-frame point.
inline double horizontal_distance_m(Vec3 level) {
  return std::hypot(level.x, level.z);
}
inline double bearing_deg_of(Vec3 level) {
  return rad_to_deg(std::atan2(level.x, level.z));
}

}  // namespace cogddn::core
