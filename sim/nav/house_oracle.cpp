#include "sim/nav/house_oracle.h"

#include <algorithm>

#include "sim/house/instance_ids.h"
#include "sim/nav/astar.h"
#include "sim/nav/wall_geometry.h"

namespace cogddn::sim {

namespace {

// The top-level object an object stands on (itself when it is top-level): its footprint is
// the one that would otherwise hide the object's centre.
int top_level_of(const House& house, int index) {
  for (size_t guard = 0; guard <= house.objects.size(); ++guard) {
    const int parent = house.objects[size_t(index)].parent;
    if (parent < 0 || size_t(parent) >= house.objects.size()) return index;
    index = parent;
  }
  return index;  // a parent cycle in a malformed file: stop anywhere
}

}  // namespace

HouseOracle::HouseOracle(const House& house, Occupancy occupancy, const core::AgentSpec& agent,
                         const AssetResolver& assets)
    : house_(&house), occ_(std::move(occupancy)), agent_(agent) {
  for (size_t i = 0; i < house.objects.size(); ++i) {
    const Object& o = house.objects[i];
    if (o.enclosed) {
      enclosed_categories_.insert(o.category);
      continue;  // shut in a receptacle: never a target
    }
    candidates_.push_back({{o.id, o.category, o.position, o.size_m, object_instance_id(i)},
                           top_level_of(house, int(i))});
  }
  auto add_holes = [&](const std::vector<WallHole>& holes, uint32_t (*id_of)(size_t)) {
    for (size_t j = 0; j < holes.size(); ++j) {
      const WallHole& h = holes[j];
      const auto info = assets.resolve(h.asset_id);
      const auto centre = hole_center(house, h);
      if (!info.ok() || !centre) continue;
      const Vec3 size{h.hole_max.x - h.hole_min.x, h.hole_max.y - h.hole_min.y, info->size_m.z};
      candidates_.push_back({{h.id, info->category, *centre, size, id_of(j)}, -1});
    }
  };
  add_holes(house.doors, door_instance_id);
  add_holes(house.windows, window_instance_id);
}

std::vector<const HouseOracle::Candidate*> HouseOracle::matching(
    const std::vector<std::string>& categories) const {
  std::vector<const Candidate*> out;
  for (const Candidate& c : candidates_)
    if (std::find(categories.begin(), categories.end(), c.goal.category) != categories.end())
      out.push_back(&c);
  return out;
}

std::vector<core::GoalObject> HouseOracle::objects_of(
    const std::vector<std::string>& categories) const {
  std::vector<core::GoalObject> out;
  for (const Candidate* c : matching(categories)) out.push_back(c->goal);
  return out;
}

std::set<std::string> HouseOracle::categories_present(
    const std::vector<std::string>& categories) const {
  std::set<std::string> out;
  for (const Candidate* c : matching(categories)) out.insert(c->goal.category);
  for (const std::string& c : categories)
    if (enclosed_categories_.count(c)) out.insert(c);
  return out;
}

std::optional<double> HouseOracle::geodesic_to_goal(core::Vec2 from,
                                                    const std::vector<std::string>& categories,
                                                    double radius_m) const {
  std::vector<Vec2> centres;
  for (const Candidate* c : matching(categories)) centres.push_back(c->goal.center.xz());
  if (centres.empty()) return std::nullopt;
  const ShortestPath path = shortest_path_to_any(occ_, from, centres, radius_m);
  if (!path.found()) return std::nullopt;
  return path.length_m;
}

LatticePlan HouseOracle::expert_lattice_plan(const core::Pose& from,
                                             const std::vector<std::string>& categories) const {
  std::vector<LatticeGoal> goals;
  for (const Candidate* c : matching(categories))
    goals.push_back({c->goal.center, c->sight_ignore});
  return plan_on_lattice(occ_, agent_, from, goals);
}

std::vector<core::Action> HouseOracle::expert_plan(
    const core::Pose& from, const std::vector<std::string>& categories) const {
  return expert_lattice_plan(from, categories).actions;
}

}  // namespace cogddn::sim
