// One instance id per thing the camera can see, shared by the renderer (its id buffer), the
// oracle (goal objects) and the metrics. Ranges keep the kind readable from the id alone.
#pragma once

#include <cstdint>
#include <optional>

#include "core/env/frame.h"

namespace cogddn::sim {

inline constexpr uint32_t kObjectIdBase = 1;          // objects[i]  -> 1 + i
inline constexpr uint32_t kDoorIdBase = 0x100000;     // doors[j]    -> base + j
inline constexpr uint32_t kWindowIdBase = 0x200000;   // windows[j]
inline constexpr uint32_t kWallIdBase = 0x300000;     // walls[w]
inline constexpr uint32_t kFloorIdBase = 0x400000;    // rooms[r] floor
inline constexpr uint32_t kCeilingIdBase = 0x500000;  // rooms[r] ceiling
inline constexpr uint32_t kIdRange = 0x100000;

inline uint32_t object_instance_id(size_t object_index) {
  return kObjectIdBase + uint32_t(object_index);
}
inline uint32_t door_instance_id(size_t j) {
  return kDoorIdBase + uint32_t(j);
}
inline uint32_t window_instance_id(size_t j) {
  return kWindowIdBase + uint32_t(j);
}
inline uint32_t wall_instance_id(size_t w) {
  return kWallIdBase + uint32_t(w);
}
inline uint32_t floor_instance_id(size_t r) {
  return kFloorIdBase + uint32_t(r);
}
inline uint32_t ceiling_instance_id(size_t r) {
  return kCeilingIdBase + uint32_t(r);
}

// What kind of thing an id names and its index in the house's list; nullopt for 0 / junk.
struct InstanceRef {
  core::InstanceKind kind;
  size_t index;
};
inline std::optional<InstanceRef> decode_instance_id(uint32_t id) {
  if (id == 0) return std::nullopt;
  if (id < kDoorIdBase) return InstanceRef{core::InstanceKind::Object, id - kObjectIdBase};
  const uint32_t range = id / kIdRange, index = id % kIdRange;
  switch (range) {
    case 1:
      return InstanceRef{core::InstanceKind::Door, index};
    case 2:
      return InstanceRef{core::InstanceKind::Window, index};
    case 3:
      return InstanceRef{core::InstanceKind::Wall, index};
    case 4:
      return InstanceRef{core::InstanceKind::Floor, index};
    case 5:
      return InstanceRef{core::InstanceKind::Ceiling, index};
    default:
      return std::nullopt;
  }
}

}  // namespace cogddn::sim
