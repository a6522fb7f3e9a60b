// cogddn eval: benchmark evaluations (one configuration, the baselines-and-ablations table,
// or the replay of one episode), with a live progress bar on a terminal.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "cli/agent_flags.h"
#include "cli/commands.h"
#include "core/common/clock.h"
#include "core/eval/table_format.h"
#include "core/reason/openai/reasoner_factory.h"
#include "sim/eval/evaluation.h"
#include "sim/eval/replay.h"
#include "sim/eval/summary.h"
#include "sim/eval/table.h"

namespace cogddn::cli {

namespace {

struct EvalOptions {
  std::string seen_scenes = "gen:0-199";
  std::string unseen_scenes = "gen:100000-100199";
  std::string seen_instructions, unseen_instructions;
  std::string cells = "all";
  int episodes = 50;
  int jobs = 1;
  uint64_t seed = 0;
  std::string out;
  std::string kb;
  int reflection_rounds = 0;
  std::string episodes_file, episodes_out;
  std::string shard = "0/1";
  std::string asset_db;
  bool resume = false;
  int max_steps = 100;
  bool primitives = false;
  bool solvable_only = false;
  bool hidden_objects = true;
  std::string label;
  bool table = false;
  std::string rows = "all";
  std::string replay;
  std::string from;
  double interval_s = 10;
  bool quiet = false;
};

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) {
  interrupted = true;
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    std::string item =
        s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void parse_shard(const std::string& text, sim::EvalConfig& c) {
  int i = -1, n = -1;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 0 || i >= n)
    throw CommandError{"--shard: expected i/N with 0 <= i < N (e.g. 3/8), got \"" + text + "\""};
  c.shard_index = i;
  c.shard_count = n;
}

sim::EvalConfig config_from(const EvalOptions& o, const AgentFlags& flags) {
  sim::EvalConfig c;
  c.agent = agent_config_from_flags(flags, o.hidden_objects);
  core::use_default_cache(
      c.agent.model_backend);  // evaluations cache model replies unless told not to
  c.seen_scenes = o.seen_scenes;
  c.unseen_scenes = o.unseen_scenes;
  c.seen_instructions = o.seen_instructions;
  c.unseen_instructions = o.unseen_instructions;
  if (o.cells != "all") c.cells = split_commas(o.cells);
  c.episodes_per_cell = o.episodes;
  c.jobs = o.jobs;
  c.seed = o.seed;
  c.kb_path = o.kb;
  c.reflection_rounds = o.reflection_rounds;
  c.episodes_file = o.episodes_file;
  c.episodes_out = o.episodes_out;
  parse_shard(o.shard, c);
  c.out_dir = o.out;
  c.asset_db = o.asset_db;
  c.resume = o.resume;
  c.max_steps = o.max_steps;
  c.primitives = o.primitives;
  c.solvable_only = o.solvable_only;
  c.hidden_objects = o.hidden_objects;
  c.label = o.label;
  if (auto ok = sim::validate_eval_config(c); !ok) throw CommandError{ok.error().message()};
  return c;
}

std::string duration_text(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ds", int(s));
  return buf;
}

// Draws progress on stderr: a bar redrawn in place on a terminal, a line every
// `interval_s` seconds otherwise (logs, Slurm), and always a last line when it ends.
class ProgressView {
 public:
  ProgressView(double interval_s, bool quiet)
      : tty_(isatty(STDERR_FILENO)), interval_s_(interval_s), quiet_(quiet) {}

  void show(const std::string& prefix, const sim::EvalProgress& p) {
    if (quiet_) return;
    const bool over = p.state != sim::EvalState::Running;
    if (!tty_ && !over && core::ms_since(last_) / 1000 < interval_s_) return;
    last_ = core::SteadyClock::now();
    char stats[200];
    std::snprintf(stats, sizeof stats, "%d/%d  %.2f ep/s  ETA %s  NSR %.1f%% SPL %.1f%% SSR %.1f%%",
                  p.done, p.total, p.episodes_per_s,
                  p.episodes_per_s > 0 ? duration_text(p.eta_s).c_str() : "-", 100 * p.nsr,
                  100 * p.spl, 100 * p.ssr);
    std::string phase = p.phase == sim::EvalPhase::Running || p.phase == sim::EvalPhase::None
                            ? ""
                            : " (" + std::string(sim::eval_phase_name(p.phase)) + ")";
    if (p.rounds > 1 && p.round > 0)
      phase += " round " + std::to_string(p.round) + "/" + std::to_string(p.rounds);
    if (tty_) {
      constexpr int kWidth = 28;
      const int filled = p.total > 0 ? int(kWidth * double(p.done) / p.total) : 0;
      std::string bar(size_t(filled), '#');
      bar += std::string(size_t(kWidth - filled), '.');
      std::fprintf(stderr, "\r\033[K%s[%s] %s%s", prefix.c_str(), bar.c_str(), stats,
                   phase.c_str());
      if (over) std::fprintf(stderr, "  %s\n", sim::eval_state_name(p.state));
    } else {
      std::fprintf(stderr, "%seval %s: %s%s\n", prefix.c_str(), sim::eval_state_name(p.state),
                   stats, phase.c_str());
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
  double interval_s_;
  bool quiet_;
  core::SteadyClock::time_point last_{};
};

void run_single(const sim::EvalConfig& c, const EvalOptions& o) {
  auto eval = sim::Evaluation::start(c);
  if (!eval) throw CommandError{eval.error().message()};
  ProgressView view(o.interval_s, o.quiet);
  bool cancelled = false;
  for (;;) {
    const sim::EvalProgress p = (*eval)->progress();
    view.show("", p);
    if (p.state != sim::EvalState::Running) break;
    if (interrupted && !cancelled) {
      std::fprintf(
          stderr,
          "\ninterrupted: finishing the episodes in flight (results so far are kept; --resume "
          "continues)\n");
      (*eval)->cancel();
      cancelled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  (*eval)->wait();
  const sim::EvalProgress p = (*eval)->progress();
  if (p.state == sim::EvalState::Failed) throw CommandError{p.error};
  const core::Json summary = (*eval)->summary_json();
  const std::vector<core::EpisodeResult> results = (*eval)->results();
  sim::SummaryInputs in;
  in.config = c;
  in.results = results;
  const core::EvalMetrics m = core::aggregate(results);
  std::vector<std::string> cells;
  for (const auto& [cell, _] : m.cells) cells.push_back(cell);
  std::printf("%s\n%s", core::table_markdown({sim::summary_row(in, m)}, cells).c_str(),
              core::intervals_markdown({sim::summary_row(in, m)}, cells).c_str());
  if (m.rounds.size() > 1) std::printf("\n%s", core::rounds_markdown(m.rounds).c_str());
  if (summary.contains("usage"))
    if (auto u = core::usage_from_json(core::JsonView(summary["usage"], "usage")); u.ok())
      std::printf("\n%s\n", core::usage_text(*u).c_str());
  const core::Json& timing = summary["timing"];
  std::printf("\n%ld episodes in %.1f s (%.2f episodes/s, %d jobs); renderer %s\n",
              long(results.size()), timing.value("wall_s", 0.0),
              timing.value("episodes_per_s", 0.0), c.jobs,
              summary["provenance"].value("gl_renderer", std::string("?")).c_str());
  if (!c.out_dir.empty())
    std::printf("results: %s/results.jsonl, summary: %s/summary.{json,md,csv}\n", c.out_dir.c_str(),
                c.out_dir.c_str());
  if (p.state == sim::EvalState::Cancelled)
    throw CommandError{"cancelled after " + std::to_string(p.done) + " episodes", 130};
}

void run_table_mode(const sim::EvalConfig& c, const EvalOptions& o) {
  if (c.out_dir.empty()) throw CommandError{"--table needs --out DIR"};
  auto rows = sim::select_table_rows(c.agent, o.rows);
  if (!rows) throw CommandError{rows.error().message()};
  ProgressView view(o.interval_s, o.quiet);
  std::atomic<bool> cancel{false};
  size_t runnable = 0;
  for (const auto& r : *rows) runnable += r.applicable;
  std::vector<std::pair<std::string, double>> walls;
  auto t_row = core::SteadyClock::now();
  size_t current = 0;
  auto on_progress = [&](const sim::TableRowSpec& row, size_t number, const sim::EvalProgress& p) {
    if (number != current) current = number, t_row = core::SteadyClock::now();
    if (interrupted) cancel = true;
    view.show(row.key + " (" + std::to_string(number) + "/" + std::to_string(rows->size()) + ") ",
              p);
    if (p.state != sim::EvalState::Running)
      walls.push_back({row.key, core::ms_since(t_row) / 1000});
  };
  std::fprintf(stderr, "table: %zu rows to run on the same episodes\n", runnable);
  auto t0 = core::SteadyClock::now();
  auto out = sim::run_table(c, *rows, on_progress, cancel);
  if (!out) throw CommandError{out.error().message()};
  std::printf("%s\n", core::table_markdown(out->rows, sim::eval_cells(c)).c_str());
  for (const auto& [key, wall] : walls) std::printf("row %s: %.1f s\n", key.c_str(), wall);
  std::printf("total %.1f s; table: %s/table.{md,csv,json}\n", core::ms_since(t0) / 1000,
              c.out_dir.c_str());
}

void run_replay(const EvalOptions& o) {
  if (o.from.empty())
    throw CommandError{"--replay needs --from DIR (the evaluation's --out folder)"};
  if (o.out.empty()) throw CommandError{"--replay needs --out DIR (the run directory to write)"};
  auto eval = sim::read_eval_dir(o.from);
  if (!eval) throw CommandError{eval.error().message()};
  auto r = sim::replay_episode(*eval, o.replay, o.out);
  if (!r) throw CommandError{r.error().message()};
  std::printf(
      "%s: %s after %d steps (NSR %d, SSR %d, SPL %.3f%s%s)\nrun directory: %s (run.json, "
      "trace.jsonl, "
      "frames/, topdown.png)\n",
      o.replay.c_str(), r->result.navigation_success ? "success" : "failure", r->result.steps,
      int(r->result.navigation_success), int(r->result.selection_success), r->result.spl,
      r->result.failure.empty() ? "" : ", ", r->result.failure.c_str(), r->run_dir.c_str());
  if (r->recorded && !r->matches_recorded)
    std::printf("note: the evaluation recorded %d steps and %s; the replay differs\n",
                r->recorded->steps, r->recorded->navigation_success ? "success" : "failure");
}

}  // namespace

void add_eval_commands(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand(
      "eval", "Benchmark evaluation: the paper's table, baselines, ablations, reflection");
  eval->add_option("--seen-scenes", o->seen_scenes,
                   "Seen scene split: gen:A-B, a folder of .json houses or a .jsonl[.gz]")
      ->capture_default_str();
  eval->add_option("--unseen-scenes", o->unseen_scenes,
                   "Unseen scene split (disjoint from the seen one)")
      ->capture_default_str();
  eval->add_option("--seen-instructions", o->seen_instructions,
                   "Seen instruction split, DDN format (default assets/demands.json:seen)");
  eval->add_option("--unseen-instructions", o->unseen_instructions,
                   "Unseen instruction split (default assets/demands.json:unseen)");
  eval->add_option("--cells", o->cells,
                   "all, or any of seen-seen,seen-unseen,unseen-seen,unseen-unseen (scenes first)")
      ->capture_default_str();
  eval->add_option("--episodes", o->episodes, "Episodes per cell")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  eval->add_option("--jobs", o->jobs, "Parallel workers, one GL context each")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  eval->add_option("--seed", o->seed, "Seed of the episode draws")->capture_default_str();
  eval->add_option("--out", o->out,
                   "Output folder (results.jsonl, summary.*); with --replay, the run directory");
  eval->add_option("--kb", o->kb,
                   "Knowledge base (SQLite) the episodes start from; never modified");
  eval->add_option(
          "--reflection-rounds", o->reflection_rounds,
          "R rounds of fresh episodes, the knowledge base carried over (the reflection ablation)")
      ->check(CLI::Range(0, 1000));
  eval->add_option("--episodes-file", o->episodes_file,
                   "Run exactly these episodes (from --episodes-out)");
  eval->add_option("--episodes-out", o->episodes_out,
                   "Write the episodes drawn, for paired comparisons");
  eval->add_option("--shard", o->shard,
                   "Run the i-th of N parts (i/N); recombine with `cogddn report merge`")
      ->capture_default_str();
  eval->add_option("--asset-db", o->asset_db, "ProcTHOR asset-database.json for ProcTHOR houses");
  eval->add_flag("--resume", o->resume, "Continue the evaluation in --out");
  eval->add_option("--max-steps", o->max_steps, "Step limit per episode")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  eval->add_flag("--primitives", o->primitives,
                 "Draw objects as primitives (skip the furniture meshes)");
  eval->add_flag("--solvable-only", o->solvable_only,
                 "Redraw episodes whose goal cannot be reached and seen (DDN counts them as "
                 "failures, the default)");
  add_hidden_objects_option(eval, o->hidden_objects);
  eval->add_option("--label", o->label,
                   "Row name in the tables (default: from the agent switches)");
  eval->add_flag("--table", o->table, "Run the baselines-and-ablations table on the same episodes");
  eval->add_option(
          "--rows", o->rows,
          "Table rows: all, or any of random,oracle,cogddn,no-kb,exploit-sequences,no-reflection,"
          "memory-map,oracle-matcher,no-cot")
      ->capture_default_str();
  eval->add_option("--replay", o->replay,
                   "Re-run one episode (e.g. seen-unseen/0042) of --from into --out");
  eval->add_option("--from", o->from, "The evaluation folder --replay reads");
  eval->add_option("--progress-interval", o->interval_s,
                   "Seconds between progress lines when not on a terminal")
      ->check(CLI::Range(0.1, 86400.0));
  eval->add_flag("--quiet", o->quiet, "No progress output");
  auto flags = add_agent_flags(*eval);
  eval->callback([o, flags] {
    if (!o->replay.empty()) return run_replay(*o);
    const sim::EvalConfig c = config_from(*o, *flags);
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    if (o->table) return run_table_mode(c, *o);
    run_single(c, *o);
  });
}

}  // namespace cogddn::cli
