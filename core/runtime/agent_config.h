// How to build an agent: the switches the CLI, the HTTP API and the studio expose, in one
// value that also goes into every result's provenance.
#pragma once

#include <string>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/kb/kb_use.h"
#include "core/loop/cogddn_agent.h"
#include "core/perception/perception_spec.h"
#include "core/reason/openai/model_settings.h"

namespace cogddn::core {

struct AgentConfig {
  std::string agent = "cogddn";        // cogddn | random | oracle
  std::string reasoner = "builtin";    // builtin | openai: the default for every role
  ModelBackendSettings model_backend;  // endpoint, model, per-role map (model_settings.h)
  PerceptionSpec perception;           // noisy by default, DESIGN.md's rates
  MemoryMode memory = MemoryMode::Short;
  KbUse kb_use = KbUse::Exploit;
  bool reflection = true;
  bool exploit_single_action = true;
  double stop_min_success = 0.3;   // calibrated stopping (cogddn_agent.h); 0 = off
  double reach_quantile = 0.5;     // calibrated reach (cogddn_agent.h); 0 = off
  bool exploration_prior = false;  // the learned exploration prior (cogddn_agent.h)
  // Holder lessons (cogddn_agent.h); 0 = off.
  double holder_min_paid = CogDdnSpec{}.holder_min_paid;
  bool copy_reflection_across_houses = false;  // kb/transfer.h
  bool oracle_matcher = false;                 // --matcher oracle
  // What the matcher learns from: a DDN-format file or demands.json:part; "" = the
  // embedded default (assets/demands.json:seen).
  std::string train_instructions;
};

// {"agent": "cogddn", "reasoner": "builtin", "perception": "noisy", "memory": "short", ...}
Json agent_config_to_json(const AgentConfig& c);
// Reads the fields present over the defaults; errors name the field and list what is allowed.
Result<AgentConfig> agent_config_from_json(const JsonView& j);

}  // namespace cogddn::core
