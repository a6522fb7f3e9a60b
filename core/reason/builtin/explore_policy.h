// The builtin explore role: a short plan of actions toward open or unexplored space, from
// the depth-derived free space, the short-term memory S' and the obstacle flag X; with
// `--memory map`, toward the frontiers of the long-term map. Receptacles that commonly hold
// a wanted category (the category table's placement rules) draw the agent closer, and
// before them a landmark the knowledge base says the wanted categories were found with.
// Geometric, not learned.
#pragma once

#include <string>
#include <vector>

#include "core/agent/pose.h"
#include "core/catalog/category_table.h"
#include "core/kb/context_prior.h"
#include "core/kb/holder_lessons.h"
#include "core/loop/exploration_map.h"
#include "core/loop/short_term_memory.h"
#include "core/perception/detection.h"
#include "core/perception/free_space.h"
#include "core/reason/thought.h"

namespace cogddn::core {

struct ExploreParams {
  int explore_horizon_deg = 30;  // look slightly down: floor and table tops both in view
  int max_moves = 8;             // MoveAheads in one plan
  int scan_rotations = 9;        // 9 x 30 deg with a 90 deg view covers every direction
  int scan_after_moves = 6;      // look around again after this many moves since the last scan
  double min_open_m = 0.8;       // a direction needs this much free floor to go there
  double move_step_m = 0.25;
  double body_radius_m = 0.2;
  double receptacle_range_m = 5.0;
  int rotate_step_deg = 30;
};

struct ExploreContext {
  const FreeSpaceProfile& free_space;
  const std::vector<Detection>& detections;
  const Pose& pose;  // odometry (the map needs it; short memory uses only the horizon)
  const ShortTermMemory& memory;
  bool obstacle_flag = false;
  const ExplorationMap* map = nullptr;
  const std::vector<std::string>& candidates;  // T, best first
  const CategoryTable& table;
  const LandmarkEvidence* landmark = nullptr;  // the exploration prior's suggestion
  const std::vector<HolderVerdict>* seldom_paid_holders = nullptr;  // (holder lessons)
};

// A plan S (several actions) with D and R explaining it.
Thought explore_plan(const ExploreContext& ctx, const ExploreParams& params = {});

// Actions that turn from yaw `from_deg` to face bearing `bearing_deg` (+ right) in steps.
std::vector<Action> turn_towards(double bearing_deg, int rotate_step_deg = 30);

}  // namespace cogddn::core
