#include "sim/eval/replay.h"

#include <unistd.h>

#include <filesystem>

#include "core/eval/aggregate.h"
#include "core/eval/episodes_file.h"
#include "core/loop/episode_runner.h"
#include "sim/env/run_factory.h"
#include "sim/env/run_recorder.h"
#include "sim/eval/episode_pool.h"
#include "sim/eval/eval_kb.h"

namespace cogddn::sim {

namespace fs = std::filesystem;

core::Result<EvalDir> read_eval_dir(const std::string& dir) {
  EvalDir out;
  out.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return core::Error{dir, "not an evaluation folder"};
  if (fs::exists(dir + "/summary.json")) {
    auto s = core::read_json_file(dir + "/summary.json");
    if (!s) return s.error();
    out.summary = *s;
  }
  core::Json config;
  if (fs::exists(dir + "/eval.json")) {
    auto e = core::read_json_file(dir + "/eval.json");
    if (!e) return e.error();
    config = e->value("config", core::Json());
  } else if (out.summary.is_object() && out.summary.contains("provenance")) {
    config = out.summary["provenance"].value("config", core::Json());
  }
  if (!config.is_object())
    return core::Error{dir, "holds neither eval.json nor a summary.json with the configuration"};
  auto c = eval_config_from_json(core::JsonView(config, "config"));
  if (!c) return c.error().within(dir);
  out.config = std::move(c).value();
  if (fs::exists(dir + "/results.jsonl")) {
    auto r = core::read_results_jsonl(dir + "/results.jsonl");
    if (!r) return r.error();
    auto merged = core::merge_results(std::move(r).value());
    if (!merged) return merged.error();
    out.results = std::move(merged).value();
  }
  if (fs::exists(dir + "/episodes.json")) {
    auto set = core::read_episode_set(dir + "/episodes.json");
    if (!set) return set.error();
    out.episodes = std::move(set->episodes);
  } else {
    for (const core::EpisodeResult& r : out.results) out.episodes.push_back(r.episode);
  }
  return out;
}

core::Result<ReplayOutcome> replay_episode(const EvalDir& eval, const std::string& episode_id,
                                           const std::string& run_dir) {
  const core::EvalEpisode* episode = nullptr;
  for (const core::EvalEpisode& e : eval.episodes)
    if (e.spec.id == episode_id) episode = &e;
  if (!episode)
    return core::Error{eval.dir,
                       "no episode \"" + episode_id + "\" (ids look like seen-unseen/0042)"};
  ReplayOutcome out;
  for (const core::EpisodeResult& r : eval.results)
    if (r.episode.index == episode->index) out.recorded = r;

  // The snapshot the episode's round read: the source base plus earlier rounds' writes.
  auto writes = read_kb_writes(eval.dir + "/kb_writes.jsonl");
  if (!writes) return writes.error();
  const std::string scratch =
      (fs::temp_directory_path() / ("cogddn-replay-" + std::to_string(::getpid()) + ".sqlite"))
          .string();
  auto kb = snapshot_for_round(eval.config.kb_path, *writes, episode->round, scratch);
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(scratch + suffix, ec);
  if (!kb) return kb.error();

  RunFactorySpec fspec;
  fspec.asset_db = eval.config.asset_db;
  fspec.mesh_models = !eval.config.primitives;
  auto factory = RunFactory::create(fspec);
  if (!factory) return factory.error();
  auto world = (*factory)->world(episode->spec.house);
  if (!world) return world.error();
  auto recorder = RunRecorder::create(run_dir, world->house);
  if (!recorder) return recorder.error();
  RunRecorder& rec = **recorder;
  RunRequest req;
  req.house = episode->spec.house;
  req.demand = episode->spec.demand;
  req.goals = episode->spec.goal_categories;
  req.start = episode->spec.start;
  req.max_steps = episode->spec.max_steps;
  req.seed = episode->seed;
  req.agent = eval.config.agent;
  req.agent.train_instructions = effective_train_instructions(eval.config);
  req.episode_id = episode->spec.id;
  req.frame_path_prefix = rec.frame_prefix();
  // The episode read its round's frozen snapshot; so does its replay.
  auto prepared = (*factory)->prepare_in(*world, req, KbBinding::frozen(*kb));
  if (!prepared) return prepared.error();

  core::Json header = run_header(episode->spec, false, req.agent);
  header["evaluation"] = {{"dir", eval.dir}, {"episode", core::eval_episode_to_json(*episode)}};
  if (auto s = rec.start(header); !s) return s.error();
  std::optional<core::Error> write_error;
  auto on_step = [&](const core::StepRecord& r) {
    if (auto s = rec.record(r); !s && !write_error) write_error = s.error();
    return !write_error;
  };
  core::EpisodeOutcome run =
      core::run_episode(*prepared->parts.env, *prepared->parts.agent, *world->oracle,
                        prepared->parts.spec, episode->seed, on_step);
  if (write_error) return *write_error;

  out.result = episode_result(*episode, run);
  const core::EpisodeResult& r = out.result;
  if (out.recorded)
    out.matches_recorded = out.recorded->steps == r.steps &&
                           out.recorded->navigation_success == r.navigation_success &&
                           out.recorded->selection_success == r.selection_success &&
                           out.recorded->path_length_m == r.path_length_m &&
                           out.recorded->failure == r.failure;
  const core::Json outcome = {{"outcome",
                               {{"steps", r.steps},
                                {"nsr", r.navigation_success},
                                {"ssr", r.selection_success},
                                {"spl", r.spl},
                                {"path_length_m", r.path_length_m},
                                {"shortest_length_m", r.shortest_length_m},
                                {"failure", r.failure},
                                {"kb_written", r.kb_written},
                                {"wall_ms", run.wall_ms},
                                {"matches_evaluation", out.matches_recorded}}}};
  if (auto s = rec.finish(episode->spec.goal_categories, outcome); !s) return s.error();
  out.run_dir = run_dir;
  // The frames are on disk now; records without them keep a replay's memory small.
  for (core::StepRecord& rec : run.records) rec.frame.reset();
  out.records = std::move(run.records);
  return out;
}

}  // namespace cogddn::sim
