// An agent decides one action per observation. CogDDN's agent, the random baseline and the
// oracle agent all implement this, so sessions and evaluations drive them alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/env/environment.h"
#include "core/kb/entry.h"
#include "core/loop/step_record.h"
#include "core/perception/perception_spec.h"

namespace cogddn::core {

// What of an observation an agent may read. The episode stepper hands an agent only that:
// agents whose perception is learned from RGB never see depth or the renderer's ids.
struct ObservationAccess {
  bool depth = true;
  bool instance_ids = true;  // the id buffer and the instance labels
};

// `obs` without what `access` withholds (the frame copied when something is removed).
Observation restrict_observation(const Observation& obs, ObservationAccess access);
// What an agent with this perception reads: learned rgb the RGB image alone, learned rgbd
// RGB and depth, oracle and noisy everything (they box the renderer's segmentation).
ObservationAccess access_for(const PerceptionSpec& perception);

// How an episode ended, as the evaluator tells the agent's analytic process afterwards.
struct EpisodeFeedback {
  bool called_done = false;
  bool succeeded = false;  // NSR's indicator: a goal within reach and in view at Done
  // How far the goal the Done's box covered really was (done_goal_distance_m); nullopt
  // when it covered none.
  std::optional<double> goal_distance_m;
};

class Agent {
 public:
  virtual ~Agent() = default;
  // "cogddn", "random", "oracle": the row label in result tables.
  virtual std::string name() const = 0;
  // Starts an episode with the demand in plain words; the seed makes noisy parts repeatable.
  virtual void reset(const std::string& demand, uint64_t episode_seed) = 0;
  // The decision on observation `obs`: a record whose action is set (or nullopt to stop).
  virtual StepRecord decide(const Observation& obs) = 0;
  // What the decided action did, before the next decide().
  virtual void observe_result(const StepRecord& record, const ActResult& result) = 0;
  // A person drove this step instead (manual control); keeps the agent's memory true.
  virtual void observe_manual(const Observation& obs, Action action, const ActResult& result) = 0;
  // Knowledge-base entries the episode wrote (reflection), in the order they were made;
  // the caller merges them into the store.
  virtual std::vector<KbEntry> take_experiences() { return {}; }
  // How the episode ended, before take_experiences(): what the analytic process learns from.
  virtual void observe_outcome(const EpisodeFeedback&) {}
  // What the agent reads of each observation (everything unless it says otherwise).
  virtual ObservationAccess access() const { return {}; }
};

}  // namespace cogddn::core
