// /v1/runs: create, inspect, step, run, pause, reset and close runs; their records and
// frames. Each route translates to one core::Session call (or a sim::RunFactory one).
#include <future>

#include "core/common/clock.h"
#include "core/loop/step_record.h"
#include "sim/env/run_recorder.h"
#include "sim/render/frame_images.h"
#include "sim/render/topdown.h"
#include "web/overlays.h"
#include "web/request_io.h"
#include "web/reserved_slot.h"
#include "web/run_body.h"
#include "web/server_context.h"

namespace cogddn::web {

namespace {

// The episode as run.json states it, with the house as the client named it.
core::Json episode_json(const RunDescription& d) {
  core::Json j = sim::episode_json(d.episode, d.goals_inferred);
  j["house"] = d.house;
  j["house_source"] = d.episode.house;
  return j;
}

core::Json status_json(const LiveRun& run) {
  const core::SessionStatus s = run.session().status();
  const RunDescription& d = run.description();
  core::Json j = {{"id", d.id},
                  {"name", d.name},
                  {"state", core::run_state_name(s.state)},
                  {"busy", s.busy},
                  {"steps", s.steps},
                  {"episode_index", run.episode_index()},
                  {"pose", core::pose_to_json(s.pose)},
                  {"called_done", s.called_done},
                  {"path_length_m", s.path_length_m},
                  {"shortest_length_m",
                   s.shortest_length_m < 0 ? core::Json() : core::Json(s.shortest_length_m)},
                  {"nearest_goal_m", s.nearest_goal_m},
                  {"metrics",
                   {{"nsr", s.score.navigation_success},
                    {"ssr", s.score.selection_success},
                    {"spl", s.score.spl},
                    {"reached_objects", s.score.reached_objects}}},
                  {"last_error", s.last_error},
                  {"episode", episode_json(d)},
                  {"config", core::agent_config_to_json(d.config)},
                  {"created_ms", d.created_ms},
                  {"idle_s", run.idle_s()},
                  {"run_dir", run.run_dir()}};
  if (const std::string e = run.run_dir_error(); !e.empty()) j["run_dir_error"] = e;
  return j;
}

ApiResult<std::shared_ptr<LiveRun>> find_run(ServerContext& ctx, const std::string& id) {
  auto run = ctx.runs->get(id);
  if (!run) return not_found("no run \"" + id + "\"");
  return run;
}

ApiResult<int> step_index(const LiveRun& run, const std::string& segment) {
  const std::string where = "run " + run.description().id;
  auto n = id_segment(segment, "step", 0);
  if (!n) return not_found(where + ": no step \"" + segment + "\"");
  const int count = run.session().record_count();
  if (*n >= count)
    return not_found(where + ": no step " + segment + " (the run has steps 0.." +
                     std::to_string(count - 1) + ")");
  return int(*n);
}

// How a finished command answers: its records on success, its reason otherwise.
Answer command_answer(LiveRun& run, const core::CommandResult& r) {
  using Kind = core::CommandResult::Kind;
  if (r.kind == Kind::Ok) {
    core::Json records = core::Json::array();
    for (int n : r.steps)
      if (auto rec = run.session().record(n)) records.push_back(core::step_record_to_json(*rec));
    return Reply::json(
        {{"result", "ok"}, {"steps", r.steps}, {"records", records}, {"status", status_json(run)}});
  }
  ApiError e;
  switch (r.kind) {
    case Kind::Invalid:
      e = unprocessable(r.message);
      break;
    case Kind::Finished:
      e = conflict(r.message), e.type = "finished";
      break;
    case Kind::Cancelled:
      e = conflict(r.message), e.type = "cancelled";
      break;
    default:
      e = internal_error(r.message), e.type = "agent_failed";
      break;
  }
  e.details["status"] = status_json(run);
  return e;
}

// Waits for a command up to the server's bound; 202 with the run's status when it is
// still going (the client polls GET /v1/runs/{id}).
Answer await_command(ServerContext& ctx, LiveRun& run, std::future<core::CommandResult> future,
                     bool wait) {
  if (!wait || future.wait_for(std::chrono::milliseconds(ctx.spec.step_wait_ms)) !=
                   std::future_status::ready)
    return Reply::json({{"result", "pending"}, {"status", status_json(run)}}, 202);
  return command_answer(run, future.get());
}

ApiResult<core::Command> step_command(const core::Json& body) {
  for (auto it = body.begin(); it != body.end(); ++it)
    if (it.key() != "action" && it.key() != "auto" && it.key() != "box")
      return unprocessable(it.key() + ": unknown field (expected action, auto or box)");
  const bool has_action = body.contains("action") && !body["action"].is_null();
  const bool agent = body.contains("auto") && body["auto"] == true;
  if (body.contains("auto") && !body["auto"].is_boolean())
    return unprocessable("auto: expected true or false");
  if (has_action == agent)
    return unprocessable("give \"action\" (a manual step, one of " + core::action_list() +
                         ") or \"auto\": true (one agent decision)");
  if (agent) return core::Command::agent_step();
  core::Json valid = core::Json::array();
  for (core::Action a : core::kAllActions) valid.push_back(std::string(core::action_name(a)));
  const core::Json& a = body["action"];
  const auto action = a.is_string() ? core::parse_action(a.get<std::string>()) : std::nullopt;
  if (!action) {
    ApiError e =
        unprocessable("action: " + (a.is_string() ? "\"" + a.get<std::string>() + "\"" : a.dump()) +
                      " is not an action (valid: " + core::action_list() + ")");
    e.details["valid_actions"] = valid;
    return e;
  }
  std::optional<core::PixelBox> box;
  if (body.contains("box") && !body["box"].is_null()) {
    const core::Json& b = body["box"];
    if (*action != core::Action::Done) return unprocessable("box: only a Done step selects a box");
    if (!b.is_array() || b.size() != 4 ||
        !std::all_of(b.begin(), b.end(), [](const core::Json& v) { return v.is_number_integer(); }))
      return unprocessable("box: expected [x0, y0, x1, y1] in pixels");
    box = core::PixelBox{b[0].get<int>(), b[1].get<int>(), b[2].get<int>(), b[3].get<int>()};
  }
  return core::Command::act(*action, box);
}

Answer create_run(ServerContext& ctx, const Call& call) {
  auto body = json_object_body(call.req);
  if (!body) return body.error();
  auto parsed = parse_run_body(*body, ctx.spec.agent, ctx.paths);
  if (!parsed) return parsed.error();
  RunBody& rb = *parsed;

  auto id = ctx.runs->reserve();
  if (!id) {
    ApiError e =
        unavailable("the server holds its maximum of " + std::to_string(ctx.runs->spec().max_runs) +
                    " runs; delete one (DELETE /v1/runs/{id}) or wait until idle runs expire");
    e.type = "too_many_runs";
    return e;
  }
  ReservedSlot<RunRegistry> release{*ctx.runs, *id};

  auto world = rb.inline_house ? ctx.factory->world_from_json(*rb.inline_house, "house.procthor")
                               : ctx.factory->world(rb.request.house);
  if (!world) return from_error(world.error());

  std::unique_ptr<RunLog> log;
  if (!ctx.spec.runs_dir.empty()) {
    auto l = RunLog::open(ctx.spec.runs_dir, rb.name, world->house);
    if (!l) return internal_error(l.error().message());
    log = std::move(l).value();
    rb.request.frame_path_prefix = log->first_frame_prefix();
  }
  if (rb.request.episode_id.empty()) rb.request.episode_id = *id;

  // An interactive run reads the live store: a KB edit shows in its next decision.
  sim::KbBinding kb = sim::KbBinding::live(ctx.kb, ctx.retriever, [](const auto& ids) {
    if (!ids)
      std::fprintf(stderr, "cogddn serve: knowledge base: %s\n", ids.error().message().c_str());
  });
  if (RunLog* log_ptr = log.get(); log_ptr && kb.sink)
    kb.sink = [log_ptr, store_entries = std::move(kb.sink)](std::vector<core::KbEntry> entries) {
      log_ptr->rebase_frame_paths(entries);
      store_entries(std::move(entries));
    };
  auto prepared = ctx.factory->prepare_in(*world, rb.request, kb);
  if (!prepared) {
    if (log) log->discard();  // a run that could not be made leaves no folder behind
    return from_error(prepared.error());
  }

  RunDescription d;
  d.id = *id;
  d.name = rb.name;
  d.house = rb.house_label;
  d.episode = prepared->parts.spec;
  d.goals_inferred = prepared->goals_inferred;
  d.config = rb.request.agent;
  d.created_ms = core::unix_ms();
  if (log)
    log->set_header({{"id", d.id},
                     {"name", d.name},
                     {"episode", episode_json(d)},
                     {"config", core::agent_config_to_json(d.config)},
                     {"created_ms", d.created_ms}});
  auto run = std::make_unique<LiveRun>(std::move(d), std::move(prepared).value(), std::move(log));
  core::Json status = status_json(*run);
  release.armed = false;
  ctx.runs->add(std::move(run));
  return Reply::json({{"id", *id}, {"status", status}}, 201)
      .with_header("Location", "/v1/runs/" + *id);
}

Answer list_runs(ServerContext& ctx) {
  core::Json runs = core::Json::array();
  for (const auto& run : ctx.runs->list()) runs.push_back(status_json(*run));
  return Reply::json({{"runs", runs},
                      {"max_runs", ctx.runs->spec().max_runs},
                      {"idle_timeout_s", ctx.runs->spec().idle_timeout_s}});
}

Answer step_run(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto body = json_object_body(call.req);
  if (!body) return body.error();
  auto wait = flag_param(call.req, "wait", true);
  if (!wait) return wait.error();
  auto command = step_command(*body);
  if (!command) return command.error();
  return await_command(ctx, **run, (*run)->session().submit(*command), *wait);
}

Answer run_to_end(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto body = json_object_body(call.req, true);
  if (!body) return body.error();
  int max_steps = 0;
  for (auto it = body->begin(); it != body->end(); ++it) {
    if (it.key() != "max_steps")
      return unprocessable(it.key() + ": unknown field (expected max_steps)");
    if (!it->is_number_integer() || it->get<long>() < 0 || it->get<long>() > 10000)
      return unprocessable("max_steps: expected an integer in [0, 10000] (0: to the end)");
    max_steps = it->get<int>();
  }
  (*run)->session().submit(core::Command::run(max_steps));
  return Reply::json({{"result", "running"}, {"status", status_json(**run)}}, 202);
}

Answer pause_run(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  return await_command(ctx, **run, (*run)->session().submit(core::Command::pause()), true);
}

Answer reset_run(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto wait = flag_param(call.req, "wait", true);
  if (!wait) return wait.error();
  // A reset means "start over now": stop a Run in progress instead of queueing behind it.
  (*run)->session().submit(core::Command::pause());
  return await_command(ctx, **run, (*run)->session().submit(core::Command::reset()), *wait);
}

Answer delete_run(ServerContext& ctx, const Call& call) {
  if (!ctx.runs->remove(call.param(0))) return not_found("no run \"" + call.param(0) + "\"");
  return Reply::no_content();
}

Answer get_run(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  return Reply::json(status_json(**run));
}

Answer get_steps(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto from = int_param(call.req, "from", 0, 1000000);
  if (!from) return from.error();
  auto to = int_param(call.req, "to", 0, 1000000);
  if (!to) return to.error();
  const core::Session& s = (*run)->session();
  const int count = s.record_count();
  const int a = int(from->value_or(0)), b = int(to->value_or(count));
  core::Json steps = core::Json::array();
  for (const core::StepRecord& r : s.records(a, b)) steps.push_back(core::step_record_to_json(r));
  return Reply::json({{"from", std::min(a, count)},
                      {"to", std::clamp(b, std::min(a, count), count)},
                      {"total", count},
                      {"steps", steps}});
}

Answer get_step(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto n = step_index(**run, call.param(1));
  if (!n) return n.error();
  auto rec = (*run)->session().record(*n);
  if (!rec) return not_found("run " + call.param(0) + ": no step " + call.param(1));
  return Reply::json(core::step_record_to_json(*rec));
}

enum class Picture { Rgb, Depth, Ids, Detections, Truth, Topdown };

// The step's detections against the exact detections of its frame (what the renderer's ids
// show): the comparison the studios draw on demand.
ApiResult<std::vector<core::TruthItem>> truth_of(const core::Session& s, int n,
                                                 const std::string& run) {
  const auto frame = s.frame(n);
  auto rec = s.record(n);
  if (!frame || !rec)
    return not_found("run " + run + ": step " + std::to_string(n) + " has no frame");
  return core::step_truth_items(*frame, rec->labels, rec->pose, rec->detections);
}

Answer get_truth(ServerContext& ctx, const Call& call) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto n = step_index(**run, call.param(1));
  if (!n) return n.error();
  auto items = truth_of((*run)->session(), *n, call.param(0));
  if (!items) return items.error();
  core::Json list = core::Json::array();
  int counts[3] = {0, 0, 0};
  for (const core::TruthItem& t : *items) {
    ++counts[int(t.kind)];
    core::Json j = {{"kind", core::truth_kind_name(t.kind)},
                    {"category", t.category},
                    {"box", {t.box.x0, t.box.y0, t.box.x1, t.box.y1}}};
    if (t.detection >= 0) j["detection"] = t.detection;
    if (t.kind == core::TruthItem::Kind::TruePositive) j["iou"] = t.iou;
    if (t.kind != core::TruthItem::Kind::FalsePositive) j["pixels"] = t.pixels;
    list.push_back(std::move(j));
  }
  return Reply::json({{"min_pixels", 50},
                      {"true_positives", counts[int(core::TruthItem::Kind::TruePositive)]},
                      {"false_positives", counts[int(core::TruthItem::Kind::FalsePositive)]},
                      {"misses", counts[int(core::TruthItem::Kind::Miss)]},
                      {"items", std::move(list)}});
}

Answer get_picture(ServerContext& ctx, const Call& call, Picture picture) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto n = step_index(**run, call.param(1));
  if (!n) return n.error();
  const core::Session& s = (*run)->session();
  if (picture == Picture::Topdown) {
    std::vector<core::Pose> trajectory = s.trajectory();
    trajectory.resize(std::min(trajectory.size(), size_t(*n) + 1));
    return Reply::png(core::encode_png(sim::trajectory_topdown(
        *(*run)->world().house, trajectory, (*run)->description().episode.goal_categories)));
  }
  const auto frame = s.frame(*n);
  if (!frame)
    return not_found("run " + call.param(0) + ": step " + call.param(1) + " has no frame");
  switch (picture) {
    case Picture::Rgb:
      return Reply::png(core::encode_png(sim::rgb_image(*frame)));
    case Picture::Depth:
      return Reply::png(core::encode_png(sim::depth_image(*frame)));
    case Picture::Ids:
      return Reply::png(core::encode_png(sim::ids_image(*frame)));
    default:
      break;
  }
  if (picture == Picture::Truth) {
    auto items = truth_of(s, *n, call.param(0));
    if (!items) return items.error();
    return Reply::png(core::encode_png(truth_overlay(*frame, *items)));
  }
  auto rec = s.record(*n);
  if (!rec) return not_found("run " + call.param(0) + ": no step " + call.param(1));
  return Reply::png(core::encode_png(detections_overlay(*frame, *rec)));
}

// The frame's pixels as they are, for clients that want arrays, not images: RGB as
// height x width x 3 bytes, depth as height x width little-endian float32 metres (+inf where
// nothing is hit). The shape is in X-Height, X-Width, X-Channels, the type in X-Dtype.
Answer get_raw_frame(ServerContext& ctx, const Call& call, bool depth) {
  auto run = find_run(ctx, call.param(0));
  if (!run) return run.error();
  auto n = step_index(**run, call.param(1));
  if (!n) return n.error();
  const auto frame = (*run)->session().frame(*n);
  if (!frame)
    return not_found("run " + call.param(0) + ": step " + call.param(1) + " has no frame");
  std::string body;
  if (depth) {
    static_assert(sizeof(float) == 4);
    body.assign(reinterpret_cast<const char*>(frame->depth_m.data()),
                frame->depth_m.size() * sizeof(float));
  } else {
    body.assign(frame->rgb.begin(), frame->rgb.end());
  }
  Reply r = Reply::bytes(std::move(body), "application/octet-stream");
  r.with_header("X-Width", std::to_string(frame->width))
      .with_header("X-Height", std::to_string(frame->height))
      .with_header("X-Channels", depth ? "1" : "3")
      .with_header("X-Dtype", depth ? "float32" : "uint8")
      .with_header("Cache-Control", "no-store");
  return r;
}

}  // namespace

void add_run_routes(Router& r, ServerContext& ctx) {
  ServerContext* c = &ctx;
  r.add("GET", "/v1/runs", [c](const Call&) { return list_runs(*c); });
  r.add("POST", "/v1/runs", [c](const Call& call) { return create_run(*c, call); });
  r.add("GET", "/v1/runs/{id}", [c](const Call& call) { return get_run(*c, call); });
  r.add("DELETE", "/v1/runs/{id}", [c](const Call& call) { return delete_run(*c, call); });
  r.add("POST", "/v1/runs/{id}/step", [c](const Call& call) { return step_run(*c, call); });
  r.add("POST", "/v1/runs/{id}/run", [c](const Call& call) { return run_to_end(*c, call); });
  r.add("POST", "/v1/runs/{id}/pause", [c](const Call& call) { return pause_run(*c, call); });
  r.add("POST", "/v1/runs/{id}/reset", [c](const Call& call) { return reset_run(*c, call); });
  r.add("GET", "/v1/runs/{id}/steps", [c](const Call& call) { return get_steps(*c, call); });
  r.add("GET", "/v1/runs/{id}/steps/{n}", [c](const Call& call) { return get_step(*c, call); });
  const std::pair<const char*, Picture> pictures[] = {
      {"rgb.png", Picture::Rgb},     {"depth.png", Picture::Depth},
      {"ids.png", Picture::Ids},     {"detections.png", Picture::Detections},
      {"truth.png", Picture::Truth}, {"topdown.png", Picture::Topdown}};
  for (const auto& [file, picture] : pictures) {
    const Picture p = picture;
    r.add("GET", std::string("/v1/runs/{id}/steps/{n}/") + file,
          [c, p](const Call& call) { return get_picture(*c, call, p); });
  }
  r.add("GET", "/v1/runs/{id}/steps/{n}/truth.json",
        [c](const Call& call) { return get_truth(*c, call); });
  r.add("GET", "/v1/runs/{id}/steps/{n}/rgb.raw",
        [c](const Call& call) { return get_raw_frame(*c, call, false); });
  r.add("GET", "/v1/runs/{id}/steps/{n}/depth.raw",
        [c](const Call& call) { return get_raw_frame(*c, call, true); });
}

}  // namespace cogddn::web
