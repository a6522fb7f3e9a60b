#include "core/env/frame.h"

#include <cmath>

#include "core/common/geometry.h"

namespace cogddn::core {

double Frame::focal_px() const {
  return 0.5 * height / std::tan(deg_to_rad(fov_deg) * 0.5);
}

const char* instance_kind_name(InstanceKind k) {
  switch (k) {
    case InstanceKind::Object:
      return "object";
    case InstanceKind::Wall:
      return "wall";
    case InstanceKind::Floor:
      return "floor";
    case InstanceKind::Ceiling:
      return "ceiling";
    case InstanceKind::Door:
      return "door";
    case InstanceKind::Window:
      return "window";
  }
  return "?";
}

}  // namespace cogddn::core
