// Builds agents from an AgentConfig. The trained demand matcher is shared: each training
// set is learnt once per process (a few seconds) and reused by every run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/env/oracle.h"
#include "core/kb/kb_reader.h"
#include "core/loop/agent.h"
#include "core/match/demand_matcher.h"
#include "core/runtime/agent_config.h"

namespace cogddn::core {

// The matcher trained on `train_spec` ("" = assets/demands.json:seen), trained on first use.
Result<std::shared_ptr<const DemandMatcher>> shared_matcher(const std::string& train_spec);

// What one episode's agent is made for.
struct AgentContext {
  std::string demand;
  std::vector<std::string> goal_categories;  // only the oracle agent and matcher read these
  std::shared_ptr<const Oracle> oracle;      // only the oracle agent gets it
  KbReader kb;  // a frozen snapshot (evaluations) or the live store (interactive runs)
  std::string episode_id;
  std::string frame_path_prefix;  // where reflection entries' frames will be
  double camera_height_m = 1.576;
  std::string house;  // the house reference ("gen:17"); reflection entries name it
};

Result<std::unique_ptr<Agent>> make_agent(const AgentConfig& config, const AgentContext& context);

// The goal categories for a free-form demand: those the instruction sets list for it
// (exact text), else the matcher's categories that pass its threshold (none when it refuses
// every category). `inferred` says which it was.
struct GoalLookup {
  std::vector<std::string> categories;
  bool inferred = false;
};
GoalLookup goals_for_demand(const std::string& demand, const DemandMatcher& matcher);

}  // namespace cogddn::core
