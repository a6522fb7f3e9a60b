#include "studio/run_setup.h"

#include <algorithm>

namespace cogddn::studio {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::string house_ref(const RunSetup& setup) {
  if (setup.house_source == HouseSource::File) return trimmed(setup.house_file);
  return "gen:" + std::to_string(setup.seed);
}

core::Result<sim::RunRequest> run_request(const RunSetup& setup) {
  if (setup.house_source == HouseSource::Seed && setup.seed < 0)
    return core::Error{"seed", "must be 0 or more, got " + std::to_string(setup.seed)};
  if (setup.house_source == HouseSource::File && trimmed(setup.house_file).empty())
    return core::Error{"house_file", "give a ProcTHOR .json file, or houses.jsonl.gz#i"};
  const std::string demand = trimmed(setup.demand);
  if (demand.empty())
    return core::Error{"demand", "must not be empty (say what the agent should satisfy)"};
  if (setup.max_steps < 1 || setup.max_steps > 10000)
    return core::Error{"max_steps",
                       "must be between 1 and 10000, got " + std::to_string(setup.max_steps)};
  const auto known = [](const auto& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  if (!known(kAgentNames, setup.agent.agent))
    return core::Error{"agent",
                       "unknown agent \"" + setup.agent.agent + "\" (cogddn, random, oracle)"};
  if (auto valid = core::validate(setup.agent.perception); !valid) return valid.error();

  sim::RunRequest request;
  request.house = house_ref(setup);
  request.demand = demand;
  request.max_steps = setup.max_steps;
  request.seed = uint64_t(std::max(setup.seed, 0));
  request.agent = setup.agent;
  request.episode_id = "studio/" + request.house;
  return request;
}

}  // namespace cogddn::studio
