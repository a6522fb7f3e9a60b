// The agent switches shared by `run`, `eval`, `serve` and `kb build`.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "core/perception/learned_detector.h"
#include "core/runtime/agent_config.h"

namespace cogddn::cli {

// How detections are made: shared by the agent's flags and `kb build` (whose expert must
// perceive as the agent will).
struct PerceptionFlags {
  std::string perception = "noisy";
  std::string modality;           // "" = rgb (learned only)
  std::string detector;           // "" = the shipped model (learned only)
  std::string perception_config;  // a JSON file of noisy's rates
};

// Registers --perception, --modality, --detector and --perception-config on `cmd`.
void add_perception_flags(CLI::App& cmd, PerceptionFlags& flags);
// The perception the flags choose; throws CommandError naming the flag on bad values, and
// when the learned detector does not load. `hidden_objects` says which generator version's
// houses the run uses, so the detector's fingerprint check compares the right one.
core::PerceptionSpec perception_from_flags(const PerceptionFlags& flags,
                                           bool hidden_objects = true);

struct AgentFlags {
  std::string agent = "cogddn";
  std::string reasoner;  // "" = not given: the --reasoner-config file's, else builtin
  std::string base_url, model, api_key_env;  // "" = not given
  std::string reasoner_config;               // a JSON file of model backend settings
  std::string model_cache;                   // a directory, "off", or "" (the command's default)
  std::string model_fallback;                // builtin | fail, "" = not given
  PerceptionFlags perception;
  std::string memory = "short";
  std::string kb_use = "exploit";
  bool no_reflection = false;
  bool exploit_sequences = false;
  double stop_min_success = 0.3;
  double reach_quantile = 0.5;
  bool exploration_prior = false;
  double holder_min_paid = core::CogDdnSpec{}.holder_min_paid;
  bool copy_reflection_across_houses = false;
  std::string matcher = "learned";
  std::string train_instructions;
};

// Registers the flags on `cmd`; the returned object is filled when the command parses.
std::shared_ptr<AgentFlags> add_agent_flags(CLI::App& cmd);
// The learned detector in `dir` ("" = the shipped one), checked against this build: what it
// was trained on and this build differ in goes to stderr as warnings; throws CommandError when
// it does not load. `hidden_objects` false runs generator version 1's houses.
std::shared_ptr<const core::DetectorModel> load_detector_or_throw(const std::string& dir,
                                                                  bool hidden_objects = true);

// Turns parsed flags into a config; throws CommandError with the flag's name on bad values.
// `hidden_objects` as for perception_from_flags.
core::AgentConfig agent_config_from_flags(const AgentFlags& flags, bool hidden_objects = true);

}  // namespace cogddn::cli
