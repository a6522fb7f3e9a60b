// How `cogddn serve` (and a test) configures the server.
#pragma once

#include <cstddef>
#include <string>

#include "core/runtime/agent_config.h"
#include "sim/env/run_factory.h"
#include "web/run_registry.h"

namespace cogddn::web {

struct ServerSpec {
  std::string host = "127.0.0.1";  // anything but loopback needs a token
  int port = 8080;                 // 0: any free port (Server::port() tells which)
  std::string token;               // "Authorization: Bearer <token>" on every /v1 request when set
  std::string kb_path;             // the knowledge base (SQLite); "" = none
  std::string runs_dir;            // run directories go here; "" = runs are kept in memory only
  std::string data_dir;            // house and instruction files clients may name; "" = none
  core::AgentConfig agent;         // the defaults of new runs (the serve command's agent flags)
  sim::RunFactorySpec factory;
  RegistrySpec runs;
  int threads = 32;                        // handler threads (one per open connection)
  size_t payload_limit_bytes = 16u << 20;  // request bodies (inline houses are the big ones)
  int step_wait_ms = 10000;                // a step answers 202 when it takes longer
  int keep_alive_max_requests = 1000;
  int keep_alive_timeout_s = 5;
  int max_evals = 2;      // evaluations running at once
  int max_eval_jobs = 0;  // worker threads one evaluation may ask for; 0 = the machine's cores
};

// True for 127.0.0.1 (and 127/8), ::1 and localhost.
bool is_loopback_host(const std::string& host);

}  // namespace cogddn::web
