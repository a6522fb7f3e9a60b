// The body of POST /v1/runs as the runtime's RunRequest:
//   {"house": {"seed": 17} | {"ref": "gen:17"} | {"procthor": {...house JSON...}},
//    "demand": "I am thirsty", "goals": ["Cup"], "start": {"x","z","yaw_deg","horizon_deg"},
//    "max_steps": 100, "seed": 0, "config": {AgentConfig fields}, "name": "my-run"}
// Everything but "demand" is optional. "config" is read over the server's defaults (the
// flags `cogddn serve` was started with).
#pragma once

#include <optional>
#include <string>

#include "core/common/json_view.h"
#include "core/runtime/agent_config.h"
#include "sim/env/run_factory.h"
#include "web/client_paths.h"
#include "web/reply.h"

namespace cogddn::web {

struct RunBody {
  sim::RunRequest request;
  std::optional<core::Json> inline_house;  // {"procthor": ...}: build the world from it
  std::string house_label;                 // "gen:17", the reference, or "inline"
  std::string name;                        // the client's name, else the demand
};

// 422 naming the field for anything wrong (unknown fields too, so typos do not pass).
ApiResult<RunBody> parse_run_body(const core::Json& body, const core::AgentConfig& defaults,
                                  const ClientPaths& paths);

// An AgentConfig: `client` (may be null) read over `defaults`; file names in it must be
// inside the data folder. Errors name "<where>.<field>".
ApiResult<core::AgentConfig> agent_config_over(const core::AgentConfig& defaults,
                                               const core::Json& client, const ClientPaths& paths,
                                               const std::string& where);

}  // namespace cogddn::web
