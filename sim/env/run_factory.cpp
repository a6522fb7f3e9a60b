#include "sim/env/run_factory.h"

#include "core/runtime/agent_factory.h"
#include "sim/house/procthor_io.h"

namespace cogddn::sim {

core::Result<std::shared_ptr<RunFactory>> RunFactory::create(const RunFactorySpec& spec) {
  std::shared_ptr<RunFactory> f(new RunFactory());
  f->spec_ = spec;
  if (!spec.asset_db.empty()) {
    auto db = AssetDatabase::load(spec.asset_db);
    if (!db) return db.error();
    f->assets_ = AssetResolver(core::CategoryTable::builtin(),
                               std::make_shared<const AssetDatabase>(std::move(db).value()));
  }
  const auto& table = core::CategoryTable::builtin();
  MeshLibrarySpec mesh_spec;
  mesh_spec.use_models = spec.mesh_models;
  f->meshes_ =
      spec.mesh_models ? MeshLibrary::load(mesh_spec, table) : MeshLibrary::primitives_only(table);
  return f;
}

core::Result<World> RunFactory::world(const std::string& house_ref) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = worlds_.begin(); it != worlds_.end(); ++it)
    if (it->first == house_ref) {
      worlds_.splice(worlds_.begin(), worlds_, it);
      return worlds_.front().second;
    }
  auto w = load_world(house_ref, assets_);
  if (!w) return w.error();
  worlds_.emplace_front(house_ref, *w);
  while (worlds_.size() > spec_.cached_worlds) worlds_.pop_back();
  return std::move(w).value();
}

core::Result<World> RunFactory::world_from_json(const core::Json& house,
                                                const std::string& source) {
  auto h = parse_house(house, source, assets_);
  if (!h) return h.error();
  return make_world(std::move(h).value(), assets_);
}

core::Result<PreparedRun> RunFactory::prepare(const RunRequest& request, const KbBinding& kb) {
  auto w = world(request.house);
  if (!w) return w.error();
  return prepare_in(*w, request, kb);
}

core::Result<PreparedRun> RunFactory::prepare_in(const World& world, const RunRequest& request,
                                                 const KbBinding& kb) {
  if (request.demand.empty()) return core::Error{"demand", "must not be empty"};
  if (request.max_steps < 1 || request.max_steps > 10000)
    return core::Error{"max_steps", "must be between 1 and 10000"};
  PreparedRun out;
  out.world = world;

  core::EpisodeSpec spec;
  spec.id = request.episode_id;
  spec.house = world.house->source;
  spec.demand = request.demand;
  spec.max_steps = request.max_steps;
  spec.goal_categories = request.goals;
  for (const std::string& g : spec.goal_categories)
    if (!core::CategoryTable::builtin().find(g))
      return core::Error{"goals", "unknown category \"" + g + "\""};
  if (request.start) {
    if (!world.occupancy->is_free(request.start->position))
      return core::Error{"start", "the agent cannot stand at " + core::to_string(*request.start)};
    spec.start = *request.start;
  } else {
    auto start = default_start(world, request.seed);
    if (!start) return start.error();
    spec.start = *start;
  }
  if (spec.goal_categories.empty()) {
    auto matcher = core::shared_matcher(request.agent.train_instructions);
    if (!matcher) return matcher.error();
    const core::GoalLookup goals = core::goals_for_demand(request.demand, **matcher);
    if (goals.categories.empty())
      return core::Error{"demand", "nothing in the category table satisfies \"" + request.demand +
                                       "\" (the matcher refuses every category); give goals to "
                                       "run it anyway"};
    spec.goal_categories = goals.categories;
    out.goals_inferred = goals.inferred;
  }

  RenderSetup setup{meshes_, spec_.camera, OsMesaSpec{spec_.single_threaded_gl}};
  auto env = make_environment(world, setup);
  if (!env) return env.error();

  core::AgentContext ctx;
  ctx.demand = spec.demand;
  ctx.goal_categories = spec.goal_categories;
  ctx.oracle = world.oracle;
  if (request.agent.kb_use != core::KbUse::None) ctx.kb = kb.reader;
  ctx.episode_id = spec.id;
  ctx.house = spec.house;
  ctx.frame_path_prefix = request.frame_path_prefix;
  ctx.camera_height_m = spec_.camera.camera_height_m;
  auto agent = core::make_agent(request.agent, ctx);
  if (!agent) return agent.error();

  out.parts.env = std::move(env).value();
  out.parts.agent = std::move(agent).value();
  out.parts.oracle = world.oracle;
  out.parts.spec = std::move(spec);
  out.parts.seed = request.seed;
  out.parts.experience_sink = kb.sink;
  return out;
}

}  // namespace cogddn::sim
