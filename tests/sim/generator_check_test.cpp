// What an evaluation refuses when houses changed under it (sim/eval/generator_check.h): an
// episodes file sampled from another generator version's houses, a knowledge base built from
// them; and the warning when a base came from unseen houses.
#include <gtest/gtest.h>

#include "sim/eval/evaluation.h"
#include "sim/eval/generator_check.h"
#include "sim/house/generator.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::sim {
namespace {

core::EpisodeSet one_episode(const std::string& house, core::Json sampling) {
  core::EpisodeSet set;
  core::EvalEpisode e;
  e.cell = "seen-seen";
  e.spec.id = "seen-seen/0000";
  e.spec.house = house;
  e.spec.demand = "I am thirsty";
  e.spec.goal_categories = {"Cup"};
  set.episodes.push_back(e);
  set.sampling = std::move(sampling);
  return set;
}

TEST(GeneratorCheck, AnEpisodesFileFromOtherHousesIsRefused) {
  // Sampled before versions were recorded: version 1 houses, which "gen:3" no longer is.
  auto old = check_episode_houses(one_episode("gen:3", core::Json::object()), "old.json");
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.error().message().find("old.json"), std::string::npos) << old.error().message();
  EXPECT_NE(old.error().message().find("version 1"), std::string::npos) << old.error().message();
  EXPECT_NE(old.error().message().find("\"gen:3\""), std::string::npos) << old.error().message();
  EXPECT_NE(old.error().message().find("gen:N:nohidden"), std::string::npos);
  EXPECT_TRUE(check_episode_houses(one_episode("gen:3:nohidden", core::Json::object()), "a"));
  EXPECT_TRUE(check_episode_houses(one_episode("gen:3", {{"generator_version", 2}}), "a"));
  EXPECT_FALSE(
      check_episode_houses(one_episode("gen:3:nohidden", {{"generator_version", 2}}), "a"));
  EXPECT_TRUE(check_episode_houses(one_episode("/houses/a.json", core::Json::object()), "a"))
      << "house files have no generator version";
}

TEST(GeneratorCheck, AKnowledgeBaseFromOtherHousesIsRefused) {
  test::TempDir dir;
  auto kb = core::KbStore::open(dir.file("kb.sqlite"));
  ASSERT_TRUE(kb.ok());
  // Only a person's entries: no houses behind them.
  core::KbEntry mine = test::sample_kb_entry();
  mine.source = core::KbSource::User;
  ASSERT_TRUE((*kb)->insert(mine));
  EXPECT_FALSE(kb_generator_version(**kb).value());
  EXPECT_TRUE(check_kb_houses(**kb, 2));
  // An expert entry without a recorded version: built before versions were recorded.
  ASSERT_TRUE((*kb)->insert(test::sample_kb_entry()));
  EXPECT_EQ(kb_generator_version(**kb).value(), std::optional<int>(1));
  auto refused = check_kb_houses(**kb, 2);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("version 1"), std::string::npos)
      << refused.error().message();
  EXPECT_NE(refused.error().message().find("--hidden-objects none"), std::string::npos);
  EXPECT_TRUE(check_kb_houses(**kb, 1));
  ASSERT_TRUE(record_kb_scenes(**kb, 2, 0, 199));
  EXPECT_TRUE(check_kb_houses(**kb, 2));

  // cogddn eval refuses it before running anything, naming the file.
  ASSERT_TRUE(record_kb_scenes(**kb, 1, 0, 199));
  EvalConfig c;
  c.kb_path = dir.file("kb.sqlite");
  c.episodes_per_cell = 1;
  c.primitives = true;
  auto e = Evaluation::start(c);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message().find("kb.sqlite"), std::string::npos) << e.error().message();
  EXPECT_NE(e.error().message().find("version 2 houses"), std::string::npos) << e.error().message();
}

TEST(GeneratorCheck, ABaseBuiltFromUnseenHousesIsWarnedAbout) {
  test::TempDir dir;
  auto kb = core::KbStore::open(dir.file("kb.sqlite"));
  ASSERT_TRUE(kb.ok());
  EXPECT_EQ(kb_unseen_overlap_warning(**kb, {"gen:5"}), "") << "nothing recorded";
  ASSERT_TRUE(record_kb_scenes(**kb, 2, 0, 199));
  ASSERT_TRUE(record_kb_scenes(**kb, 2, 100000, 100009));  // a second build adds its range
  EXPECT_EQ(kb.value()->meta("scenes_last").value(), std::optional<int64_t>(100009));
  const std::string w = kb_unseen_overlap_warning(**kb, {"gen:100003", "gen:100500:nohidden"});
  EXPECT_NE(w.find("gen:0-100009"), std::string::npos) << w;
  EXPECT_NE(w.find("include 1 houses"), std::string::npos) << w;
  EXPECT_EQ(kb_unseen_overlap_warning(**kb, {"gen:100500", "/a/b.json"}), "");
}

}  // namespace
}  // namespace cogddn::sim
