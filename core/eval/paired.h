// Paired before/after comparison of two evaluations of the same episodes (the same episodes
// file): SPL's mean difference with a paired bootstrap interval, NSR's and SSR's with
// McNemar's exact test on the discordant pairs. Pairing removes the between-episode variance
// that dominates unpaired intervals, which is what lets 800 episodes show a 5-point change.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/eval/eval_episode.h"

namespace cogddn::core {

// McNemar's exact test: the two-sided binomial p-value of `b` pairs that only "before"
// got right against `c` that only "after" got right (p = 1 when b + c = 0).
double mcnemar_exact_p(long b, long c);

struct PairedRate {
  double before = 0, after = 0;          // means over the pairs
  long before_only = 0, after_only = 0;  // discordant pairs (binary metrics)
  double p_value = 1;                    // McNemar (binary metrics)
  double ci_lo = 0, ci_hi = 0;           // paired bootstrap 95 % interval of after - before
  double diff() const { return after - before; }
};

struct PairedBlock {
  long pairs = 0;
  PairedRate nsr, spl, ssr;
};

struct PairedComparison {
  PairedBlock overall;
  std::map<std::string, PairedBlock> cells;
  int bootstrap_samples = 0;
  uint64_t seed = 0;
};

// Pairs results by episode index; an error names the first episode that is missing from
// one side or that differs (house, demand, goals, start) between them.
Result<PairedComparison> compare_paired(const std::vector<EpisodeResult>& before,
                                        const std::vector<EpisodeResult>& after,
                                        int bootstrap_samples = 10000, uint64_t seed = 1);

Json paired_comparison_to_json(const PairedComparison& c);
// A table: per cell and overall, each metric before, after, the difference, its interval
// and (NSR, SSR) McNemar's p.
std::string paired_comparison_markdown(const PairedComparison& c, const std::string& before_label,
                                       const std::string& after_label);

}  // namespace cogddn::core
