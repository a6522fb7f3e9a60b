#include "core/runtime/agent_factory.h"

#include <map>
#include <mutex>

#include "core/loop/baseline_agents.h"
#include "core/reason/builtin/builtin_reasoner.h"
#include "core/reason/openai/reasoner_factory.h"

namespace cogddn::core {

Result<std::shared_ptr<const DemandMatcher>> shared_matcher(const std::string& train_spec) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const DemandMatcher>> cache;
  std::lock_guard<std::mutex> lock(mu);
  if (auto it = cache.find(train_spec); it != cache.end()) return it->second;
  const CategoryTable& table = CategoryTable::builtin();
  auto set = train_spec.empty() ? InstructionSet::builtin_seen(table)
                                : InstructionSet::load(train_spec, table);
  if (!set) return set.error();
  auto matcher = DemandMatcher::train_cached(*set, table);
  if (!matcher) return matcher.error().within("training the matcher on " + set->source());
  auto shared = std::make_shared<const DemandMatcher>(std::move(matcher).value());
  cache[train_spec] = shared;
  return std::shared_ptr<const DemandMatcher>(shared);
}

Result<std::unique_ptr<Agent>> make_agent(const AgentConfig& config, const AgentContext& ctx) {
  if (config.agent == "random") {
    if (auto ok = Perception::create(config.perception); !ok) return ok.error();
    return std::unique_ptr<Agent>(std::make_unique<RandomAgent>(config.perception));
  }
  if (config.agent == "oracle") {
    if (!ctx.oracle) return Error{"agent", "the oracle agent needs the house's oracle"};
    return std::unique_ptr<Agent>(std::make_unique<OracleAgent>(ctx.oracle, ctx.goal_categories));
  }
  if (config.agent != "cogddn")
    return Error{"agent", "unknown agent \"" + config.agent + "\" (cogddn, random, oracle)"};
  if (auto ok = validate(config.model_backend, config.reasoner); !ok) return ok.error();
  if (auto ok = Perception::create(config.perception); !ok) return ok.error();
  auto matcher = shared_matcher(config.train_instructions);
  if (!matcher) return matcher.error();
  CogDdnSpec spec;
  spec.memory = config.memory;
  spec.kb_use = config.kb_use;
  spec.reflection = config.reflection;
  spec.exploit_single_action = config.exploit_single_action;
  spec.stop_min_success = config.stop_min_success;
  spec.reach_quantile = config.reach_quantile;
  spec.exploration_prior = config.exploration_prior;
  spec.holder_min_paid = config.holder_min_paid;
  spec.copy_reflection_across_houses = config.copy_reflection_across_houses;
  spec.perception = config.perception;
  if (config.oracle_matcher) spec.oracle_categories = ctx.goal_categories;
  spec.frame_path_prefix = ctx.frame_path_prefix;
  spec.episode_id = ctx.episode_id;
  spec.house = ctx.house;
  spec.camera_height_m = ctx.camera_height_m;
  auto reasoner = make_reasoner(config.reasoner, config.model_backend,
                                std::make_shared<BuiltinReasoner>(*matcher));
  if (!reasoner) return reasoner.error();
  return std::unique_ptr<Agent>(std::make_unique<CogDdnAgent>(std::move(spec), *reasoner, ctx.kb));
}

GoalLookup goals_for_demand(const std::string& demand, const DemandMatcher& matcher) {
  const CategoryTable& table = CategoryTable::builtin();
  for (const char* part : {"seen", "unseen"}) {
    auto set = InstructionSet::load(assets_dir() + "/demands.json:" + part, table);
    if (!set) continue;
    for (const Instruction& i : set->items())
      if (i.text == demand) return {i.categories, false};
  }
  // The matcher's calibrated threshold: a demand nothing passes has no goal (never a guess).
  GoalLookup out{{}, true};
  for (const CategoryScore& s : matcher.analyze(demand).ranked)
    if (s.score >= matcher.threshold()) out.categories.push_back(s.category);
  return out;
}

}  // namespace cogddn::core
