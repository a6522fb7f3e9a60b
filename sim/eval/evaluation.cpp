// Evaluation: [1] checks in start(), [2] the background run (prepare, sample, rounds of
// episodes, merges), [3] progress and summaries.
#include "sim/eval/evaluation.h"

#include <stdlib.h>

#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "core/catalog/category_table.h"
#include "core/common/clock.h"
#include "core/common/file_write.h"
#include "core/common/utf8.h"
#include "core/kb/store.h"
#include "core/match/instruction_set.h"
#include "core/runtime/agent_factory.h"
#include "sim/env/run_factory.h"
#include "sim/eval/episode_pool.h"
#include "sim/eval/episode_sampler.h"
#include "sim/eval/eval_kb.h"
#include "sim/eval/generator_check.h"
#include "sim/eval/plots.h"
#include "sim/eval/provenance.h"
#include "sim/eval/scene_split.h"
#include "sim/eval/summary.h"
#include "sim/house/house_ref.h"

namespace cogddn::sim {

namespace {

namespace fs = std::filesystem;

// Configuration keys that may change between a run and its resume.
const std::set<std::string> kResumeFree = {"jobs", "resume", "out_dir", "episodes_out", "label"};

std::optional<std::string> first_difference(const core::Json& a, const core::Json& b) {
  for (const auto& [key, value] : a.items()) {
    if (kResumeFree.count(key)) continue;
    if (!b.contains(key) || b[key] != value) return key;
  }
  for (const auto& [key, value] : b.items())
    if (!kResumeFree.count(key) && !a.contains(key)) return key;
  return std::nullopt;
}

bool file_has_content(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && fs::file_size(path, ec) > 0;
}

// The splits and instruction sets the cells need.
struct Splits {
  std::vector<std::string> seen_houses, unseen_houses;
  core::InstructionSet seen_instructions, unseen_instructions;
  std::vector<std::string> warnings;
};

core::Result<Splits> load_splits(const EvalConfig& c) {
  Splits s;
  bool scenes[2] = {false, false}, ins[2] = {false, false};
  for (const std::string& cell : eval_cells(c)) {
    scenes[cell.rfind("unseen-", 0) == 0] = true;
    ins[cell.size() >= 7 && cell.compare(cell.size() - 7, 7, "-unseen") == 0] = true;
  }
  if (scenes[0]) {
    auto h = expand_scene_split(c.seen_scenes);
    if (!h) return h.error().within("seen scenes");
    s.seen_houses = std::move(h).value();
  }
  if (scenes[1]) {
    auto h = expand_scene_split(c.unseen_scenes);
    if (!h) return h.error().within("unseen scenes");
    s.unseen_houses = std::move(h).value();
  }
  const auto& table = core::CategoryTable::builtin();
  if (ins[0]) {
    auto set = core::InstructionSet::load(instruction_spec(c, false), table);
    if (!set) return set.error().within("seen instructions");
    s.seen_instructions = std::move(set).value();
  }
  if (ins[1]) {
    auto set = core::InstructionSet::load(instruction_spec(c, true), table);
    if (!set) return set.error().within("unseen instructions");
    s.unseen_instructions = std::move(set).value();
  }
  if (size_t n = shared_houses(s.seen_houses, s.unseen_houses))
    s.warnings.push_back("the seen and unseen scene splits share " + std::to_string(n) + " houses");
  if (!s.seen_instructions.empty() && !s.unseen_instructions.empty()) {
    std::set<std::string> seen;
    for (const auto& i : s.seen_instructions.items()) seen.insert(i.text);
    size_t n = 0;
    for (const auto& i : s.unseen_instructions.items()) n += seen.count(i.text);
    if (n)
      s.warnings.push_back("the seen and unseen instruction splits share " + std::to_string(n) +
                           " instructions");
  }
  for (auto* houses : {&s.seen_houses, &s.unseen_houses})
    for (std::string& ref : *houses) ref = with_hidden_objects(ref, c.hidden_objects);
  return s;
}

core::Result<core::EpisodeSet> sample_all(const EvalConfig& c, const Splits& splits,
                                          WorldCache& worlds, int threads) {
  core::EpisodeSet set;
  const std::vector<std::string> cells = eval_cells(c);
  const int n = c.episodes_per_cell;
  core::Json cell_seeds = core::Json::object();
  for (int round = 1; round <= eval_rounds(c); ++round) {
    for (size_t p = 0; p < cells.size(); ++p) {
      const std::string& cell = cells[p];
      const bool unseen_scenes = cell.rfind("unseen-", 0) == 0;
      const bool unseen_ins = cell.compare(cell.size() - 7, 7, "-unseen") == 0;
      CellSampling spec;
      spec.cell = cell;
      spec.round = round;
      spec.count = n;
      spec.first_index = (int64_t(round - 1) * int64_t(cells.size()) + int64_t(p)) * n;
      spec.seed = c.seed;
      spec.houses = unseen_scenes ? &splits.unseen_houses : &splits.seen_houses;
      spec.instructions = unseen_ins ? &splits.unseen_instructions : &splits.seen_instructions;
      spec.max_steps = c.max_steps;
      spec.solvable_only = c.solvable_only;
      spec.threads = threads;
      auto draws = sample_cell(spec, worlds);
      if (!draws) return draws.error();
      cell_seeds[cell][std::to_string(round)] = core::seed_to_hex(draws->cell_seed);
      core::RejectedDraws& r = set.rejected[cell];
      r.unsolvable += draws->rejected.unsolvable;
      r.no_category += draws->rejected.no_category;
      for (core::EvalEpisode& e : draws->episodes) set.episodes.push_back(std::move(e));
    }
  }
  set.sampling = {{"seed", c.seed},
                  {"seen_scenes", c.seen_scenes},
                  {"unseen_scenes", c.unseen_scenes},
                  {"seen_instructions", instruction_spec(c, false)},
                  {"unseen_instructions", instruction_spec(c, true)},
                  {"episodes_per_cell", n},
                  {"rounds", eval_rounds(c)},
                  {"max_steps", c.max_steps},
                  {"solvable_only", c.solvable_only},
                  {"generator_version", c.hidden_objects ? kGeneratorVersion : 1},
                  {"cell_seeds", cell_seeds}};
  return set;
}

// A fresh private folder for an evaluation that was given no out_dir.
core::Result<std::string> make_temp_dir() {
  std::string templ = (fs::temp_directory_path() / "cogddn-eval-XXXXXX").string();
  if (!mkdtemp(templ.data())) return core::Error{templ, "cannot create a temporary folder"};
  return templ;
}

// The episodes of an episodes file and the number of rounds they span.
struct GivenEpisodes {
  core::EpisodeSet set;
  int rounds = 1;
};

// Reads config.episodes_file; errors when it spans other rounds than those asked for, or
// rounds that would have to be sharded.
core::Result<GivenEpisodes> read_given_episodes(const EvalConfig& config) {
  auto set = core::read_episode_set(config.episodes_file);
  if (!set) return set.error();
  if (auto ok = check_episode_houses(*set, config.episodes_file); !ok) return ok.error();
  int max_round = 1;
  for (const core::EvalEpisode& e : set->episodes) max_round = std::max(max_round, e.round);
  if (config.reflection_rounds > 0 && config.reflection_rounds != max_round)
    return core::Error{"reflection_rounds", std::to_string(config.reflection_rounds) +
                                                " rounds asked for, but " + config.episodes_file +
                                                " holds " + std::to_string(max_round)};
  if (config.shard_count > 1 && max_round > 1)
    return core::Error{"shard_count",
                       "the episodes file holds reflection rounds, which cannot be sharded"};
  return GivenEpisodes{std::move(set).value(), max_round};
}

// The generator version of the evaluation's generated houses; nullopt when it runs only in
// house files.
std::optional<int> eval_house_version(const EvalConfig& config,
                                      const std::optional<core::EpisodeSet>& given) {
  if (given) {
    for (const core::EvalEpisode& e : given->episodes)
      if (e.spec.house.rfind("gen:", 0) == 0) return recorded_generator_version(*given);
    return std::nullopt;
  }
  const bool generated =
      config.seen_scenes.rfind("gen:", 0) == 0 || config.unseen_scenes.rfind("gen:", 0) == 0;
  if (!generated) return std::nullopt;
  return config.hidden_objects ? kGeneratorVersion : 1;
}

struct SourceKb {
  core::KbSnapshot snapshot;
  std::string warning;  // the base came from unseen houses ("" when not)
};

// The knowledge base the episodes start from (an empty one without kb_path). A base built
// from houses of another generator version is refused; one built from unseen houses is
// warned about.
core::Result<SourceKb> load_source_kb(const EvalConfig& config, std::optional<int> house_version,
                                      const std::vector<std::string>& unseen_houses) {
  if (config.kb_path.empty()) return SourceKb{};
  core::KbOpenOptions options;
  options.create_if_missing = false;
  auto store = core::KbStore::open(config.kb_path, options);
  if (!store) return store.error().as_error().within("kb_path");
  if (house_version)
    if (auto ok = check_kb_houses(**store, *house_version); !ok)
      return ok.error().within("kb_path");
  auto snap = core::KbSnapshot::load(**store);
  if (!snap) return snap.error().as_error().within("kb_path");
  return SourceKb{std::move(snap).value(), kb_unseen_overlap_warning(**store, unseen_houses)};
}

// The houses of the unseen-scene cells.
std::vector<std::string> unseen_houses(const Splits& splits,
                                       const std::optional<core::EpisodeSet>& given) {
  if (!given) return splits.unseen_houses;
  std::set<std::string> houses;
  for (const core::EvalEpisode& e : given->episodes)
    if (e.cell.rfind("unseen-", 0) == 0) houses.insert(e.spec.house);
  return {houses.begin(), houses.end()};
}

// Where an evaluation writes.
struct OutDir {
  std::string path;
  bool temp = false;  // made for this evaluation and removed with it
};

// The output folder: out_dir (created when missing), or a temporary one without it.
core::Result<OutDir> make_out_dir(const EvalConfig& config) {
  if (config.out_dir.empty()) {
    auto dir = make_temp_dir();
    if (!dir) return dir.error();
    return OutDir{*dir, true};
  }
  std::error_code ec;
  fs::create_directories(config.out_dir, ec);
  if (ec) return core::Error{config.out_dir, "cannot create the output folder: " + ec.message()};
  return OutDir{config.out_dir, false};
}

// How a run ended; `error` is empty unless it failed.
struct RunEnd {
  EvalState state = EvalState::Finished;
  std::string error;
};

RunEnd failed(std::string message) {
  return {EvalState::Failed, std::move(message)};
}

// What a run holds open from preparation to its end. It closes only after finish(), in
// reverse order (the pool's snapshot, the base, the worlds, the factory).
struct RunResources {
  std::shared_ptr<RunFactory> factory;
  std::unique_ptr<WorldCache> worlds;
  std::vector<core::EvalEpisode> mine;   // this shard's episodes
  std::unique_ptr<core::KbStore> store;  // the evaluation's own base
  PoolSpec pool;
};

}  // namespace

core::Result<core::EpisodeSet> sample_episode_set(const EvalConfig& config, int threads) {
  if (auto ok = validate_eval_config(config); !ok) return ok.error();
  auto splits = load_splits(config);
  if (!splits) return splits.error();
  AssetResolver assets;
  if (!config.asset_db.empty()) {
    auto db = AssetDatabase::load(config.asset_db);
    if (!db) return db.error();
    assets = AssetResolver(core::CategoryTable::builtin(),
                           std::make_shared<const AssetDatabase>(std::move(db).value()));
  }
  WorldCache worlds(assets);
  return sample_all(config, *splits, worlds, threads);
}

// [1] -----------------------------------------------------------------------------------

struct Evaluation::State {
  EvalConfig config;
  Splits splits;
  std::optional<core::EpisodeSet> given;  // from episodes_file, or out_dir/episodes.json on resume
  std::optional<int> house_version;       // of the generated houses it runs in (none: files only)
  std::string out_dir;
  bool temp_out = false;
  std::string source_fingerprint;
  size_t source_entries = 0;
  std::vector<core::EpisodeResult> resumed;
  WritesByEpisode resumed_writes;

  mutable std::mutex mu;  // guards everything below
  std::condition_variable finished_cv;
  bool over = false;
  EvalState state = EvalState::Running;
  EvalPhase phase = EvalPhase::Preparing;
  std::string error;
  int round = 0;
  std::map<int64_t, core::EpisodeResult> results;
  WritesByEpisode writes;
  std::vector<core::EvalEpisode> episodes;
  long total = 0;
  std::map<std::string, core::RejectedDraws> rejected;
  core::Json kb_rounds = core::Json::array();
  long kb_entries_after = -1;
  std::string gl_renderer = "not started";
  core::Json cell_seeds = core::Json::object();
  PoolStats pool;
  std::string started_at, finished_at;
  core::SteadyClock::time_point t_start = core::SteadyClock::now(), t_running;
  double sampling_s = 0;
  bool running_started = false;
  long session_done = 0;
  double nsr_sum = 0, spl_sum = 0, ssr_sum = 0;
  std::FILE* results_file = nullptr;
  std::unique_ptr<KbWritesLog> writes_log;
  std::string sink_error;  // the first result of a pool run that could not be saved

  std::atomic<bool> cancel{false};

  SummaryInputs summary_inputs() const;    // mu held
  void add_result(core::EpisodeResult r);  // mu held

  // start()'s checks of the output folder, for a resume or a fresh run.
  core::Status resume_previous();
  core::Status begin_fresh();

  // The background run's steps, in order; each error ends the run as failed.
  RunEnd run_steps(RunResources& run);
  core::Status prepare(RunResources& run);
  core::Result<core::EpisodeSet> draw_episodes(WorldCache& worlds);
  core::Status take_episodes(RunResources& run, const core::EpisodeSet& set,
                             core::SteadyClock::time_point t_sampling);
  core::Status open_outputs(RunResources& run);
  std::optional<RunEnd> run_round(RunResources& run, int this_round);
  std::optional<RunEnd> run_pending(RunResources& run,
                                    const std::vector<core::EvalEpisode>& pending);
  void record_result(core::EpisodeResult r, std::vector<core::KbEntry> entries);
  void set_phase(EvalPhase next, int round_number = 0);
  void finish(const RunEnd& end);
};

void Evaluation::State::add_result(core::EpisodeResult r) {
  nsr_sum += r.navigation_success;
  ssr_sum += r.selection_success;
  spl_sum += r.spl;
  results[r.episode.index] = std::move(r);
}

core::Result<std::unique_ptr<Evaluation>> Evaluation::start(EvalConfig config) {
  if (auto ok = validate_eval_config(config); !ok) return ok.error();
  auto s = std::make_unique<State>();
  s->started_at = utc_now();

  if (!config.episodes_file.empty()) {
    auto given = read_given_episodes(config);
    if (!given) return given.error();
    if (config.reflection_rounds == 0 && given->rounds > 1)
      config.reflection_rounds = given->rounds;
    s->given = std::move(given->set);
  } else {
    auto splits = load_splits(config);
    if (!splits) return splits.error();
    s->splits = std::move(splits).value();
  }
  s->config = std::move(config);

  s->house_version = eval_house_version(s->config, s->given);
  auto source = load_source_kb(s->config, s->house_version, unseen_houses(s->splits, s->given));
  if (!source) return source.error();
  s->source_fingerprint = source->snapshot.fingerprint();
  s->source_entries = source->snapshot.size();
  if (!source->warning.empty()) s->splits.warnings.push_back(source->warning);

  auto out = make_out_dir(s->config);
  if (!out) return out.error();
  s->out_dir = out->path;
  s->temp_out = out->temp;
  if (auto ok = s->config.resume ? s->resume_previous() : s->begin_fresh(); !ok) return ok.error();

  std::unique_ptr<Evaluation> e(new Evaluation(std::move(s)));
  e->worker_ = std::thread([raw = e.get()] { raw->run(); });
  return e;
}

// The folder's eval.json must describe this run; its results (rewritten without a torn
// last line), logged writes and episodes carry on.
core::Status Evaluation::State::resume_previous() {
  const std::string results_path = out_dir + "/results.jsonl";
  const std::string eval_path = out_dir + "/eval.json";
  if (!fs::exists(eval_path))
    return core::Error{eval_path, "nothing to resume: the folder holds no evaluation"};
  auto previous = core::read_json_file(eval_path);
  if (!previous) return previous.error();
  if (!previous->contains("config")) return core::Error{eval_path, "missing \"config\""};
  if (auto key = first_difference((*previous)["config"], eval_config_to_json(config)))
    return core::Error{"resume", "\"" + *key + "\" differs from the run being resumed (" +
                                     eval_path + "): resume with the same settings"};
  if (previous->value("kb_fingerprint", std::string()) != source_fingerprint)
    return core::Error{"resume",
                       "the knowledge base " + config.kb_path + " changed since the run began"};
  if (fs::exists(results_path)) {
    auto done = core::read_results_jsonl(results_path);
    if (!done) return done.error();
    auto merged = core::merge_results(std::move(done).value());
    if (!merged) return merged.error().within(results_path);
    resumed = std::move(merged).value();
    // A kill inside a write leaves a torn last line; appending after it would glue the
    // next result onto it and make the file unreadable at the next resume.
    if (auto w = write_results_jsonl(results_path, resumed); !w) return w.error();
  }
  auto logged = read_kb_writes(out_dir + "/kb_writes.jsonl");
  if (!logged) return logged.error();
  resumed_writes = std::move(logged).value();
  if (!given && fs::exists(out_dir + "/episodes.json")) {
    auto set = core::read_episode_set(out_dir + "/episodes.json");
    if (!set) return set.error();
    given = std::move(set).value();
  }
  return core::Ok{};
}

// A folder that holds results needs resume; otherwise stale logs go and eval.json is written.
core::Status Evaluation::State::begin_fresh() {
  const std::string results_path = out_dir + "/results.jsonl";
  if (file_has_content(results_path))
    return core::Error{
        results_path,
        "already holds results: pass --resume to continue them, or choose another --out"};
  for (const char* stale : {"/kb_writes.jsonl", "/results.jsonl"}) fs::remove(out_dir + stale);
  const core::Json eval = {{"config", eval_config_to_json(config)},
                           {"kb_fingerprint", source_fingerprint},
                           {"started_at", started_at}};
  if (auto w = core::write_file_atomic(out_dir + "/eval.json", eval.dump(2) + "\n"); !w)
    return w.error();
  return core::Ok{};
}

Evaluation::Evaluation(std::unique_ptr<State> state) : s_(std::move(state)) {}

Evaluation::~Evaluation() {
  cancel();
  if (worker_.joinable()) worker_.join();
  if (s_->results_file) std::fclose(s_->results_file);
  s_->writes_log.reset();
  if (s_->temp_out) {
    std::error_code ec;
    fs::remove_all(s_->out_dir, ec);
  }
}

// [2] -----------------------------------------------------------------------------------

// Every end of the run, an exception's too, goes through finish() and then closes the run's
// resources before `over` is set: wait() must return only once the evaluation's knowledge
// base is closed and no file is touched again.
void Evaluation::run() {
  State& s = *s_;
  try {
    RunResources resources;
    s.finish(s.run_steps(resources));
  } catch (const std::exception& e) {
    s.finish(failed(std::string("internal error: ") + e.what()));
  }
  std::lock_guard lock(s.mu);
  s.over = true;
  s.finished_cv.notify_all();
}

// Preparation, the episodes, the outputs, then the rounds; the value says how the run ended.
RunEnd Evaluation::State::run_steps(RunResources& run) {
  if (auto ok = prepare(run); !ok) return failed(ok.error().message());

  // The episodes.
  set_phase(EvalPhase::Sampling);
  const auto t_sampling = core::SteadyClock::now();
  run.worlds = std::make_unique<WorldCache>(run.factory->assets());
  auto set = draw_episodes(*run.worlds);
  if (!set) return failed(set.error().message());
  if (auto ok = take_episodes(run, *set, t_sampling); !ok) return failed(ok.error().message());

  if (auto ok = open_outputs(run); !ok) return failed(ok.error().message());
  for (int this_round = 1; this_round <= eval_rounds(config); ++this_round)
    if (std::optional<RunEnd> end = run_round(run, this_round)) return *end;
  auto count = run.store->count();
  {
    std::lock_guard lock(mu);
    kb_entries_after = count ? long(*count) : -1;
  }
  return {EvalState::Finished, ""};
}

// Preparation: the asset resolver and meshes, and the matcher trained once up front so
// that training errors show before any episode and training time is not in the rates.
core::Status Evaluation::State::prepare(RunResources& run) {
  RunFactorySpec fspec;
  fspec.asset_db = config.asset_db;
  fspec.mesh_models = !config.primitives;
  auto factory = RunFactory::create(fspec);
  if (!factory) return factory.error();
  run.factory = std::move(factory).value();
  core::AgentConfig& agent = run.pool.agent;
  agent = config.agent;
  agent.train_instructions = effective_train_instructions(config);
  if (agent.agent == "cogddn")
    if (auto m = core::shared_matcher(agent.train_instructions); !m) return m.error();
  run.pool.jobs = config.jobs;
  run.pool.meshes = run.factory->meshes();
  run.pool.camera = run.factory->spec().camera;
  return core::Ok{};
}

// The episodes given (a file, or the run being resumed) or drawn now, written to
// out_dir/episodes.json and to episodes_out.
core::Result<core::EpisodeSet> Evaluation::State::draw_episodes(WorldCache& worlds) {
  core::EpisodeSet set;
  if (given) {
    set = *given;
  } else {
    auto sampled = sample_all(config, splits, worlds, config.jobs);
    if (!sampled) return sampled.error();
    set = std::move(sampled).value();
  }
  if (auto w = core::write_episode_set(set, out_dir + "/episodes.json"); !w) return w.error();
  if (!config.episodes_out.empty())
    if (auto w = core::write_episode_set(set, config.episodes_out); !w) return w.error();
  return set;
}

// This shard's episodes of `set`, which must hold every resumed result's; progress starts
// from the resumed results.
core::Status Evaluation::State::take_episodes(RunResources& run, const core::EpisodeSet& set,
                                              core::SteadyClock::time_point t_sampling) {
  for (const core::EvalEpisode& e : set.episodes)
    if (e.index % config.shard_count == config.shard_index) run.mine.push_back(e);
  std::map<int64_t, const core::EvalEpisode*> by_index;
  for (const core::EvalEpisode& e : run.mine) by_index[e.index] = &e;
  for (const core::EpisodeResult& r : resumed) {
    auto it = by_index.find(r.episode.index);
    if (it == by_index.end() || it->second->spec.id != r.episode.spec.id)
      return core::Error{"results.jsonl",
                         "episode " + r.episode.spec.id + " is not one of this evaluation's"};
  }
  std::lock_guard lock(mu);
  episodes = run.mine;
  total = long(run.mine.size());
  rejected = set.rejected;
  cell_seeds = set.sampling.value("cell_seeds", core::Json::object());
  sampling_s = core::ms_since(t_sampling) / 1000;
  for (const core::EpisodeResult& r : resumed) add_result(r);
  writes = resumed_writes;
  return core::Ok{};
}

// The evaluation's own knowledge base and the append-only logs.
core::Status Evaluation::State::open_outputs(RunResources& run) {
  auto store = open_eval_kb(config.kb_path, out_dir + "/kb.sqlite");
  if (!store) return store.error();
  run.store = std::move(store).value();
  // Its reflections come from this evaluation's houses.
  if (house_version)
    if (auto ok = run.store->set_meta("generator_version", *house_version); !ok)
      return ok.error().as_error();
  auto log = KbWritesLog::open(out_dir + "/kb_writes.jsonl");
  if (!log) return log.error();
  writes_log = std::move(log).value();
  results_file = std::fopen((out_dir + "/results.jsonl").c_str(), "ab");
  if (!results_file) return core::Error{out_dir + "/results.jsonl", "cannot open for appending"};
  return core::Ok{};
}

// One round: its pending episodes run over the base as the round began, then their writes
// are merged in episode order. A value when the run ends in this round.
std::optional<RunEnd> Evaluation::State::run_round(RunResources& run, int this_round) {
  std::vector<core::EvalEpisode> pending;
  std::vector<int64_t> indices;
  for (const core::EvalEpisode& e : run.mine) {
    if (e.round != this_round) continue;
    indices.push_back(e.index);
    std::lock_guard lock(mu);
    if (!results.count(e.index)) pending.push_back(e);
  }
  auto snap = core::KbSnapshot::load(*run.store);
  if (!snap) return failed(snap.error().message());
  run.pool.kb = std::move(snap).value();
  {
    std::lock_guard lock(mu);
    kb_rounds.push_back({{"round", this_round},
                         {"fingerprint", run.pool.kb.fingerprint()},
                         {"entries", run.pool.kb.size()}});
    phase = EvalPhase::Running;
    round = this_round;
    if (!running_started) running_started = true, t_running = core::SteadyClock::now();
  }
  if (!pending.empty())
    if (std::optional<RunEnd> end = run_pending(run, pending)) return end;
  set_phase(EvalPhase::Merging, this_round);
  WritesByEpisode logged;
  {
    std::lock_guard lock(mu);
    logged = writes;
  }
  if (auto m = merge_logged_writes(*run.store, logged, indices); !m)
    return failed(m.error().message());
  return std::nullopt;
}

// Runs `pending` on the pool and adds up what it measured. A value when the run ends here:
// the pool failed, a result could not be saved, or the run was cancelled.
std::optional<RunEnd> Evaluation::State::run_pending(
    RunResources& run, const std::vector<core::EvalEpisode>& pending) {
  auto sink = [this](core::EpisodeResult r, std::vector<core::KbEntry> entries) {
    record_result(std::move(r), std::move(entries));
  };
  auto stats = run_episode_pool(pending, run.pool, *run.worlds, sink, cancel);
  std::string sink_failure;
  {
    std::lock_guard lock(mu);
    if (stats) {
      if (!stats->gl_renderer.empty()) gl_renderer = stats->gl_renderer;
      pool.renderers_built += stats->renderers_built;
      pool.renderer_build_ms += stats->renderer_build_ms;
      pool.episode_ms += stats->episode_ms;
      pool.episodes_run += stats->episodes_run;
    }
    sink_failure = sink_error;
  }
  if (!stats) return failed(stats.error().message());
  if (!sink_failure.empty()) return failed(sink_failure);
  if (cancel) return RunEnd{EvalState::Cancelled, ""};
  return std::nullopt;
}

// The pool's sink, on its worker threads: appends the result to results.jsonl and its
// writes to kb_writes.jsonl, keeping the first failure in sink_error.
void Evaluation::State::record_result(core::EpisodeResult r, std::vector<core::KbEntry> entries) {
  const int64_t index = r.episode.index;
  // Logged even when empty: a later line replaces an earlier one of a run cut short.
  auto logged = writes_log->append(index, r.episode.round, entries);
  const std::string line = core::json_text(core::episode_result_to_json(r)) + "\n";
  std::lock_guard lock(mu);
  if (!logged && sink_error.empty()) sink_error = logged.error().message();
  if (std::fwrite(line.data(), 1, line.size(), results_file) != line.size() ||
      std::fflush(results_file) != 0)
    if (sink_error.empty()) sink_error = out_dir + "/results.jsonl: cannot append";
  writes[index] = {r.episode.round, std::move(entries)};
  add_result(std::move(r));
  session_done++;
}

void Evaluation::State::set_phase(EvalPhase next, int round_number) {
  std::lock_guard lock(mu);
  phase = next;
  if (round_number) round = round_number;
}

// Records how the run ended, then writes results.jsonl in episode order, the summary files
// and the reflection plot (into a temporary folder only when finished).
void Evaluation::State::finish(const RunEnd& end) {
  std::vector<core::EpisodeResult> done;
  {
    std::lock_guard lock(mu);
    state = end.state;
    error = end.error;
    phase = EvalPhase::None;
    finished_at = utc_now();
    if (results_file) std::fclose(results_file), results_file = nullptr;
    for (const auto& [_, r] : results) done.push_back(r);
  }
  if (temp_out && end.state != EvalState::Finished) return;
  // Only the worker writes these files, so they need no lock once results are copied.
  if (!done.empty()) write_results_jsonl(out_dir + "/results.jsonl", done);
  SummaryInputs in;
  {
    std::lock_guard lock(mu);
    in = summary_inputs();
  }
  write_summary_files(out_dir, in);
  const core::EvalMetrics m = core::aggregate(in.results);
  if (m.rounds.size() > 1 || config.reflection_rounds > 0)
    core::write_png(plot_reflection_rounds(m.rounds, eval_label(config)),
                    out_dir + "/reflection.png");
}

// [3] -----------------------------------------------------------------------------------

SummaryInputs Evaluation::State::summary_inputs() const {
  SummaryInputs in;
  in.config = config;
  for (const auto& [_, r] : results) in.results.push_back(r);
  in.state = state;
  in.total_episodes = total;
  in.rejected = rejected;
  in.error = error;
  in.warnings = splits.warnings;
  in.kb = {{"source", config.kb_path.empty() ? "(none: an empty base)" : config.kb_path},
           {"source_fingerprint", source_fingerprint},
           {"source_entries", source_entries},
           {"kb_use", std::string(core::kb_use_name(config.agent.kb_use))},
           {"file", temp_out ? "" : out_dir + "/kb.sqlite"},
           {"rounds", kb_rounds}};
  if (kb_entries_after >= 0) in.kb["entries_after"] = kb_entries_after;
  const double running_s = running_started ? core::ms_since(t_running) / 1000 : 0;
  in.timing = {
      {"started_at", started_at},
      {"finished_at", finished_at},
      {"wall_s", core::ms_since(t_start) / 1000},
      {"sampling_s", sampling_s},
      {"running_s", running_s},
      {"jobs", config.jobs},
      {"episodes_run", pool.episodes_run},
      {"episodes_per_s", running_s > 0 ? double(session_done) / running_s : 0.0},
      {"mean_episode_ms", pool.episodes_run ? pool.episode_ms / double(pool.episodes_run) : 0.0},
      {"renderers_built", pool.renderers_built},
      {"renderer_build_ms", pool.renderer_build_ms}};
  in.provenance = build_provenance();
  in.provenance["gl_renderer"] = gl_renderer;
  in.provenance["seeds"] = {{"seed", config.seed}, {"cells", cell_seeds}};
  in.provenance["train_instructions"] = effective_train_instructions(config).empty()
                                            ? "assets/demands.json:seen"
                                            : effective_train_instructions(config);
  return in;
}

EvalProgress Evaluation::progress() const {
  std::lock_guard lock(s_->mu);
  EvalProgress p;
  p.state = s_->state;
  p.phase = s_->phase;
  p.error = s_->error;
  p.round = s_->round;
  p.rounds = eval_rounds(s_->config);
  p.done = int(s_->results.size());
  p.total = int(s_->total);
  if (p.done > 0) {
    p.nsr = s_->nsr_sum / p.done;
    p.spl = s_->spl_sum / p.done;
    p.ssr = s_->ssr_sum / p.done;
  }
  if (s_->running_started && s_->session_done > 0) {
    const double t = core::ms_since(s_->t_running) / 1000;
    p.episodes_per_s = t > 0 ? double(s_->session_done) / t : 0;
    if (p.episodes_per_s > 0) p.eta_s = double(std::max(0, p.total - p.done)) / p.episodes_per_s;
  }
  return p;
}

void Evaluation::cancel() {
  s_->cancel = true;
}

void Evaluation::wait() {
  std::unique_lock lock(s_->mu);
  s_->finished_cv.wait(lock, [&] { return s_->over; });
}

core::Json Evaluation::summary_json() const {
  std::lock_guard lock(s_->mu);
  return make_summary(s_->summary_inputs());
}

core::Json Evaluation::results_json() const {
  std::lock_guard lock(s_->mu);
  core::Json out = core::Json::array();
  for (const auto& [_, r] : s_->results) out.push_back(core::episode_result_to_json(r));
  return out;
}

std::vector<core::EpisodeResult> Evaluation::results() const {
  std::lock_guard lock(s_->mu);
  std::vector<core::EpisodeResult> out;
  for (const auto& [_, r] : s_->results) out.push_back(r);
  return out;
}

const EvalConfig& Evaluation::config() const {
  return s_->config;
}

std::vector<core::EvalEpisode> Evaluation::episodes() const {
  std::lock_guard lock(s_->mu);
  return s_->episodes;
}

}  // namespace cogddn::sim
