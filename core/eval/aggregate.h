// Aggregation of episode results into the numbers of the paper's Table 1: NSR, SPL and SSR
// as fractions with 95 % intervals, per cell, overall, per reflection round and per goal
// category. Pure functions of the results: the order they come in does not matter, so
// sharded, resumed and parallel evaluations aggregate to the same summary.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/eval/eval_episode.h"
#include "core/eval/metrics.h"

namespace cogddn::core {

// A mean over episodes with its 95 % interval.
struct Rate {
  double value = 0;
  Interval ci;
};

struct MetricBlock {
  long episodes = 0;
  Rate nsr, spl, ssr;
  double mean_steps = 0;
  double mean_path_length_m = 0;
  long kb_written = 0;
  std::map<std::string, long> failures;  // by reason ("never matched", ...), successes left out
  // by reason and cause ("wrong Done: Done too far from the goal"); results without causes
  // (files from before causes were recorded) are left out
  std::map<std::string, long> causes;
};

// Aggregates any set of results. NSR and SSR intervals are Wilson score intervals. SPL's is
// the Wilson interval at the mean SPL: a [0, 1] variable with mean p has variance at most
// p (1 - p), so the binomial interval is a conservative one for it.
MetricBlock aggregate_block(const std::vector<const EpisodeResult*>& results);

struct RoundMetrics {
  int round = 1;
  MetricBlock overall;
  std::map<std::string, MetricBlock> cells;
};

struct EvalMetrics {
  MetricBlock overall;
  std::map<std::string, MetricBlock> cells;        // std::map order is all_cells() order
  std::map<std::string, MetricBlock> by_category;  // the category each episode drew
  std::vector<RoundMetrics> rounds;                // one per round present, ascending
};

EvalMetrics aggregate(const std::vector<EpisodeResult>& results);

// {"episodes", "nsr", "nsr_ci": [lo, hi], "spl", "spl_ci", "ssr", "ssr_ci", "mean_steps",
//  "mean_path_length_m", "kb_written", "failures": {...}, "causes": {...}}
Json metric_block_to_json(const MetricBlock& m);
// {"overall", "cells": {...}, "by_category": {...}, "rounds": [{"round", "overall", "cells"}]}
Json eval_metrics_to_json(const EvalMetrics& m);

// The results sorted by episode index; an error names the first index that occurs twice
// with different content (merging shards that overlap), identical duplicates are dropped.
Result<std::vector<EpisodeResult>> merge_results(std::vector<EpisodeResult> results);

}  // namespace cogddn::core
