// The builtin reasoner, the embedded default: a learned demand matcher (trained at start-up,
// WordNet for unseen words) and geometric explore, exploit and reflect over the perception
// output and depth-derived free space. It is not a neural vision-language model: it sees
// depth and detections (not RGB), and writes its Description and Reasoning as sentences
// built from what it computed. Deterministic.
#pragma once

#include <memory>

#include "core/catalog/category_table.h"
#include "core/match/demand_matcher.h"
#include "core/reason/builtin/exploit_policy.h"
#include "core/reason/builtin/explore_policy.h"
#include "core/reason/builtin/reflect_policy.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

struct BuiltinReasonerSpec {
  ExploreParams explore;
  ExploitParams exploit;
  ReflectParams reflect;
  // The fast path: a retrieved experience this close (situation distance) decides.
  double kb_decide_distance = 0.35;
  int kb_decide_votes = 3;   // of the close experiences, this many must agree (or all of them)
  int candidates_shown = 5;  // T listed in traces
};

class BuiltinReasoner : public Reasoner {
 public:
  BuiltinReasoner(std::shared_ptr<const DemandMatcher> matcher, BuiltinReasonerSpec spec = {},
                  const CategoryTable& table = CategoryTable::builtin());

  std::string name() const override { return "builtin"; }
  MatchOutput match(const MatchInput& in) override;
  Thought explore(const ExploreInput& in) override;
  Thought exploit(const ExploitInput& in) override;
  Thought reflect(const ReflectInput& in) override;

  const BuiltinReasonerSpec& spec() const { return spec_; }

 private:
  // The nearest retrieved experience when it is close enough to decide, else null.
  const KbMatch* deciding_example(const std::vector<KbMatch>& examples) const;

  std::shared_ptr<const DemandMatcher> matcher_;
  BuiltinReasonerSpec spec_;
  const CategoryTable* table_;
};

// The text exchange a builtin role stands in for: what it was given and what it concluded.
Exchange builtin_exchange(const char* role, const std::string& given, const Thought& out,
                          double latency_ms);

}  // namespace cogddn::core
