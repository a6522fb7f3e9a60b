// Re-running one episode of an evaluation into a run directory (run.json, trace.jsonl,
// frames/, topdown.png) that the studio opens and `cogddn report` draws from. The episode
// runs with the evaluation's configuration and the knowledge-base snapshot its round read,
// so it takes the same steps as in the evaluation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/eval/eval_episode.h"
#include "core/kb/snapshot.h"
#include "core/loop/step_record.h"
#include "sim/eval/eval_config.h"

namespace cogddn::sim {

// What an evaluation folder holds, read back.
struct EvalDir {
  std::string dir;
  EvalConfig config;
  std::vector<core::EpisodeResult> results;  // in episode order
  std::vector<core::EvalEpisode> episodes;   // from episodes.json when present, else the results'
  core::Json summary;                        // summary.json; null when missing
};

// Reads eval.json (or summary.json's configuration), results.jsonl and episodes.json.
core::Result<EvalDir> read_eval_dir(const std::string& dir);

struct ReplayOutcome {
  core::EpisodeResult result;
  std::string run_dir;
  std::vector<core::StepRecord> records;  // without frames: they are in run_dir/frames/
  // The evaluation's result for the episode, when it has one, and whether the replay agrees.
  std::optional<core::EpisodeResult> recorded;
  bool matches_recorded = true;
};

// Replays `episode_id` of the evaluation in `eval` into `run_dir` (must not exist or be empty).
core::Result<ReplayOutcome> replay_episode(const EvalDir& eval, const std::string& episode_id,
                                           const std::string& run_dir);

}  // namespace cogddn::sim
