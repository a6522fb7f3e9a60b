// The baselines of the results table: DDN's Random row, and an oracle shortest-path agent
// (the ceiling) that follows the A* expert through the Oracle interface.
#pragma once

#include <deque>
#include <memory>
#include <vector>

#include "core/common/rng.h"
#include "core/env/oracle.h"
#include "core/loop/agent.h"
#include "core/perception/perception.h"

namespace cogddn::core {

// Uniform over the action space; at Done it selects one of the row's detections (its
// perception mode's) at random, as DDN's Random row does, and no box when there are none.
class RandomAgent : public Agent {
 public:
  explicit RandomAgent(PerceptionSpec perception) : perception_(std::move(perception)) {}
  std::string name() const override { return "random"; }
  void reset(const std::string& demand, uint64_t episode_seed) override;
  StepRecord decide(const Observation& obs) override;
  void observe_result(const StepRecord&, const ActResult&) override {}
  void observe_manual(const Observation&, Action, const ActResult&) override {}
  ObservationAccess access() const override { return access_for(perception_.spec()); }

 private:
  Perception perception_;
  uint64_t seed_ = 0;
  Rng rng_{0};
};

// Follows the expert's shortest plan to a goal object (replanning after a failed move) and
// selects the goal object's true box at Done. Uses privileged knowledge by design.
class OracleAgent : public Agent {
 public:
  OracleAgent(std::shared_ptr<const Oracle> oracle, std::vector<std::string> goal_categories)
      : oracle_(std::move(oracle)), goals_(std::move(goal_categories)) {}
  std::string name() const override { return "oracle"; }
  void reset(const std::string& demand, uint64_t episode_seed) override;
  StepRecord decide(const Observation& obs) override;
  void observe_result(const StepRecord& record, const ActResult& result) override;
  void observe_manual(const Observation&, Action, const ActResult&) override { planned_ = false; }

 private:
  std::shared_ptr<const Oracle> oracle_;
  std::vector<std::string> goals_;
  std::deque<Action> plan_;
  bool planned_ = false;
  int replans_ = 0;
};

// The tight box of the goal object with the most pixels in the frame; nullopt when none.
std::optional<PixelBox> largest_goal_box(const Frame& frame, const std::vector<GoalObject>& goals);

}  // namespace cogddn::core
