// An evaluation's summary in its three forms: summary.json (metrics per cell as fractions
// with 95 % intervals, per round, per category, rejected draws, knowledge base and
// provenance), summary.md (the paper's Table 1 layout, percentages) and summary.csv (one
// line per cell). `cogddn eval` and `cogddn report merge` both write it from here, so a
// merged set of shards reads exactly like one run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/eval/aggregate.h"
#include "core/eval/episodes_file.h"
#include "core/eval/table_format.h"
#include "sim/eval/eval_config.h"
#include "sim/eval/eval_state.h"

namespace cogddn::sim {

struct SummaryInputs {
  EvalConfig config;
  std::vector<core::EpisodeResult> results;  // any order
  EvalState state = EvalState::Finished;     // Partial for a merge that lacks episodes
  long total_episodes = 0;                   // planned for this run (this shard)
  std::map<std::string, core::RejectedDraws> rejected;
  core::Json kb = core::Json::object();          // source path, fingerprint, per-round snapshots
  core::Json timing = core::Json::object();      // wall time, rates, renderer reuse
  core::Json provenance = core::Json::object();  // build_provenance() plus GL renderer, seeds
  std::vector<std::string> warnings;
  std::string error;
};

core::Json make_summary(const SummaryInputs& in);
// The row this evaluation contributes to a results table (label, modality, memory, cells).
core::TableRow summary_row(const SummaryInputs& in, const core::EvalMetrics& metrics);
std::string summary_markdown(const SummaryInputs& in, const core::EvalMetrics& metrics);

// Writes summary.json, summary.md and summary.csv into `dir` (each replaced atomically).
core::Status write_summary_files(const std::string& dir, const SummaryInputs& in);
// Writes results.jsonl in episode order, atomically.
core::Status write_results_jsonl(const std::string& path,
                                 const std::vector<core::EpisodeResult>& results);

}  // namespace cogddn::sim
