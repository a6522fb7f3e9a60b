// The paired before/after comparison: McNemar's exact test, the paired bootstrap and the
// refusal to pair different episodes.
#include "core/eval/paired.h"

#include <gtest/gtest.h>

namespace cogddn::core {
namespace {

TEST(Paired, McNemarsExactTestIsTheTwoSidedBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 2.0 / 32, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(1, 9), 2.0 * 11 / 1024, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(9, 1), mcnemar_exact_p(1, 9), 1e-15);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(4, 4), 1.0);
  EXPECT_LT(mcnemar_exact_p(20, 60), 1e-5);
}

EpisodeResult result(int64_t index, const std::string& cell, bool success, double spl) {
  EpisodeResult r;
  r.episode.index = index;
  r.episode.cell = cell;
  r.episode.spec.id = cell + "/" + std::to_string(index);
  r.episode.spec.house = "gen:" + std::to_string(100000 + index);
  r.episode.spec.demand = "I am thirsty";
  r.episode.spec.goal_categories = {"Cup"};
  r.navigation_success = success;
  r.selection_success = success;
  r.spl = success ? spl : 0;
  return r;
}

TEST(Paired, ComparesTheSameEpisodesAndBootstrapsTheDifference) {
  std::vector<EpisodeResult> before, after;
  for (int i = 0; i < 40; ++i) {
    before.push_back(result(i, "unseen-unseen", i % 4 == 0, 0.5));               // 10 solved
    after.push_back(result(i, "unseen-unseen", i % 4 == 0 || i % 4 == 1, 0.6));  // 20
  }
  after[0] = result(0, "unseen-unseen", false, 0);  // one pair only "before" solved
  auto c = compare_paired(before, after, 2000, 7);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const PairedBlock& b = c->cells.at("unseen-unseen");
  EXPECT_EQ(b.pairs, 40);
  EXPECT_NEAR(b.nsr.before, 10.0 / 40, 1e-12);
  EXPECT_NEAR(b.nsr.after, 19.0 / 40, 1e-12);
  EXPECT_EQ(b.nsr.before_only, 1);
  EXPECT_EQ(b.nsr.after_only, 10);
  EXPECT_NEAR(b.nsr.p_value, mcnemar_exact_p(1, 10), 1e-15);
  EXPECT_NEAR(b.spl.diff(), (19 * 0.6 - 10 * 0.5) / 40, 1e-12);
  EXPECT_LT(b.spl.ci_lo, b.spl.diff());
  EXPECT_GT(b.spl.ci_hi, b.spl.diff());
  EXPECT_GT(b.spl.ci_lo, 0) << "ten more solved of forty is a clear gain";
  // Seeded: the same interval again; another seed moves it a little.
  auto again = compare_paired(before, after, 2000, 7);
  EXPECT_EQ(again->overall.spl.ci_lo, c->overall.spl.ci_lo);
  EXPECT_NE(compare_paired(before, after, 2000, 8)->overall.spl.ci_lo, c->overall.spl.ci_lo);
  const std::string md = paired_comparison_markdown(*c, "before", "after");
  EXPECT_NE(md.find("| unseen-unseen | 40 | NSR | 25.0 | 47.5 | +22.5 ["), std::string::npos) << md;
}

TEST(Paired, RefusesEpisodesThatDifferOrAreMissing) {
  std::vector<EpisodeResult> before = {result(0, "unseen-unseen", true, 1),
                                       result(1, "unseen-unseen", false, 0)};
  std::vector<EpisodeResult> after = before;
  after[1].episode.spec.demand = "I am hungry";
  auto differs = compare_paired(before, after);
  ASSERT_FALSE(differs.ok());
  EXPECT_NE(differs.error().message().find("unseen-unseen/1 differs"), std::string::npos);
  after.pop_back();
  EXPECT_FALSE(compare_paired(before, after).ok());
  after.push_back(result(5, "unseen-unseen", true, 1));
  auto missing = compare_paired(before, after);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("is missing after"), std::string::npos);
}

}  // namespace
}  // namespace cogddn::core
