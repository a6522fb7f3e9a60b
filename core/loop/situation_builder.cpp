#include "core/loop/situation_builder.h"

#include <algorithm>
#include <set>
#include <utility>

namespace cogddn::core {

Situation make_situation(KbProcess process, const FreeSpaceProfile& fs, const Pose& pose,
                         const std::optional<TargetEstimate>& target, bool obstacle_flag,
                         std::string perception) {
  Situation s;
  s.perception = std::move(perception);
  s.process = process;
  if (target) {
    s.target_categories = {target->category};
    s.target_bearing_deg = target->bearing_deg;
    s.target_distance_m = target->distance_m;
  }
  for (size_t i = 0; i < s.free_ahead_m.size() && i < fs.free_m.size(); ++i)
    s.free_ahead_m[i] = std::min(fs.free_m[i], kFreeAheadCapM);
  s.obstacle_flag = obstacle_flag;
  s.horizon_deg = pose.horizon_deg;
  return s;
}

TargetEstimate target_from_detection(const Detection& d, double camera_height_m) {
  return {d.category, d.bearing_deg, d.distance_m, d.box3d.center.y + camera_height_m, true, d.box,
          0,          d.score};
}

std::vector<std::string> context_categories(const std::vector<Detection>& dets,
                                            const std::string& target) {
  std::set<std::string> out;
  for (const Detection& d : dets)
    if (d.category != target) out.insert(d.category);
  return {out.begin(), out.end()};
}

}  // namespace cogddn::core
