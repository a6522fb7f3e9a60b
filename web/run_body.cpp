#include "web/run_body.h"

#include <set>

#include "core/agent/action.h"
#include "core/loop/step_record.h"

namespace cogddn::web {

namespace {

ApiError field_error(const std::string& field, const std::string& what) {
  return unprocessable(field + ": " + what);
}

}  // namespace

ApiResult<core::AgentConfig> agent_config_over(const core::AgentConfig& defaults,
                                               const core::Json& client, const ClientPaths& paths,
                                               const std::string& where) {
  if (client.is_null()) return defaults;
  if (!client.is_object()) return field_error(where, "expected an object");
  // The model endpoint, its key variable and the folders a backend reads or writes are the
  // server operator's: a client choosing base_url could otherwise receive the server's key.
  if (auto mb = client.find("model_backend"); mb != client.end() && mb->is_object()) {
    for (const std::string& key : core::operator_only_settings())
      if (mb->contains(key))
        return field_error(where + ".model_backend." + key,
                           "set by the server (the flags of cogddn serve)");
    if (auto roles = mb->find("roles"); roles != mb->end() && roles->is_object())
      for (auto r = roles->begin(); r != roles->end(); ++r)
        for (const std::string& key : core::operator_only_role_settings())
          if (r->is_object() && r->contains(key))
            return field_error(where + ".model_backend.roles." + r.key() + "." + key,
                               "set by the server (the flags of cogddn serve)");
  }
  core::Json merged = core::agent_config_to_json(defaults);
  core::Json patch = client;
  if (auto it = client.find("train_instructions"); it != client.end() && it->is_string()) {
    const std::string spec = it->get<std::string>();
    if (spec != "assets/demands.json:seen") {
      auto resolved = paths.instruction_spec(spec, where + ".train_instructions");
      if (!resolved) return unprocessable(resolved.error().message());
      patch["train_instructions"] = *resolved;
    }
  }
  merged.merge_patch(patch);
  auto config = core::agent_config_from_json(core::JsonView(merged, where));
  if (!config) return unprocessable(config.error().message());
  return std::move(config).value();
}

ApiResult<RunBody> parse_run_body(const core::Json& body, const core::AgentConfig& defaults,
                                  const ClientPaths& paths) {
  static const std::set<std::string> known = {"house", "demand", "goals", "start",     "max_steps",
                                              "seed",  "config", "name",  "episode_id"};
  for (auto it = body.begin(); it != body.end(); ++it)
    if (!known.count(it.key()))
      return field_error(
          it.key(),
          "unknown field (expected house, demand, goals, start, max_steps, seed, config, "
          "name or episode_id)");
  RunBody out;
  sim::RunRequest& req = out.request;
  std::optional<uint64_t> house_seed;
  try {
    const core::JsonView j(body, "");
    req.demand = j["demand"].str();
    if (req.demand.find_first_not_of(" \t\n") == std::string::npos)
      j["demand"].fail("must not be empty");
    if (auto h = j.get("house")) {
      if (!h->is_object())
        h->fail("expected {\"seed\": N}, {\"ref\": \"gen:17\"} or {\"procthor\": {...}}");
      const int given = int(h->has("seed")) + int(h->has("ref")) + int(h->has("procthor"));
      if (given != 1 || h->raw().size() != 1)
        h->fail("give exactly one of \"seed\", \"ref\" or \"procthor\"");
      if (auto s = h->get("seed")) {
        const long seed = s->integer();
        if (seed < 0) s->fail("must not be negative");
        house_seed = uint64_t(seed);
        req.house = "gen:" + std::to_string(seed);
      } else if (auto r = h->get("ref")) {
        auto ref = paths.house_ref(r->str(), "house.ref");
        if (!ref) return unprocessable(ref.error().message());
        req.house = *ref;
        out.house_label = r->str();
      } else {
        const core::JsonView p = (*h)["procthor"];
        if (!p.is_object()) p.fail("expected a ProcTHOR house object");
        out.inline_house = p.raw();
        out.house_label = "inline";
      }
    }
    if (out.house_label.empty()) out.house_label = req.house;
    if (auto g = j.get("goals"))
      for (size_t i = 0; i < g->size(); ++i) req.goals.push_back(g->at(i).str());
    if (auto s = j.get("start")) {
      auto pose = core::pose_from_json(*s);
      if (!pose) return unprocessable(pose.error().message());
      const core::AgentSpec body_spec;
      if (pose->yaw_deg % body_spec.rotate_step_deg != 0)
        (*s)["yaw_deg"].fail("must be a multiple of " + std::to_string(body_spec.rotate_step_deg));
      if (pose->horizon_deg % body_spec.look_step_deg != 0 ||
          pose->horizon_deg < body_spec.min_horizon_deg ||
          pose->horizon_deg > body_spec.max_horizon_deg)
        (*s)["horizon_deg"].fail("must be one of -30, 0, 30, 60");
      req.start = *pose;
    }
    if (auto m = j.get("max_steps")) req.max_steps = int(m->number_in(1, 10000));
    if (auto m = j.get("max_steps"); m && double(req.max_steps) != m->number())
      m->fail("expected an integer");
    if (auto s = j.get("seed")) {
      const long seed = s->integer();
      if (seed < 0) s->fail("must not be negative");
      req.seed = uint64_t(seed);
    } else {
      req.seed = house_seed.value_or(0);
    }
    if (auto n = j.get("name")) {
      out.name = n->str();
      if (auto ok = check_run_name(out.name, "name"); !ok)
        return unprocessable(ok.error().message());
    }
    if (auto e = j.get("episode_id")) req.episode_id = e->str();
  } catch (const core::JsonError& e) {
    return unprocessable(e.error().message());
  }
  auto config = agent_config_over(defaults, body.contains("config") ? body["config"] : core::Json(),
                                  paths, "config");
  if (!config) return config.error();
  req.agent = std::move(config).value();
  if (out.name.empty()) out.name = req.demand;
  return out;
}

}  // namespace cogddn::web
