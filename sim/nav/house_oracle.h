// The simulator's Oracle: privileged knowledge of one house for the evaluator, the expert
// and the oracle agent (never for reasoners). Goal candidates are the house's objects and
// its doors and windows (a hole's category is its asset's, e.g. Doorway or Window, and its
// centre is the middle of the hole on wall0). Objects shut inside a receptacle
// (Object::enclosed) are never candidates: the expert, the oracle agent and the metrics aim
// at what can be seen.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "core/env/oracle.h"
#include "sim/house/asset_resolver.h"
#include "sim/house/house.h"
#include "sim/nav/lattice_planner.h"
#include "sim/nav/occupancy.h"

namespace cogddn::sim {

class HouseOracle : public core::Oracle {
 public:
  // `house` must outlive the oracle; the occupancy is the one built for it. Door and window
  // categories come from `assets`; a hole whose asset does not resolve is left out.
  HouseOracle(const House& house, Occupancy occupancy, const core::AgentSpec& agent = {},
              const AssetResolver& assets = AssetResolver());

  // Objects first (in house order), then doors, then windows.
  std::vector<core::GoalObject> objects_of(
      const std::vector<std::string>& categories) const override;
  // Any-angle geodesic (astar.h) to the nearest free cell within radius_m of a goal centre.
  std::optional<double> geodesic_to_goal(core::Vec2 from,
                                         const std::vector<std::string>& categories,
                                         double radius_m) const override;
  // The lattice plan's actions. Empty both when no goal is reachable and when the goal is
  // already framed; expert_lattice_plan tells the two apart.
  std::vector<core::Action> expert_plan(const core::Pose& from,
                                        const std::vector<std::string>& categories) const override;
  LatticePlan expert_lattice_plan(const core::Pose& from,
                                  const std::vector<std::string>& categories) const;
  // Which of `categories` the house holds at all, enclosed instances included: episode
  // sampling draws from these, as DDN's does from a scene's object list.
  std::set<std::string> categories_present(const std::vector<std::string>& categories) const;

  const Occupancy& occupancy() const { return occ_; }
  const House& house() const { return *house_; }
  const core::AgentSpec& agent() const { return agent_; }

 private:
  struct Candidate {
    core::GoalObject goal;
    int sight_ignore = -1;  // house.objects index whose footprint cannot hide it
  };
  std::vector<const Candidate*> matching(const std::vector<std::string>& categories) const;

  const House* house_;
  Occupancy occ_;
  core::AgentSpec agent_;
  std::vector<Candidate> candidates_;
  std::set<std::string> enclosed_categories_;  // of the objects left out as enclosed
};

}  // namespace cogddn::sim
