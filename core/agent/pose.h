// Where the agent stands and looks. Continuous position, discrete yaw and horizon.
#pragma once

#include <string>

#include "core/common/geometry.h"

namespace cogddn::core {

struct Pose {
  Vec2 position;        // metres, world (x, z)
  int yaw_deg = 0;      // [0, 360), multiples of the rotate step; 0 faces +z, 90 faces +x
  int horizon_deg = 0;  // camera pitch, positive looks down (AI2-THOR's "horizon")

  bool operator==(const Pose&) const = default;
};

// Yaw wrapped into [0, 360).
inline int wrap_yaw(int deg) {
  return ((deg % 360) + 360) % 360;
}

// "x=1.25 z=3.00 yaw=90 horizon=30", for traces and messages.
std::string to_string(const Pose& p);

}  // namespace cogddn::core
