#include "sim/eval/episode_pool.h"

#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "core/common/clock.h"
#include "core/loop/episode_runner.h"
#include "core/runtime/agent_factory.h"
#include "sim/env/sim_environment.h"
#include "sim/render/osmesa_context.h"

namespace cogddn::sim {

core::EpisodeResult episode_result(const core::EvalEpisode& e, const core::EpisodeOutcome& out) {
  core::EpisodeResult r;
  r.episode = e;
  r.steps = out.steps;
  r.called_done = out.end.called_done;
  r.navigation_success = out.score.navigation_success;
  r.selection_success = out.score.selection_success;
  r.spl = out.score.spl;
  r.path_length_m = out.end.path_length_m;
  r.shortest_length_m = out.end.shortest_length_m;
  r.nearest_goal_m = out.score.nearest_goal_m;
  r.failure = core::failure_reason_name(out.failure);
  r.cause = out.cause;
  r.goal_seen_step = out.goal_seen_step;
  if (out.done) {
    r.done_category = out.done->category;
    r.done_estimated_m = out.done->estimated_m;
    r.done_score = out.done->score;
  }
  r.ever_matched = out.ever_matched;
  r.kb_written = int(out.experiences.size());
  r.usage = core::sum_usage(out);
  if (!out.records.empty()) {
    r.modality = out.records.front().modality;
    r.memory_mode = out.records.front().memory_mode;
  }
  return r;
}

core::Result<PoolStats> run_episode_pool(const std::vector<core::EvalEpisode>& episodes,
                                         const PoolSpec& spec, WorldCache& worlds,
                                         const EpisodeSink& sink, const std::atomic<bool>& cancel) {
  // Houses in order of their first episode; each is one unit of work.
  std::vector<std::vector<const core::EvalEpisode*>> groups;
  std::map<std::string, size_t> group_of;
  for (const core::EvalEpisode& e : episodes) {
    auto [it, fresh] = group_of.emplace(e.spec.house, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(&e);
  }

  PoolStats stats;
  std::mutex mu;  // guards stats and first_error
  std::optional<core::Error> first_error;
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};

  auto fail = [&](core::Error e) {
    std::lock_guard lock(mu);
    if (!first_error) first_error = std::move(e);
    failed = true;
  };

  auto worker = [&] {
    auto context = OsMesaContext::create(OsMesaSpec{true});
    if (!context) return fail(context.error());
    {
      std::lock_guard lock(mu);
      stats.gl_renderer = (*context)->renderer();
    }
    for (size_t g; !failed && !cancel && (g = next++) < groups.size();) {
      const auto& group = groups[g];
      auto world = worlds.get(group.front()->spec.house);
      if (!world) return fail(world.error());
      const auto t_build = core::SteadyClock::now();
      auto renderer = Renderer::create(*world->house, *spec.meshes, *context, spec.camera);
      if (!renderer) return fail(renderer.error().within(world->house->source));
      const double build_ms = core::ms_since(t_build);
      {
        std::lock_guard lock(mu);
        stats.renderers_built++;
        stats.renderer_build_ms += build_ms;
      }
      SimEnvironment env(world->house, world->occupancy, std::move(renderer).value());
      for (const core::EvalEpisode* e : group) {
        if (failed || cancel) break;
        core::AgentContext ctx;
        ctx.demand = e->spec.demand;
        ctx.goal_categories = e->spec.goal_categories;
        ctx.oracle = world->oracle;
        ctx.kb = spec.kb;
        ctx.episode_id = e->spec.id;
        ctx.house = e->spec.house;
        ctx.camera_height_m = spec.camera.camera_height_m;
        auto agent = core::make_agent(spec.agent, ctx);
        if (!agent) return fail(agent.error().within(e->spec.id));
        const auto t_run = core::SteadyClock::now();
        core::EpisodeOutcome out =
            core::run_episode(env, **agent, *world->oracle, e->spec, e->seed);
        const double run_ms = core::ms_since(t_run);
        {
          std::lock_guard lock(mu);
          stats.episode_ms += run_ms;
          stats.episodes_run++;
        }
        // The result first: it counts the experiences that the sink then takes over.
        core::EpisodeResult result = episode_result(*e, out);
        sink(std::move(result), std::move(out.experiences));
      }
    }
  };

  const int threads = std::clamp(spec.jobs, 1, std::max(1, int(groups.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (first_error) return *first_error;
  return stats;
}

}  // namespace cogddn::sim
