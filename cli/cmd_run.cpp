// cogddn run: one episode, printing the chain of thought step by step, into a run directory.
#include <cstdio>

#include "cli/agent_flags.h"
#include "cli/commands.h"
#include "core/kb/retrieval.h"
#include "core/kb/store.h"
#include "core/loop/episode_runner.h"
#include "core/reason/openai/usage.h"
#include "core/session/run_writer.h"
#include "sim/env/run_factory.h"
#include "sim/env/run_recorder.h"
#include "sim/house/house_ref.h"

namespace cogddn::cli {

namespace {

struct RunOptions {
  std::string house;
  long seed = -1;
  std::string demand;
  std::string goals;
  std::string start;
  std::string out;
  std::string kb;
  std::string asset_db;
  int max_steps = core::kDefaultMaxSteps;
  bool quiet = false;
  bool primitives = false;
  bool hidden_objects = true;
};

std::string actions_text(const std::vector<core::Action>& a) {
  std::string out;
  for (size_t i = 0; i < a.size(); ++i) {
    size_t j = i;
    while (j + 1 < a.size() && a[j + 1] == a[i]) ++j;
    if (!out.empty()) out += ", ";
    out += std::string(core::action_name(a[i])) + (j > i ? " x" + std::to_string(j - i + 1) : "");
    i = j;
  }
  return out.empty() ? "-" : out;
}

void print_step(const core::StepRecord& r) {
  std::printf("\nstep %d  [%s]  %s\n", r.step, core::step_process_name(r.process),
              core::to_string(r.pose).c_str());
  std::string seen;
  for (const core::Detection& d : r.detections) {
    if (!seen.empty()) seen += ", ";
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s %.1fm %+.0fdeg", d.category.c_str(), d.distance_m,
                  d.bearing_deg);
    seen += buf;
  }
  if (!seen.empty()) std::printf("  sees     %s\n", seen.c_str());
  if (!r.matched.empty()) {
    std::string m;
    for (const core::Match& x : r.matched) m += (m.empty() ? "" : ", ") + x.category;
    std::printf("  matched  %s\n", m.c_str());
  } else if (!r.match_explanation.empty() && r.process != core::StepProcess::ExploreQueued) {
    std::printf("  match    %s\n", r.match_explanation.c_str());
  }
  if (r.hindrance)
    std::printf("  HINDRANCE %s: %s\n", core::hindrance_name(r.hindrance->kind),
                r.hindrance->detail.c_str());
  for (const core::Exchange& e : r.thought.exchanges)
    if (!e.error.empty())
      std::printf("  !  %s %s%s: %s\n", e.role.c_str(), e.model.c_str(),
                  e.fallback ? " (fallback)" : "", e.error.c_str());
  if (!r.thought.description.empty()) std::printf("  D  %s\n", r.thought.description.c_str());
  if (!r.thought.reasoning.empty()) std::printf("  R  %s\n", r.thought.reasoning.c_str());
  std::printf("  S  %s", actions_text(r.thought.decision).c_str());
  if (r.action)
    std::printf("  ->  %s%s", std::string(core::action_name(*r.action)).c_str(),
                r.action_success ? "" : (" (failed: " + r.action_message + ")").c_str());
  if (r.thought.kb_entry) std::printf("  [kb #%lld]", (long long)*r.thought.kb_entry);
  for (int64_t id : r.kb_written) std::printf("  [wrote kb %lld]", (long long)id);
  std::printf("\n");
}

// --start x,z[,yaw,horizon]: two or four numbers, nothing else.
core::Pose parse_start(const std::string& text) {
  const std::vector<std::string> parts = split_list(text);
  std::vector<double> v;
  for (const std::string& p : parts) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(p, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != p.size())
      throw CommandError{"--start: \"" + p + "\" is not a number (expected x,z[,yaw,horizon])"};
    v.push_back(x);
  }
  if (v.size() != 2 && v.size() != 4)
    throw CommandError{"--start: expected x,z or x,z,yaw,horizon, got " + std::to_string(v.size()) +
                       " values in \"" + text + "\""};
  const int yaw = v.size() == 4 ? int(v[2]) : 0, horizon = v.size() == 4 ? int(v[3]) : 0;
  return core::Pose{{v[0], v[1]}, core::wrap_yaw(yaw), horizon};
}

// What the flags ask to run.
sim::RunRequest run_request(const RunOptions& o, const AgentFlags& flags) {
  sim::RunRequest req;
  req.house = !o.house.empty()
                  ? o.house
                  : sim::with_hidden_objects("gen:" + std::to_string(o.seed < 0 ? 0 : o.seed),
                                             o.hidden_objects);
  req.demand = o.demand;
  req.goals = split_list(o.goals);
  req.max_steps = o.max_steps;
  req.seed = uint64_t(o.seed < 0 ? 0 : o.seed);
  req.agent = agent_config_from_flags(flags, o.hidden_objects);
  if (!o.start.empty()) req.start = parse_start(o.start);
  return req;
}

// An interactive run reads the live store (core/kb/kb_reader.h) and stores its reflections;
// a failed write lands in `error`. No --kb: none.
sim::KbBinding live_kb(const std::string& path, std::string& error) {
  if (path.empty()) return sim::KbBinding::none();
  auto s = core::KbStore::open(path);
  if (!s) throw CommandError{s.error().message()};
  std::shared_ptr<core::KbStore> store = std::move(s).value();
  auto retriever = core::KbRetriever::open(*store);
  if (!retriever) throw CommandError{retriever.error().message()};
  return sim::KbBinding::live(store, std::move(retriever).value(), [&error](const auto& ids) {
    if (!ids) error = ids.error().message();
  });
}

// run.json's outcome.
core::Json outcome_json(const core::EpisodeOutcome& out) {
  return {{"outcome",
           {{"steps", out.steps},
            {"nsr", out.score.navigation_success},
            {"ssr", out.score.selection_success},
            {"spl", out.score.spl},
            {"path_length_m", out.end.path_length_m},
            {"shortest_length_m", out.end.shortest_length_m},
            {"nearest_goal_m", out.score.nearest_goal_m},
            {"failure", core::failure_reason_name(out.failure)},
            {"kb_written", out.experiences.size()},
            {"wall_ms", out.wall_ms},
            {"usage", core::usage_to_json(core::sum_usage(out))}}}};
}

void run_command(const RunOptions& o, const AgentFlags& flags) {
  sim::RunRequest req = run_request(o, flags);
  sim::RunFactorySpec fspec;
  fspec.asset_db = o.asset_db;
  fspec.mesh_models = !o.primitives;
  auto factory = sim::RunFactory::create(fspec);
  if (!factory) throw CommandError{factory.error().message()};
  auto world = (*factory)->world(req.house);
  if (!world) throw CommandError{world.error().message()};

  const std::string dir = o.out.empty() ? core::new_run_dir("runs", o.demand) : o.out;
  req.frame_path_prefix = sim::RunRecorder::frame_prefix_of(dir);

  std::string kb_error;
  const sim::KbBinding kb = live_kb(o.kb, kb_error);
  auto prepared = (*factory)->prepare_in(*world, req, kb);
  if (!prepared) throw CommandError{prepared.error().message()};
  const core::EpisodeSpec spec = prepared->parts.spec;
  // Only now, so that a run that could not be assembled leaves no folder behind.
  auto recorder = sim::RunRecorder::create(dir, world->house);
  if (!recorder) throw CommandError{recorder.error().message()};
  sim::RunRecorder& rec = **recorder;

  std::string goals;
  for (const std::string& g : spec.goal_categories) goals += (goals.empty() ? "" : ", ") + g;
  if (!o.quiet)
    std::printf(
        "house %s, demand \"%s\"\n  goals (for scoring only; the agent never sees them): %s%s\n  "
        "start %s, agent %s\n",
        spec.house.c_str(), spec.demand.c_str(), goals.c_str(),
        prepared->goals_inferred ? " (inferred by the matcher)" : "",
        core::to_string(spec.start).c_str(), core::agent_config_to_json(req.agent).dump().c_str());
  if (auto st = rec.start(sim::run_header(spec, prepared->goals_inferred, req.agent)); !st)
    throw CommandError{st.error().message()};

  auto env = std::move(prepared->parts.env);
  auto agent = std::move(prepared->parts.agent);
  std::string write_error;
  auto on_step = [&](const core::StepRecord& r) {
    if (auto st = rec.record(r); !st && write_error.empty()) write_error = st.error().message();
    if (!o.quiet) print_step(r);
    return write_error.empty();
  };
  const core::EpisodeOutcome out =
      core::run_episode(*env, *agent, *prepared->world.oracle, spec, req.seed, on_step);
  if (!write_error.empty()) throw CommandError{write_error};
  if (kb.sink && !out.experiences.empty()) kb.sink(out.experiences);
  if (!kb_error.empty()) throw CommandError{kb_error};

  if (auto st = rec.finish(spec.goal_categories, outcome_json(out)); !st)
    throw CommandError{st.error().message()};
  std::printf("\n%s after %d steps: NSR %d, SSR %d, SPL %.3f (path %.2f m, shortest %.2f m)%s%s\n",
              out.score.navigation_success ? "SUCCESS" : "FAILED", out.steps,
              int(out.score.navigation_success), int(out.score.selection_success), out.score.spl,
              out.end.path_length_m, out.end.shortest_length_m,
              out.failure == core::FailureReason::None ? "" : ", ",
              core::failure_reason_name(out.failure));
  if (const core::UsageTotals u = core::sum_usage(out); !u.empty())
    std::printf("%s\n", core::usage_text(u).c_str());
  std::printf("run directory: %s (trace.jsonl, frames/, topdown.png)\n", dir.c_str());
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run one episode and print its chain of thought");
  auto* seed = run->add_option("--seed", o->seed, "Generate the house from this seed (gen:N)")
                   ->check(CLI::NonNegativeNumber);
  add_hidden_objects_option(run, o->hidden_objects);
  run->add_option("--house", o->house,
                  "House reference: gen:N, a ProcTHOR .json, or houses.jsonl.gz#i")
      ->excludes(seed);
  run->add_option("--demand", o->demand, "The need in plain words, e.g. \"I am thirsty\"")
      ->required();
  run->add_option("--goals", o->goals,
                  "Goal categories for scoring (default: from the demand sets, else inferred)");
  run->add_option("--start", o->start,
                  "Start pose x,z[,yaw,horizon] (default: the house's start pose)");
  run->add_option("--max-steps", o->max_steps, "Step limit")->check(CLI::Range(1, 10000));
  run->add_option("--out", o->out, "Run directory (default: a fresh folder under runs/)");
  run->add_option("--kb", o->kb, "Knowledge base (SQLite) to consult and to store reflections in");
  run->add_option("--asset-db", o->asset_db, "ProcTHOR asset-database.json for ProcTHOR houses");
  run->add_flag("--quiet", o->quiet, "Print only the outcome");
  run->add_flag("--primitives", o->primitives,
                "Draw objects as primitives (skip the furniture meshes)");
  auto flags = add_agent_flags(*run);
  run->callback([o, flags] { run_command(*o, *flags); });
}

}  // namespace cogddn::cli
