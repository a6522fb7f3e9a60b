// /v1/health, /v1/openapi.json and the studio's files at /.
#include "core/common/clock.h"
#include "web/server_context.h"
#include "web/static_files.h"

namespace cogddn::web {

namespace {

Answer health(ServerContext& ctx) {
  int running_evals = 0;
  const auto evals = ctx.evals->list();
  for (const auto& e : evals)
    if (e->evaluation->progress().state == sim::EvalState::Running) ++running_evals;
  core::Json kb = nullptr;
  if (ctx.kb) {
    auto count = ctx.kb->count();
    kb = {{"path", ctx.kb->path()}, {"entries", count ? core::Json(*count) : core::Json()}};
  }
  const double uptime_s = core::ms_since(ctx.started) / 1000;
  return Reply::json({{"status", "ok"},
                      {"version", COGDDN_VERSION},
                      {"uptime_s", uptime_s},
                      {"runs", {{"live", ctx.runs->live()}, {"max", ctx.runs->spec().max_runs}}},
                      {"evals", {{"total", evals.size()}, {"running", running_evals}}},
                      {"kb", kb},
                      {"runs_dir", ctx.spec.runs_dir},
                      {"auth", !ctx.spec.token.empty()},
                      {"defaults", core::agent_config_to_json(ctx.spec.agent)}});
}

Answer embedded(const std::string& name) {
  const StaticFile* f = find_static_file(name);
  if (!f) return not_found("no file " + name.substr(name.find('/')));
  Reply r = Reply::bytes(std::string(f->data), std::string(f->content_type));
  r.with_header("Cache-Control", "no-cache");
  return r;
}

}  // namespace

void add_meta_routes(Router& r, ServerContext& ctx) {
  ServerContext* c = &ctx;
  r.add("GET", "/v1/health", [c](const Call&) { return health(*c); });
  r.add("GET", "/v1/openapi.json", [](const Call&) { return embedded("api/openapi.json"); });
  r.add("GET", "/", [](const Call&) { return embedded("static/index.html"); });
  r.add("GET", "/{file}", [](const Call& call) { return embedded("static/" + call.param(0)); });
}

}  // namespace cogddn::web
