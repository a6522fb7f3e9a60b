// Recombining the shards of an evaluation (`cogddn report merge a.jsonl b.jsonl ...`): the
// results of every shard, in episode order, with the summary a single run over all episodes
// would have written. Each results file's folder must hold that shard's eval.json (or
// summary.json); the shards must agree on everything but the shard index.
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "sim/eval/summary.h"

namespace cogddn::sim {

struct MergeSpec {
  std::vector<std::string> results_files;  // results.jsonl of each shard
  std::string out_dir;                     // gets results.jsonl and summary.json/.md/.csv
  // Optional: a knowledge base built as one run would have left it: the configuration's
  // source base plus every shard's logged writes, merged in episode order.
  std::string kb_out;
};

struct MergeOutcome {
  SummaryInputs summary;
  size_t shards = 0;
  bool complete = false;  // every episode of the full set has a result
};

core::Result<MergeOutcome> merge_shards(const MergeSpec& spec);

}  // namespace cogddn::sim
