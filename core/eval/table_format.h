// Result tables in the layout of the paper's Table 1: one row per method (with its
// modality and memory mode), NSR / SPL / SSR for each cell (seen/unseen scenes x seen/unseen
// instructions). Markdown shows percentages with one decimal like the paper; CSV keeps
// fractions and the 95 % interval bounds, one line per (method, cell).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/eval/aggregate.h"

namespace cogddn::core {

struct TableRow {
  std::string method;      // "CogDDN (builtin)", "Random", ...
  std::string modality;    // "depth + detections", "none", ...
  std::string memory;      // "short", "map", "none", "oracle"
  bool applicable = true;  // false: the row is listed with its note and no numbers
  std::string note;        // why not applicable, or what the row changes
  std::map<std::string, MetricBlock> cells;
};

// "Seen scenes, unseen instructions" for "seen-unseen".
std::string cell_title(const std::string& cell);

// The main table; `cells` picks and orders the columns.
std::string table_markdown(const std::vector<TableRow>& rows,
                           const std::vector<std::string>& cells);
// One line per (row, cell): episodes and each metric with its interval.
std::string intervals_markdown(const std::vector<TableRow>& rows,
                               const std::vector<std::string>& cells);
// method,modality,memory,cell,episodes,nsr,nsr_lo,nsr_hi,spl,spl_lo,spl_hi,ssr,ssr_lo,ssr_hi,note
std::string table_csv(const std::vector<TableRow>& rows, const std::vector<std::string>& cells);
// Reflection rounds: one line per round with the three metrics and their intervals.
std::string rounds_markdown(const std::vector<RoundMetrics>& rounds);

}  // namespace cogddn::core
