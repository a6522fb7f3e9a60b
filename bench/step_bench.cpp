// One closed-loop step of the builtin CogDDN agent (render, perceive, match, decide, act),
// with noisy perception (/0) and learned from RGB (/1), and whole episodes, in generated
// 4-room houses. DESIGN.md's goal: a step under 15 ms median (learned: 20 ms); 500 episodes
// under 10 minutes on 2 cores.
//   ./build/bench/step_bench --benchmark_filter=Step
//   COGDDN_BENCH_EPISODES=40 ./build/bench/step_bench --benchmark_filter=Episodes
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/common/rng.h"
#include "core/loop/episode_runner.h"
#include "core/match/instruction_set.h"
#include "sim/env/run_factory.h"
#include "sim/nav/start_poses.h"

namespace cogddn {
namespace {

std::shared_ptr<sim::RunFactory> factory() {
  static auto f = [] {
    sim::RunFactorySpec spec;
    spec.single_threaded_gl = true;
    auto r = sim::RunFactory::create(spec);
    if (!r) std::abort();
    return *r;
  }();
  return f;
}

// Instructions to draw from: DDN's validation split when the shared data is there, else the
// project's unseen demands.
const core::InstructionSet& instructions() {
  static const core::InstructionSet set = [] {
    const std::string ddn = std::string(COGDDN_SHARED_DATA_DIR) + "/ddn/instruction_val_check.json";
    auto s = std::filesystem::exists(ddn)
                 ? core::InstructionSet::load(ddn, core::CategoryTable::builtin())
                 : core::InstructionSet::load(core::assets_dir() + "/demands.json:unseen",
                                              core::CategoryTable::builtin());
    if (!s) std::abort();
    return *s;
  }();
  return set;
}

const std::string& train_spec() {
  static const std::string spec = [] {
    const std::string ddn =
        std::string(COGDDN_SHARED_DATA_DIR) + "/ddn/instruction_train_check.json";
    return std::filesystem::exists(ddn) ? ddn : std::string();
  }();
  return spec;
}

// A solvable episode in house gen:seed, drawn like DDN's environment (a category present,
// an instruction for it, a reachable start).
std::optional<sim::RunRequest> draw_episode(uint64_t seed, sim::World& world) {
  core::Rng rng(seed);
  auto w = factory()->world("gen:" + std::to_string(100000 + seed % 200));
  if (!w) return std::nullopt;
  world = *w;
  std::vector<std::string> names;
  for (const auto& c : core::CategoryTable::builtin().all()) names.push_back(c.name);
  std::vector<std::string> present;
  for (const auto& g : world.oracle->objects_of(names))
    if (std::find(present.begin(), present.end(), g.category) == present.end())
      present.push_back(g.category);
  std::sort(present.begin(), present.end());
  for (int attempt = 0; attempt < 20; ++attempt) {
    const std::string category = present[rng.below(present.size())];
    std::vector<const core::Instruction*> fits;
    for (const auto& i : instructions().items())
      if (std::find(i.categories.begin(), i.categories.end(), category) != i.categories.end())
        fits.push_back(&i);
    if (fits.empty()) continue;
    const core::Instruction& ins = *fits[rng.below(fits.size())];
    sim::StartPoseSpec ss;
    auto starts = sim::sample_start_poses(*world.occupancy, rng.next_u64(), 1, ss);
    if (!starts || starts->empty()) continue;
    if (!world.oracle->expert_lattice_plan(starts->front(), ins.categories).reached) continue;
    sim::RunRequest req;
    req.demand = ins.text;
    req.goals = ins.categories;
    req.start = starts->front();
    req.seed = seed;
    req.agent.train_instructions = train_spec();
    return req;
  }
  return std::nullopt;
}

// range(0): 0 = noisy perception (the default), 1 = learned from RGB (the shipped detector).
void BM_Step(benchmark::State& state) {
  sim::World world;
  auto req = draw_episode(7, world);
  if (!req) return state.SkipWithError("no episode");
  if (state.range(0) == 1) req->agent.perception.mode = core::PerceptionSpec::Mode::Learned;
  auto prepared = factory()->prepare_in(world, *req, sim::KbBinding::none());
  if (!prepared) return state.SkipWithError(prepared.error().message().c_str());
  core::Environment& env = *prepared->parts.env;
  core::Agent& agent = *prepared->parts.agent;
  env.reset(*req->start);
  agent.reset(req->demand, 1);
  int steps = 0;
  for (auto _ : state) {
    const core::Observation obs = env.observe();
    core::StepRecord rec = agent.decide(core::restrict_observation(obs, agent.access()));
    const core::Action a = rec.action.value_or(core::Action::RotateRight);
    const core::ActResult r = env.act(a == core::Action::Done ? core::Action::RotateRight : a);
    agent.observe_result(rec, r);
    if (++steps % 100 == 0) env.reset(*req->start), agent.reset(req->demand, 1);
  }
}
BENCHMARK(BM_Step)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

void BM_Episodes(benchmark::State& state) {
  const char* n_env = std::getenv("COGDDN_BENCH_EPISODES");
  const int n = n_env ? std::atoi(n_env) : 20;
  double nsr = 0, spl = 0, ssr = 0, steps = 0;
  int done = 0;
  std::map<std::string, int> failures;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) {
      sim::World world;
      auto req = draw_episode(uint64_t(i), world);
      if (!req) continue;
      auto prepared = factory()->prepare_in(world, *req, sim::KbBinding::none());
      if (!prepared) continue;
      const auto out = core::run_episode(*prepared->parts.env, *prepared->parts.agent,
                                         *world.oracle, prepared->parts.spec, uint64_t(i));
      nsr += out.score.navigation_success;
      ssr += out.score.selection_success;
      spl += out.score.spl;
      steps += out.steps;
      failures[core::failure_reason_name(out.failure)]++;
      ++done;
    }
  }
  state.counters["episodes"] = done;
  state.counters["nsr"] = done ? nsr / done : 0;
  state.counters["spl"] = done ? spl / done : 0;
  state.counters["ssr"] = done ? ssr / done : 0;
  state.counters["steps"] = done ? steps / done : 0;
  for (auto& [why, count] : failures) state.counters[why.empty() ? "success" : why] = count;
}
BENCHMARK(BM_Episodes)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace cogddn

BENCHMARK_MAIN();
