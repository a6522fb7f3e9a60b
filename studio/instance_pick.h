// What is under a pixel of the egocentric frame, from the simulator's instance ids: the
// object a person clicks to select it for a manual Done, and the hover read-out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/env/frame.h"

namespace cogddn::studio {

// The tight box (half-open) of the object's pixels under (x, y); nullopt over walls,
// floors, doors, nothing, or outside the frame.
std::optional<core::PixelBox> object_box_at(const core::Frame& frame,
                                            const std::vector<core::InstanceLabel>& labels, int x,
                                            int y);
// "Mug (Mug|2|3), 1.84 m" or "Wall, 3.10 m"; "" outside the frame.
std::string describe_pixel(const core::Frame& frame, const std::vector<core::InstanceLabel>& labels,
                           int x, int y);

}  // namespace cogddn::studio
