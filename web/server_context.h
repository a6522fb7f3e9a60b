// What the routes share: the server's settings and the runtime objects they translate to
// (the run factory, the knowledge base, the live runs and evaluations).
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "core/kb/retrieval.h"
#include "core/kb/store.h"
#include "sim/env/run_factory.h"
#include "web/client_paths.h"
#include "web/eval_registry.h"
#include "web/router.h"
#include "web/run_registry.h"
#include "web/server_spec.h"

namespace cogddn::web {

struct ServerContext {
  ServerSpec spec;
  ClientPaths paths;
  std::shared_ptr<sim::RunFactory> factory;
  std::shared_ptr<core::KbStore> kb;             // null without --kb
  std::shared_ptr<core::KbRetriever> retriever;  // over kb; interactive runs read through it
  std::unique_ptr<RunRegistry> runs;
  std::unique_ptr<EvalRegistry> evals;
  std::string evals_dir;  // where evaluations write (runs/evals, or a temporary folder)
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

// The route groups (routes_*.cpp).
void add_meta_routes(Router& router,
                     ServerContext& ctx);  // health, openapi.json, the studio's files
void add_run_routes(Router& router, ServerContext& ctx);
void add_kb_routes(Router& router, ServerContext& ctx);
void add_eval_routes(Router& router, ServerContext& ctx);

}  // namespace cogddn::web
