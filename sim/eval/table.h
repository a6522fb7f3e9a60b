// The baselines-and-ablations table: the rows of the paper's Table 1 that this project can
// run (Random, the oracle ceiling, CogDDN with the builtin reasoner and its ablations), all
// on the same episodes (paired), each as one Evaluation in out_dir/rows/<key>/, combined
// into out_dir/table.md, table.csv and table.json.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/eval/table_format.h"
#include "sim/eval/evaluation.h"

namespace cogddn::sim {

struct TableRowSpec {
  std::string key;     // "random", "oracle", "cogddn", "no-kb", ...
  std::string method;  // the label in the table
  core::AgentConfig agent;
  bool applicable = true;
  std::string note;  // why a row is not applicable
};

// Every row, built from `base` (perception, training data and such carry over): random,
// oracle, cogddn, no-kb, exploit-sequences, no-reflection, memory-map, oracle-matcher,
// no-cot (not applicable to the builtin reasoner, which has no chain of thought to remove).
std::vector<TableRowSpec> table_rows(const core::AgentConfig& base);
// The rows named by comma-separated keys ("all" = every row); errors list the known keys.
core::Result<std::vector<TableRowSpec>> select_table_rows(const core::AgentConfig& base,
                                                          const std::string& keys);

struct TableOutcome {
  std::vector<core::TableRow> rows;
  core::Json json;
};

// Called about five times a second while a row runs.
using TableProgress =
    std::function<void(const TableRowSpec& row, size_t row_number, const EvalProgress& progress)>;

// Samples the episodes once (out_dir/episodes.json, unless base.episodes_file is given) and
// runs every applicable row on them. base.out_dir is required. Stops at the first row that
// fails, or when `cancel` is set.
core::Result<TableOutcome> run_table(const EvalConfig& base, const std::vector<TableRowSpec>& rows,
                                     const TableProgress& on_progress,
                                     const std::atomic<bool>& cancel);

}  // namespace cogddn::sim
