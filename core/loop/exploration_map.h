// The long-term map of `--memory map`: what the agent has seen of the floor, built from
// depth and odometry alone (no house, no oracle). It lifts the limitation the paper names
// (its explore role has only short-term memory) by letting explore head for frontiers,
// the edges of seen free floor, and avoid what it has already covered.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/agent/pose.h"
#include "core/common/geometry.h"
#include "core/env/frame.h"
#include "core/perception/free_space.h"

namespace cogddn::core {

struct ExplorationMapSpec {
  double cell_m = 0.1;
  double extent_m = 40.0;    // square side, centred on the start position
  double max_range_m = 4.0;  // depth beyond this is too noisy to mark free floor
  double agent_radius_m = 0.2;
  int pixel_stride = 3;  // unproject every n-th pixel in each direction
};

class ExplorationMap {
 public:
  enum Cell : uint8_t { Unknown = 0, Free = 1, Obstacle = 2 };

  explicit ExplorationMap(Vec2 origin, ExplorationMapSpec spec = {});

  // Adds one frame seen at `pose` (odometry) with the camera camera_height_m above the floor.
  void integrate(const Frame& frame, const Pose& pose, double camera_height_m);
  // Adds a free-floor profile seen at `pose` (learned rgb perception has no depth): each
  // bin's ray is free up to its distance (within max_range_m), and an obstacle there when
  // the distance is short of the profile's cap.
  void integrate_profile(const FreeSpaceProfile& profile, const Pose& pose);
  // Marks where the agent stood (free, visited).
  void mark_visited(Vec2 p);
  // A blocked move: something is in front even if depth missed it.
  void mark_blocked_ahead(const Pose& pose, double distance_m);

  Cell at(Vec2 p) const;
  bool visited_near(Vec2 p, double radius_m) const;
  // Free cells next to unknown ones, grouped: each frontier's centre and size in cells.
  struct Frontier {
    Vec2 center;
    int cells = 0;
  };
  std::vector<Frontier> frontiers(int min_cells = 4) const;
  // A path over seen free space (obstacles inflated by the agent radius) from `from` to the
  // cell nearest `to`; unknown cells count as passable but costly. Empty when none.
  std::vector<Vec2> plan(Vec2 from, Vec2 to) const;
  // Share of cells seen (free or obstacle) within radius_m of p.
  double seen_fraction(Vec2 p, double radius_m) const;

  int size_cells() const { return n_; }
  double cell_m() const { return spec_.cell_m; }
  size_t free_cells() const;

 private:
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < n_ && j < n_; }
  std::pair<int, int> cell_of(Vec2 p) const;
  Vec2 center_of(int i, int j) const;
  bool blocked_inflated(int i, int j) const;
  void rebuild_inflation() const;

  ExplorationMapSpec spec_;
  Vec2 origin_;  // world position of cell (0, 0)'s corner
  int n_ = 0;
  std::vector<uint8_t> cells_;
  std::vector<uint8_t> visited_;
  mutable std::vector<uint8_t> inflated_;  // obstacles grown by the agent radius, lazily
  mutable bool inflation_dirty_ = true;
};

}  // namespace cogddn::core
