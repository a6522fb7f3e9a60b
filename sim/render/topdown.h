// The top-down map of a house (CPU raster, no GL): rooms filled by type with their names,
// walls with door gaps and windows, object footprints, optionally highlighted goal objects,
// a trajectory polyline and the agent as an oriented marker. North (+z) is up, +x is right,
// so a yaw turns clockwise on the map as it does seen from above.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/agent/pose.h"
#include "core/common/image.h"
#include "sim/house/house.h"

namespace cogddn::sim {

struct TopdownSpec {
  double pixels_per_m = 48;
  int margin_px = 24;
  int max_side_px = 1600;  // the scale shrinks so that a large house still fits
  bool room_names = true;
};

struct TopdownOverlay {
  std::optional<core::Pose> agent;
  std::vector<core::Vec2> trajectory;  // world (x, z), in the order walked
  std::vector<size_t> goal_objects;    // indices into house.objects, drawn highlighted
  double agent_radius_m = 0.2;
};

// Where world points land on a map drawn for a house with a spec.
class TopdownProjection {
 public:
  TopdownProjection(const House& house, const TopdownSpec& spec);
  int width_px() const { return width_; }
  int height_px() const { return height_; }
  double pixels_per_m() const { return scale_; }
  // Pixel coordinates (column, row) of a world (x, z); may fall outside the image.
  core::Vec2 to_pixel(core::Vec2 world) const {
    return {margin_ + (world.x - lo_.x) * scale_, margin_ + (hi_.z - world.z) * scale_};
  }

 private:
  core::Vec2 lo_, hi_;
  double scale_ = 1, margin_ = 0;
  int width_ = 1, height_ = 1;
};

// An RGB image of the house. Never fails; an empty house gives a blank margin-sized map.
core::Image render_topdown(const House& house, const TopdownOverlay& overlay = {},
                           const TopdownSpec& spec = {});

// A run's map: the trajectory walked (poses 0..n), the agent at the last pose and the
// objects of the goal categories highlighted.
core::Image trajectory_topdown(const House& house, const std::vector<core::Pose>& trajectory,
                               const std::vector<std::string>& goal_categories);

}  // namespace cogddn::sim
