// Usage accounting of the model backend: what a step's exchanges count (server calls, cached
// calls, failures, builtin fallbacks, tokens, latency), its JSON round trip, and its journey
// through an evaluation's results.jsonl and shard merges.
#include "core/reason/openai/usage.h"

#include <gtest/gtest.h>

#include "core/eval/aggregate.h"
#include "core/eval/eval_episode.h"

namespace cogddn::core {
namespace {

Exchange model_call(const std::string& role, int in, int out, double ms) {
  Exchange e;
  e.role = role;
  e.model = "qwen2-vl";
  e.prompt_tokens = in;
  e.completion_tokens = out;
  e.latency_ms = ms;
  return e;
}

std::vector<StepRecord> two_steps() {
  StepRecord a;
  a.thought.exchanges = {model_call("match", 800, 60, 900), model_call("explore", 1200, 90, 1500)};
  Exchange cached = model_call("explore", 1200, 90, 2);
  cached.cached = true;
  StepRecord b;
  Exchange failed = model_call("exploit", 0, 0, 3000);
  failed.error = "POST http://127.0.0.1:8000/v1/chat/completions: HTTP 503: busy, after 3 attempts";
  Exchange fallback;
  fallback.role = "exploit";
  fallback.model = "builtin";
  fallback.fallback = true;
  fallback.error = failed.error;
  Exchange computed;  // the builtin reasoner's own text: not a model call
  computed.role = "match";
  computed.model = "builtin";
  b.thought.exchanges = {cached, failed, fallback, computed};
  return {a, b};
}

TEST(Usage, CountsServerCallsCachedCallsFailuresAndFallbacksApart) {
  const UsageTotals u = sum_usage(two_steps());
  EXPECT_EQ(u.total.calls, 3);  // match, explore, the failed exploit
  EXPECT_EQ(u.total.cached_calls, 1);
  EXPECT_EQ(u.total.failed_calls, 1);
  EXPECT_EQ(u.total.fallbacks, 1);
  EXPECT_EQ(u.total.prompt_tokens, 2000) << "cached replies cost no tokens";
  EXPECT_EQ(u.total.completion_tokens, 150);
  EXPECT_DOUBLE_EQ(u.total.latency_ms, 5402);
  EXPECT_EQ(u.by_role.at("explore").cached_calls, 1);
  EXPECT_EQ(u.by_role.at("exploit").fallbacks, 1);
  EXPECT_EQ(u.by_role.count("match"), 1u);
  EXPECT_EQ(u.by_role.at("match").calls, 1) << "the builtin's computed exchange is not counted";
  EXPECT_FALSE(u.empty());
  EXPECT_TRUE(sum_usage(std::vector<StepRecord>{}).empty());
  EXPECT_EQ(usage_text(u),
            "model calls 3 (+1 cached, 1 failed, 1 builtin fallbacks), tokens 2000 in / 150 out, "
            "5.4 s");
}

TEST(Usage, RoundTripsThroughJsonAndNamesABadField) {
  const UsageTotals u = sum_usage(two_steps());
  const Json j = usage_to_json(u);
  auto back = usage_from_json(JsonView(j, "usage"));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(usage_to_json(*back), j);
  Json bad = j;
  bad["by_role"]["exploit"]["prompt_tokens"] = -4;
  auto err = usage_from_json(JsonView(bad, "usage"));
  ASSERT_FALSE(err.ok());
  EXPECT_NE(err.error().message().find("usage.by_role.exploit.prompt_tokens"), std::string::npos)
      << err.error().message();
}

EpisodeResult result_with(const UsageTotals& usage) {
  EpisodeResult r;
  r.episode.index = 4;
  r.episode.cell = "seen-unseen";
  r.episode.seed = 99;
  r.episode.spec.id = "seen-unseen/0004";
  r.episode.spec.house = "gen:7";
  r.episode.spec.demand = "I am thirsty";
  r.episode.spec.goal_categories = {"Mug"};
  r.episode.spec.max_steps = 100;
  r.steps = 12;
  r.failure = "never matched";
  r.nearest_goal_m = 3.5;
  r.usage = usage;
  return r;
}

TEST(Usage, EvaluationResultsKeepEachEpisodesUsage) {
  const UsageTotals u = sum_usage(two_steps());
  const Json j = episode_result_to_json(result_with(u));
  ASSERT_TRUE(j.contains("usage"));
  auto back = episode_result_from_json(JsonView(j, "results.jsonl:1"));
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(back->usage.total.calls, 3);
  EXPECT_EQ(back->usage.by_role.at("exploit").fallbacks, 1);
  // A builtin-only episode writes no usage block (results stay as they were).
  EXPECT_FALSE(episode_result_to_json(result_with({})).contains("usage"));
}

TEST(Usage, ShardsThatRanAnEpisodeTwiceMergeDespiteDifferentLatency) {
  UsageTotals slow = sum_usage(two_steps());
  UsageTotals fast = slow;
  fast.total.latency_ms = 10;
  auto merged = merge_results({result_with(slow), result_with(fast)});
  ASSERT_TRUE(merged.ok()) << merged.error().message();
  EXPECT_EQ(merged->size(), 1u);
  EpisodeResult other = result_with(fast);
  other.steps = 13;
  EXPECT_FALSE(merge_results({result_with(slow), other}).ok())
      << "different outcomes still conflict";
}

}  // namespace
}  // namespace cogddn::core
