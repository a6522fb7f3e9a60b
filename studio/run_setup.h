// What the run-setup panel edits: the house, the demand and the agent's switches. It turns
// into a sim::RunRequest, so a run started in the studio means what `cogddn run` means.
#pragma once

#include <array>
#include <string>

#include "core/common/result.h"
#include "core/runtime/agent_config.h"
#include "sim/env/run_factory.h"

namespace cogddn::studio {

enum class HouseSource { Seed, File };

struct RunSetup {
  HouseSource house_source = HouseSource::Seed;
  int seed = 0;            // the generated house gen:<seed>; also the episode's seed
  std::string house_file;  // a ProcTHOR .json, or houses.jsonl.gz#3
  std::string demand = "I am thirsty";
  int max_steps = core::kDefaultMaxSteps;
  core::AgentConfig agent;
};

// The choices the panel offers (the agent factory names them the same way). A reasoner's
// endpoint settings come from the command line (cli/agent_flags.h); the agent factory
// reports a reasoner it does not know, or settings it lacks, when the run is built.
inline constexpr std::array<const char*, 3> kAgentNames = {"cogddn", "random", "oracle"};
inline constexpr std::array<const char*, 2> kReasonerNames = {"builtin", "openai"};

// "gen:17", or the file reference as typed.
std::string house_ref(const RunSetup& setup);
// The request RunFactory takes; errors name the setup field ("demand", "house_file", ...).
core::Result<sim::RunRequest> run_request(const RunSetup& setup);

}  // namespace cogddn::studio
