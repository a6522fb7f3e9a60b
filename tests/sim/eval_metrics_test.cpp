// Aggregation of episode results (core/eval): metrics per cell and round with intervals,
// JSON round trips, merging, and the table layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/eval/aggregate.h"
#include "core/eval/episodes_file.h"
#include "core/eval/protocol_stats.h"
#include "core/eval/table_format.h"

namespace cogddn::core {
namespace {

EpisodeResult result(int64_t index, const std::string& cell, bool nsr, bool ssr, double spl,
                     int round = 1, const std::string& category = "Cup",
                     const std::string& failure = "") {
  EpisodeResult r;
  r.episode.index = index;
  r.episode.cell = cell;
  r.episode.round = round;
  r.episode.category = category;
  r.episode.seed = 0xFEDCBA9876543210ull + uint64_t(index);
  r.episode.spec.id = cell + "/" + std::to_string(index);
  r.episode.spec.house = "gen:" + std::to_string(index);
  r.episode.spec.demand = "I am thirsty";
  r.episode.spec.goal_categories = {category, "Bottle"};
  r.episode.spec.start = Pose{{1.25, -2.5}, 90, 30};
  r.navigation_success = nsr;
  r.selection_success = ssr;
  r.called_done = nsr || !failure.empty();
  r.spl = spl;
  r.steps = 10 + int(index);
  r.path_length_m = 0.25 * double(index) + 0.1;
  r.shortest_length_m = 1.0 / 3.0;
  r.nearest_goal_m = nsr ? 0.9 : std::numeric_limits<double>::infinity();
  r.failure = nsr ? "" : (failure.empty() ? "timed out" : failure);
  r.modality = "depth + detections";
  r.memory_mode = "short";
  return r;
}

std::vector<EpisodeResult> fixed_results() {
  return {result(0, "seen-seen", true, true, 0.5),
          result(1, "seen-seen", true, false, 0.25),
          result(2, "seen-seen", false, false, 0, 1, "Mug", "never matched"),
          result(3, "seen-seen", false, false, 0, 1, "Mug", "wrong Done"),
          result(4, "unseen-unseen", true, true, 1.0, 1, "Mug"),
          result(5, "unseen-unseen", false, false, 0),
          result(6, "seen-seen", true, true, 0.75, 2),
          result(7, "unseen-unseen", false, false, 0, 2)};
}

TEST(EvalMetrics, AggregatesCellsRoundsAndCategories) {
  const EvalMetrics m = aggregate(fixed_results());
  ASSERT_EQ(m.cells.size(), 2u);
  const MetricBlock& ss = m.cells.at("seen-seen");
  EXPECT_EQ(ss.episodes, 5);
  EXPECT_DOUBLE_EQ(ss.nsr.value, 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(ss.ssr.value, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(ss.spl.value, (0.5 + 0.25 + 0.75) / 5.0);
  EXPECT_EQ(ss.failures.at("never matched"), 1);
  EXPECT_EQ(ss.failures.at("wrong Done"), 1);
  EXPECT_EQ(ss.failures.count("timed out"), 0u);
  const Interval w = wilson_interval(3, 5);
  EXPECT_DOUBLE_EQ(ss.nsr.ci.lo, w.lo);
  EXPECT_DOUBLE_EQ(ss.nsr.ci.hi, w.hi);
  // Wilson at 3/5: centre 0.5584, half-width 0.3265 (computed by hand).
  EXPECT_NEAR(ss.nsr.ci.lo, 0.2307, 1e-3);
  EXPECT_NEAR(ss.nsr.ci.hi, 0.8824, 1e-3);
  EXPECT_LE(ss.spl.ci.lo, ss.spl.value);
  EXPECT_GE(ss.spl.ci.hi, ss.spl.value);

  EXPECT_EQ(m.overall.episodes, 8);
  EXPECT_DOUBLE_EQ(m.overall.nsr.value, 4.0 / 8.0);
  ASSERT_EQ(m.rounds.size(), 2u);
  EXPECT_EQ(m.rounds[0].round, 1);
  EXPECT_EQ(m.rounds[0].overall.episodes, 6);
  EXPECT_DOUBLE_EQ(m.rounds[1].overall.nsr.value, 0.5);
  EXPECT_EQ(m.rounds[1].cells.at("unseen-unseen").episodes, 1);
  EXPECT_EQ(m.by_category.at("Mug").episodes, 3);
  EXPECT_DOUBLE_EQ(m.by_category.at("Mug").nsr.value, 1.0 / 3.0);
}

TEST(EvalMetrics, ProtocolStatsCountSolvableStartsDistancesAndNsrByDistance) {
  std::vector<EpisodeResult> rs = fixed_results();
  // Distances 0.5, 1.5, 3, 5, 9, 12 m; one unreachable; one more at 0.5 m.
  const double distances[] = {0.5, 1.5, 3, 5, 9, 12, -1, 0.5};
  for (size_t i = 0; i < rs.size(); ++i) rs[i].shortest_length_m = distances[i];
  rs[6].episode.solvable = false;    // the unreachable one
  rs[0].episode.expert_actions = 0;  // starts in view
  rs[1].episode.expert_actions = 4;
  for (size_t i = 2; i < rs.size(); ++i) rs[i].episode.expert_actions = 7;
  rs[7].episode.expert_actions = 0;
  std::vector<const EpisodeResult*> all;
  for (const EpisodeResult& r : rs) all.push_back(&r);
  const ProtocolStats s = protocol_stats(all);
  EXPECT_EQ(s.episodes, 8);
  EXPECT_EQ(s.solvable, 7);
  EXPECT_EQ(s.start_satisfied, 2);
  EXPECT_EQ(s.unreachable, 1);
  // Sorted reachable: 0.5 0.5 1.5 3 5 9 12 -> median the 4th (3), 90th pct the 7th (12).
  EXPECT_DOUBLE_EQ(s.median_geodesic_m, 3);
  EXPECT_DOUBLE_EQ(s.p90_geodesic_m, 12);
  const long bin_episodes[] = {2, 1, 1, 1, 2};
  for (size_t b = 0; b < s.bins.size(); ++b) EXPECT_EQ(s.bins[b].episodes, bin_episodes[b]) << b;
  // NSR in [0, 1): episodes 0 (success) and 7 (failure).
  EXPECT_EQ(s.bins[0].successes, 1);
  EXPECT_EQ(s.bins[4].successes, 1);  // episode 4 at 9 m succeeded, 5 at 12 m did not
  EXPECT_EQ(s.by_category.at("Mug").episodes, 3);

  const Json j = protocol_summary(rs);
  EXPECT_DOUBLE_EQ(j["overall"]["solvable_share"].get<double>(), 7.0 / 8.0);
  EXPECT_DOUBLE_EQ(j["overall"]["start_satisfied_share"].get<double>(), 2.0 / 8.0);
  EXPECT_EQ(j["overall"]["geodesic_m"]["histogram"].size(), 5u);
  EXPECT_DOUBLE_EQ(j["overall"]["geodesic_m"]["histogram"][0]["nsr"].get<double>(), 0.5);
  EXPECT_TRUE(j["overall"]["geodesic_m"]["histogram"][4]["to_m"].is_null());
  ASSERT_TRUE(j["cells"].contains("unseen-unseen"));
  EXPECT_EQ(j["cells"]["unseen-unseen"]["episodes"], 3);
  std::vector<EpisodeResult> reversed(rs.rbegin(), rs.rend());
  EXPECT_EQ(protocol_summary(reversed).dump(), j.dump()) << "independent of arrival order";
}

TEST(EvalMetrics, DoNotDependOnTheOrderResultsArriveIn) {
  std::vector<EpisodeResult> a = fixed_results(), b = a;
  std::reverse(b.begin(), b.end());
  EXPECT_EQ(eval_metrics_to_json(aggregate(a)).dump(), eval_metrics_to_json(aggregate(b)).dump());
}

TEST(EvalMetrics, AllOrNothingGiveClosedIntervals) {
  std::vector<EpisodeResult> wins = {result(0, "seen-seen", true, true, 1),
                                     result(1, "seen-seen", true, true, 1)};
  const MetricBlock m = aggregate(wins).cells.at("seen-seen");
  EXPECT_DOUBLE_EQ(m.nsr.ci.hi, 1.0);
  EXPECT_GT(m.nsr.ci.lo, 0.0);
  EXPECT_DOUBLE_EQ(m.spl.ci.hi, 1.0);
  const MetricBlock none = aggregate({}).overall;
  EXPECT_EQ(none.episodes, 0);
  EXPECT_DOUBLE_EQ(none.nsr.value, 0.0);
}

TEST(EvalMetrics, ResultsRoundTripThroughJsonExactly) {
  for (const EpisodeResult& r : fixed_results()) {
    const Json j = episode_result_to_json(r);
    auto back = episode_result_from_json(JsonView(j, ""));
    ASSERT_TRUE(back.ok()) << back.error().message();
    EXPECT_EQ(episode_result_to_json(*back).dump(), j.dump());
    EXPECT_EQ(back->episode.seed, r.episode.seed);
    EXPECT_EQ(back->path_length_m, r.path_length_m);  // bit-exact
    EXPECT_EQ(back->shortest_length_m, r.shortest_length_m);
    EXPECT_EQ(j["outcome"], r.navigation_success ? "success" : "failure");
  }
}

TEST(EvalMetrics, BadResultLinesNameTheField) {
  Json j = episode_result_to_json(fixed_results()[0]);
  j["episode"]["cell"] = "seen-sideways";
  auto r = episode_result_from_json(JsonView(j, ""));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("episode.cell"), std::string::npos) << r.error().message();
  j = episode_result_to_json(fixed_results()[0]);
  j["episode"]["seed"] = "xyz";
  r = episode_result_from_json(JsonView(j, ""));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("episode.seed"), std::string::npos) << r.error().message();
}

TEST(EvalMetrics, ResultsFilesSkipACutOffLastLineOnly) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "cogddn_eval_metrics_results.jsonl").string();
  const auto rs = fixed_results();
  {
    std::ofstream out(path);
    out << episode_result_to_json(rs[0]).dump() << "\n"
        << episode_result_to_json(rs[1]).dump() << "\n";
    out << episode_result_to_json(rs[2]).dump().substr(0, 40);  // killed mid-write
  }
  auto read = read_results_jsonl(path);
  ASSERT_TRUE(read.ok()) << read.error().message();
  EXPECT_EQ(read->size(), 2u);
  {
    std::ofstream out(path);
    out << episode_result_to_json(rs[0]).dump() << "\n{not json\n"
        << episode_result_to_json(rs[1]).dump() << "\n";
  }
  read = read_results_jsonl(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message().find("line 2"), std::string::npos) << read.error().message();
  std::filesystem::remove(path);
}

TEST(EvalMetrics, MergeDropsIdenticalDuplicatesAndRefusesConflicts) {
  std::vector<EpisodeResult> rs = fixed_results();
  rs.push_back(rs[3]);
  auto merged = merge_results(rs);
  ASSERT_TRUE(merged.ok());
  EXPECT_EQ(merged->size(), 8u);
  for (size_t i = 0; i < merged->size(); ++i) EXPECT_EQ((*merged)[i].episode.index, int64_t(i));
  rs.back().steps += 1;
  merged = merge_results(rs);
  ASSERT_FALSE(merged.ok());
  EXPECT_NE(merged.error().message().find("episode 3"), std::string::npos)
      << merged.error().message();
}

TEST(EvalMetrics, TablesShowPercentagesAndIntervals) {
  const EvalMetrics m = aggregate(fixed_results());
  TableRow row{"CogDDN (builtin)", "depth + detections", "short", true, "", m.cells};
  TableRow na{"CogDDN without chain of thought", "-", "-", false, "not applicable for builtin", {}};
  const std::vector<std::string> cells = {"seen-seen", "unseen-unseen"};
  const std::string md = table_markdown({row, na}, cells);
  EXPECT_NE(md.find("| CogDDN (builtin) | depth + detections | short | 60.0 | 30.0 | 40.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("not applicable for builtin"), std::string::npos);
  EXPECT_NE(md.find("n/a | n/a | n/a"), std::string::npos);
  const std::string ci = intervals_markdown({row}, cells);
  EXPECT_NE(ci.find("60.0 [23.1, 88.2]"), std::string::npos) << ci;
  const std::string csv = table_csv({row}, cells);
  EXPECT_NE(csv.find("CogDDN (builtin),depth + detections,short,seen-seen,5,0.6000,0.2307,0.8824,"),
            std::string::npos)
      << csv;
  EXPECT_NE(rounds_markdown(m.rounds).find("| 2 | 2 | 50.0"), std::string::npos)
      << rounds_markdown(m.rounds);
}

TEST(EvalMetrics, EpisodeSetsRoundTripAndRejectDuplicates) {
  EpisodeSet set;
  for (const EpisodeResult& r : fixed_results()) set.episodes.push_back(r.episode);
  set.rejected["seen-seen"] = {3, 1};
  set.sampling = {{"seed", 7}};
  const Json j = episode_set_to_json(set);
  auto back = episode_set_from_json(j, "episodes.json");
  ASSERT_TRUE(back.ok()) << back.error().message();
  EXPECT_EQ(episode_set_to_json(*back), j);
  EXPECT_EQ(back->rejected.at("seen-seen").total(), 4);
  Json dup = j;
  dup["episodes"].push_back(dup["episodes"][0]);
  auto bad = episode_set_from_json(dup, "episodes.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message().find("twice"), std::string::npos) << bad.error().message();
}

}  // namespace
}  // namespace cogddn::core
