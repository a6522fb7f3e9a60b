// A benchmark evaluation: draws (or reads) the episodes, runs them on worker threads over
// the cells and reflection rounds of an EvalConfig, and keeps results, progress and the
// summary. Everything a run writes into out_dir:
//   eval.json         the configuration and the source KB's fingerprint (checked by resume)
//   episodes.json     the episodes drawn (also written to episodes_out when set)
//   results.jsonl     one line per finished episode; in episode order once finished
//   kb_writes.jsonl   the entries each episode wrote; kb.sqlite the evaluation's own base
//   summary.json/.md/.csv, reflection.png (with reflection rounds)
// start() checks the configuration and its files and returns at once; the work goes on in
// the background. All members are thread-safe.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/eval/aggregate.h"
#include "core/eval/episodes_file.h"
#include "sim/eval/eval_config.h"
#include "sim/eval/eval_state.h"

namespace cogddn::sim {

struct EvalProgress {
  EvalState state = EvalState::Running;  // never Partial
  int done = 0, total = 0;
  double episodes_per_s = 0, eta_s = 0;
  double nsr = 0, spl = 0, ssr = 0;  // over the episodes done so far
  std::string error;
  EvalPhase phase = EvalPhase::Preparing;  // None once over
  int round = 0, rounds = 1;
};

class Evaluation {
 public:
  // Errors for bad configurations and files (splits, instructions, KB, episodes file, an
  // out_dir that already holds results without resume, a resume whose settings differ).
  static core::Result<std::unique_ptr<Evaluation>> start(EvalConfig config);
  // Cancels and waits.
  ~Evaluation();
  Evaluation(const Evaluation&) = delete;
  Evaluation& operator=(const Evaluation&) = delete;

  EvalProgress progress() const;
  // Stops after the episodes in flight; results so far stay (and a resume continues them).
  void cancel();
  void wait();
  // The summary (also written to out_dir/summary.json); partial while running.
  core::Json summary_json() const;
  // Per-episode results so far, in episode order.
  core::Json results_json() const;

  std::vector<core::EpisodeResult> results() const;
  const EvalConfig& config() const;
  // The episodes this run covers (after sharding); empty until sampled.
  std::vector<core::EvalEpisode> episodes() const;

 private:
  struct State;
  explicit Evaluation(std::unique_ptr<State> state);
  void run();
  std::unique_ptr<State> s_;
  std::thread worker_;
};

// Draws the episodes of every cell and round of `config` (ignores sharding), as
// --episodes-out writes them; `threads` draws in parallel without changing the result.
core::Result<core::EpisodeSet> sample_episode_set(const EvalConfig& config, int threads);

}  // namespace cogddn::sim
