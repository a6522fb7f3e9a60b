// Usage accounting of the model backend: calls, tokens and latency from the Exchanges of
// an episode's step records, per role and in total, so run and eval outputs say what a
// configuration cost. Cached replies are counted apart (they cost nothing again); builtin
// exchanges are not model calls, except that fallbacks are counted.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/loop/episode_runner.h"
#include "core/loop/step_record.h"

namespace cogddn::core {

struct RoleUsage {
  long calls = 0;         // requests answered by a server (cache hits excluded)
  long cached_calls = 0;  // requests answered by the response cache
  long failed_calls = 0;  // requests whose reply was unusable or did not come
  long fallbacks = 0;     // steps the builtin reasoner answered because the model failed
  long prompt_tokens = 0, completion_tokens = 0;  // of server-answered calls
  double latency_ms = 0;                          // summed over every model call

  RoleUsage& operator+=(const RoleUsage& o);
};

struct UsageTotals {
  RoleUsage total;
  std::map<std::string, RoleUsage> by_role;  // "match", "explore", "exploit", "reflect"

  UsageTotals& operator+=(const UsageTotals& o);
  // True when no model was asked anything (a builtin-only run).
  bool empty() const {
    return total.calls + total.cached_calls + total.failed_calls + total.fallbacks == 0;
  }
};

UsageTotals sum_usage(const std::vector<StepRecord>& records);
// The episode's usage (the helper eval and run add to their outcome JSON).
UsageTotals sum_usage(const EpisodeOutcome& outcome);

// {"calls", "cached_calls", "failed_calls", "fallbacks", "prompt_tokens",
//  "completion_tokens", "latency_ms", "by_role": {"explore": {...}, ...}}
Json usage_to_json(const UsageTotals& u);
// Reads usage_to_json's output back (results.jsonl keeps it per episode); errors name the field.
Result<UsageTotals> usage_from_json(const JsonView& j);
// "model calls 12 (+3 cached, 1 failed, 1 builtin fallbacks), tokens 9120 in / 610 out, 4.2 s"
std::string usage_text(const UsageTotals& u);

}  // namespace cogddn::core
