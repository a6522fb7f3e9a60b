// Privileged knowledge: what only the evaluator, the A* expert and the oracle agent may use.
// Reasoners never receive an Oracle; this separation is what keeps the agent honest.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/agent/pose.h"
#include "core/common/geometry.h"

namespace cogddn::core {

// An object of a goal category, as the evaluator knows it.
struct GoalObject {
  std::string object_id;
  std::string category;
  Vec3 center;  // world, centre of its bounding box
  Vec3 size;    // bounding box extents (asset frame)
  uint32_t instance_id = 0;
};

class Oracle {
 public:
  virtual ~Oracle() = default;
  // Every object whose category is one of `categories` (exact match).
  virtual std::vector<GoalObject> objects_of(const std::vector<std::string>& categories) const = 0;
  // Geodesic length (m) from `from` to the nearest free position within `radius_m` of a goal
  // object's centre; nullopt when no such position is reachable.
  virtual std::optional<double> geodesic_to_goal(Vec2 from,
                                                 const std::vector<std::string>& categories,
                                                 double radius_m) const = 0;
  // An executable action sequence (on the agent's own lattice) that ends facing a goal
  // object within reach; empty when none is reachable. Does not include the final Done.
  virtual std::vector<Action> expert_plan(const Pose& from,
                                          const std::vector<std::string>& categories) const = 0;
};

}  // namespace cogddn::core
