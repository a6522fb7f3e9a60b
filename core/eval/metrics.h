// NSR, SPL and SSR as DDN's environment defines them (see docs/metrics.md):
//   NSR: the episode ends with Done, some goal object has its centre within 1.5 m (x-z,
//        straight line) of the agent, and that object has pixels in the final frame.
//   SSR: NSR and the box selected at Done has IoU > 0.5 with the box of a goal object that
//        itself passes the navigation test.
//   SPL: NSR x l / max(p, l); l the geodesic length to the nearest free position within
//        1.5 m of a goal object, p the executed path length.
// Goal objects match the instruction's categories exactly (DDN's code matches substrings).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/geometry.h"

namespace cogddn::core {

// A goal object as the final frame shows it.
struct GoalInView {
  std::string object_id;
  Vec2 center;      // world (x, z) of its bounding-box centre
  long pixels = 0;  // pixels of its instance id in the final frame; 0 = not in view
  PixelBox box;     // tight box of those pixels
};

// Everything the metrics need about how an episode ended.
struct EpisodeEnd {
  bool called_done = false;
  Vec2 final_position;
  std::optional<PixelBox> selected_box;  // the box the agent chose at Done
  std::vector<GoalInView> goals;         // every goal object of the episode
  double path_length_m = 0;              // executed
  double shortest_length_m = 0;          // geodesic l; the episode is unsolvable if < 0
  double success_distance_m = 1.5;
  double selection_iou = 0.5;  // SSR needs IoU strictly above this
};

struct EpisodeScore {
  bool navigation_success = false;  // NSR's indicator
  bool selection_success = false;   // SSR's indicator
  double spl = 0;
  // the goal objects that pass the navigation test (within reach and in view)
  std::vector<std::string> reached_objects;
  // distance from the final position to the nearest goal centre (m); +inf without goals
  double nearest_goal_m = 0;
};

EpisodeScore score_episode(const EpisodeEnd& end);

// Wilson score interval for a proportion (95 % by default).
struct Interval {
  double lo = 0, hi = 0;
};
Interval wilson_interval(long successes, long trials, double z = 1.959963984540054);

}  // namespace cogddn::core
