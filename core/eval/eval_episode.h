// One episode of a benchmark evaluation and its result, as episodes files and results.jsonl
// hold them. An EvalEpisode is everything needed to run the episode again anywhere (the
// house reference, the demand, the goals, the start pose, the agent's seed); an
// EpisodeResult adds how it went. Both round-trip through JSON exactly (doubles included),
// so a resumed or merged evaluation computes the same summary as one uninterrupted run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/eval/episode.h"
#include "core/reason/openai/usage.h"

namespace cogddn::core {

// The four cells of the paper's Table 1, scene split first, in table order.
inline const std::vector<std::string>& all_cells() {
  static const std::vector<std::string> cells = {"seen-seen", "seen-unseen", "unseen-seen",
                                                 "unseen-unseen"};
  return cells;
}
// Position of a cell in all_cells(); -1 for an unknown name.
int cell_position(const std::string& cell);

struct EvalEpisode {
  int64_t index = 0;       // position in the evaluation's episode list: orders merges and shards
  std::string cell;        // "seen-unseen": scene split, then instruction split
  int round = 1;           // reflection round, from 1
  std::string category;    // the category drawn (present in the house); the demand is one of its
  uint64_t seed = 0;       // the agent's episode seed
  int rejected_draws = 0;  // draws rejected (unsolvable, no usable category) before this one
  int expert_actions = 0;  // length of the expert's lattice plan from the start
  // The expert found a pose that sees a goal, reachable from the start. DDN keeps episodes
  // that are not (they count as failures); `--solvable-only` redraws them instead.
  bool solvable = true;
  EpisodeSpec spec;  // id, house, demand, goal categories, start, step limit
};

Json eval_episode_to_json(const EvalEpisode& e);
Result<EvalEpisode> eval_episode_from_json(const JsonView& j);

// How an episode went; the metrics and the failure reason come from core::run_episode.
struct EpisodeResult {
  EvalEpisode episode;
  int steps = 0;
  bool called_done = false;
  bool navigation_success = false;  // NSR's indicator
  bool selection_success = false;   // SSR's indicator
  double spl = 0;
  double path_length_m = 0;
  double shortest_length_m = 0;  // geodesic l; negative when no goal position is reachable
  double nearest_goal_m = 0;     // from the final position; a large number without goals
  std::string failure;           // "" on success, else "never matched", "wrong Done", ...
  std::string cause;             // why (core/loop/failure_cause.h); "" on success
  int goal_seen_step = -1;       // the first step a goal object was in view; -1 never
  // At Done: the category the agent stopped at ("" when unknown or no Done), its estimated
  // distance (m, -1 unknown) and the detector's score.
  std::string done_category;
  double done_estimated_m = -1;
  double done_score = 1;
  bool ever_matched = false;
  int kb_written = 0;       // knowledge-base entries the episode wrote (merged at the end)
  std::string modality;     // what the agent used, from its step records
  std::string memory_mode;  // "short", "map", "none", "oracle"
  UsageTotals usage;        // model calls, tokens, latency; empty for a builtin-only agent
};

// One results.jsonl line: {"index", "id", "cell", "round", "outcome": "success"|"failure",
// "steps", "path_length_m", "shortest_length_m", "nsr", "ssr", "spl", "failure", "cause",
// "goal_seen_step", "done": {"category", "estimated_m", "score"} (null without Done), ...,
// "episode": {...}, "usage": {...} only when a model was asked}.
Json episode_result_to_json(const EpisodeResult& r);
Result<EpisodeResult> episode_result_from_json(const JsonView& j);

// Reads a results.jsonl file. A last line cut short (an interrupted run) is skipped; any
// other bad line is an error naming the file and the line.
Result<std::vector<EpisodeResult>> read_results_jsonl(const std::string& path);

// 16 lowercase hex digits, the form seeds take in JSON (web clients lose integers past 2^53).
std::string seed_to_hex(uint64_t seed);
Result<uint64_t> seed_from_hex(const std::string& text);

}  // namespace cogddn::core
