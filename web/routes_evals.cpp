// /v1/evals: benchmark evaluations (sim::Evaluation) started, watched, cancelled and read
// over HTTP. The server chooses where they write; file names a client sends must lie in
// its data folder.
#include <thread>

#include "core/common/clock.h"
#include "sim/eval/eval_config.h"
#include "web/request_io.h"
#include "web/reserved_slot.h"
#include "web/run_body.h"
#include "web/server_context.h"

namespace cogddn::web {

namespace {

core::Json progress_json(const sim::EvalProgress& p) {
  return {{"state", sim::eval_state_name(p.state)},
          {"phase", sim::eval_phase_name(p.phase)},
          {"done", p.done},
          {"total", p.total},
          {"episodes_per_s", p.episodes_per_s},
          {"eta_s", p.eta_s},
          {"nsr", p.nsr},
          {"spl", p.spl},
          {"ssr", p.ssr},
          {"error", p.error},
          {"round", p.round},
          {"rounds", p.rounds}};
}

core::Json eval_json(const EvalEntry& e) {
  return {{"id", e.id},
          {"created_ms", e.created_ms},
          {"out_dir", e.out_dir},
          {"label", sim::eval_label(e.evaluation->config())},
          {"config", sim::eval_config_to_json(e.evaluation->config())},
          {"progress", progress_json(e.evaluation->progress())}};
}

ApiResult<std::shared_ptr<EvalEntry>> find_eval(ServerContext& ctx, const std::string& id) {
  auto e = ctx.evals->get(id);
  if (!e) return not_found("no evaluation \"" + id + "\"");
  return e;
}

// The client's configuration with its file names checked and the server's own settings
// (output folder, knowledge base, asset database, agent defaults) put in.
ApiResult<sim::EvalConfig> eval_config_of(ServerContext& ctx, core::Json body,
                                          const std::string& out_dir) {
  for (const char* server_only : {"out_dir", "kb_path", "episodes_out", "asset_db"})
    if (body.contains(server_only))
      return unprocessable(
          std::string(server_only) +
          ": chosen by the server over HTTP (send \"kb\": true to evaluate with the server's "
          "knowledge base)");
  if (body.contains("resume"))
    return unprocessable("resume: not available over HTTP (start a new evaluation)");
  bool use_kb = false;
  if (body.contains("kb")) {
    if (!body["kb"].is_boolean()) return unprocessable("kb: expected true or false");
    use_kb = body["kb"].get<bool>();
    body.erase("kb");
    if (use_kb && !ctx.kb)
      return unprocessable("kb: the server has no knowledge base (start it with --kb FILE)");
  }
  const std::pair<const char*, int> path_fields[] = {{"seen_scenes", 0},
                                                     {"unseen_scenes", 0},
                                                     {"seen_instructions", 1},
                                                     {"unseen_instructions", 1},
                                                     {"episodes_file", 2}};
  for (const auto& [field, kind] : path_fields) {
    if (!body.contains(field) || !body[field].is_string()) continue;
    const std::string value = body[field].get<std::string>();
    if (value.empty()) continue;
    auto resolved = kind == 0   ? ctx.paths.scenes(value, field)
                    : kind == 1 ? ctx.paths.instruction_spec(value, field)
                                : ctx.paths.data_path(value, field);
    if (!resolved) return unprocessable(resolved.error().message());
    body[field] = *resolved;
  }
  auto agent = agent_config_over(
      ctx.spec.agent, body.contains("agent") ? body["agent"] : core::Json(), ctx.paths, "agent");
  if (!agent) return agent.error();
  body["agent"] = core::agent_config_to_json(*agent);
  const bool primitives_given = body.contains("primitives");
  auto config = sim::eval_config_from_json(core::JsonView(body, ""));
  if (!config) return from_error(config.error());
  const int max_jobs = ctx.spec.max_eval_jobs > 0
                           ? ctx.spec.max_eval_jobs
                           : int(std::max(1u, std::thread::hardware_concurrency()));
  if (config->jobs > max_jobs)
    return unprocessable("jobs: at most " + std::to_string(max_jobs) + " on this server (got " +
                         std::to_string(config->jobs) + ")");
  config->out_dir = out_dir;
  config->kb_path = use_kb ? ctx.spec.kb_path : "";
  config->asset_db = ctx.spec.factory.asset_db;
  if (!primitives_given) config->primitives = !ctx.spec.factory.mesh_models;
  return std::move(config).value();
}

Answer start_eval(ServerContext& ctx, const Call& call) {
  auto body = json_object_body(call.req);
  if (!body) return body.error();
  auto id = ctx.evals->reserve();
  if (!id) {
    ApiError e =
        unavailable("the server runs its maximum of " + std::to_string(ctx.evals->max_running()) +
                    " evaluations at once; cancel one or wait for it to finish");
    e.type = "too_many_evals";
    return e;
  }
  ReservedSlot<EvalRegistry> release{*ctx.evals, *id};
  const std::string out_dir = ctx.evals_dir.empty() ? "" : ctx.evals_dir + "/" + *id;
  auto config = eval_config_of(ctx, std::move(body).value(), out_dir);
  if (!config) return config.error();
  auto evaluation = sim::Evaluation::start(std::move(config).value());
  if (!evaluation) return from_error(evaluation.error());
  auto entry = std::make_shared<EvalEntry>();
  entry->id = *id;
  entry->created_ms = core::unix_ms();
  entry->out_dir = out_dir;
  entry->evaluation = std::move(evaluation).value();
  core::Json j = eval_json(*entry);
  release.armed = false;
  ctx.evals->add(std::move(entry));
  return Reply::json(j, 202).with_header("Location", "/v1/evals/" + *id);
}

Answer list_evals(ServerContext& ctx) {
  core::Json out = core::Json::array();
  for (const auto& e : ctx.evals->list()) out.push_back(eval_json(*e));
  return Reply::json({{"evals", out}, {"max_running", ctx.evals->max_running()}});
}

Answer get_eval(ServerContext& ctx, const Call& call) {
  auto e = find_eval(ctx, call.param(0));
  if (!e) return e.error();
  return Reply::json(eval_json(**e));
}

Answer cancel_eval(ServerContext& ctx, const Call& call) {
  auto e = find_eval(ctx, call.param(0));
  if (!e) return e.error();
  if (const sim::EvalState state = (*e)->evaluation->progress().state;
      state != sim::EvalState::Running) {
    const std::string state_name = sim::eval_state_name(state);
    ApiError error = conflict("evaluation " + (*e)->id + " is " + state_name + ", not running");
    error.type = "not_running";
    error.details["state"] = state_name;
    return error;
  }
  (*e)->evaluation->cancel();
  return Reply::json(eval_json(**e), 202);
}

Answer eval_results(ServerContext& ctx, const Call& call) {
  auto e = find_eval(ctx, call.param(0));
  if (!e) return e.error();
  const sim::Evaluation& ev = *(*e)->evaluation;
  return Reply::json({{"id", (*e)->id},
                      {"progress", progress_json(ev.progress())},
                      {"summary", ev.summary_json()},
                      {"results", ev.results_json()}});
}

}  // namespace

void add_eval_routes(Router& r, ServerContext& ctx) {
  ServerContext* c = &ctx;
  r.add("GET", "/v1/evals", [c](const Call&) { return list_evals(*c); });
  r.add("POST", "/v1/evals", [c](const Call& call) { return start_eval(*c, call); });
  r.add("GET", "/v1/evals/{id}", [c](const Call& call) { return get_eval(*c, call); });
  r.add("POST", "/v1/evals/{id}/cancel", [c](const Call& call) { return cancel_eval(*c, call); });
  r.add("GET", "/v1/evals/{id}/results", [c](const Call& call) { return eval_results(*c, call); });
}

}  // namespace cogddn::web
