// Calibrated stopping: the stop entries the analytic process writes after a Done, and the
// fast process's Done that they keep, turn into a step closer, or refuse.
#include "core/kb/stop_calibration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "core/kb/context_prior.h"
#include "core/kb/kb_reader.h"
#include "core/kb/retrieval.h"
#include "core/kb/store.h"
#include "core/loop/cogddn_agent.h"
#include "core/reason/builtin/builtin_reasoner.h"
#include "core/reason/builtin/geometry_text.h"
#include "core/runtime/agent_factory.h"
#include "tests/core/fake_environment.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::core {
namespace {

KbEntry stop_entry(int64_t id, const std::string& category, double distance_m, double score,
                   bool succeeded, const std::string& perception = "RGB") {
  KbEntry e;
  e.id = id;
  e.source = KbSource::Reflection;
  e.situation.process = KbProcess::Exploit;
  e.situation.target_categories = {category};
  e.situation.target_distance_m = distance_m;
  e.situation.perception = perception;
  e.decision = {Action::Done};
  e.tags = {kStopTag, succeeded ? kStopSucceededTag : kStopFailedTag, stop_score_tag(score)};
  return e;
}

TEST(StopCalibration, CountsStopsOfTheSameCategoryPerceptionDistanceAndScore) {
  StopCalibration c;
  c.add(stop_entry(1, "Bed", 1.2, 0.7, false));
  c.add(stop_entry(2, "Bed", 1.1, 0.75, false));
  c.add(stop_entry(3, "Bed", 0.8, 0.7, true));           // 0.4 m nearer: outside the window
  c.add(stop_entry(8, "Bed", 1.0, 0.8, true));           // inside it
  c.add(stop_entry(4, "Bed", 1.2, 0.3, true));           // another score band
  c.add(stop_entry(5, "Sofa", 1.2, 0.7, true));          // another category
  c.add(stop_entry(6, "Bed", 1.2, 0.7, true, "RGB-D"));  // another perception
  KbEntry plain = stop_entry(7, "Bed", 1.2, 0.7, true);  // not a stop entry
  plain.tags = {"reflection"};
  c.add(plain);
  EXPECT_EQ(c.size(), 7u);

  const StopEvidence e = c.evidence({"Bed", "RGB", 1.2, 0.72});
  EXPECT_EQ(e.failed, 2);
  EXPECT_EQ(e.succeeded, 1);
  EXPECT_EQ(e.entries.front(), 1);  // the nearest first
  EXPECT_NEAR(e.success_rate(), 2.0 / 5.0, 1e-12);
  EXPECT_EQ(c.evidence({"Chair", "RGB", 1.2, 0.7}).count(), 0);
  EXPECT_NEAR(StopEvidence{}.success_rate(), 0.5, 1e-12);
  EXPECT_EQ(stop_score_tag(0.749), "score:0.7");
  EXPECT_EQ(stop_score_of(stop_entry(9, "Bed", 1, 0.41, true)), 0.4);
}

using test::FakeEnvironment;
using test::SceneBox;
using test::SyntheticScene;

CogDdnAgent mug_agent(KbReader kb, bool exploration_prior = false,
                      double reach_quantile = CogDdnSpec{}.reach_quantile) {
  auto m = shared_matcher("");
  EXPECT_TRUE(m.ok());
  CogDdnSpec spec;
  spec.perception.mode = PerceptionSpec::Mode::Oracle;
  spec.oracle_categories = std::vector<std::string>{"Mug"};
  spec.exploration_prior = exploration_prior;
  spec.reach_quantile = reach_quantile;
  return CogDdnAgent(spec, std::make_shared<BuiltinReasoner>(*m), std::move(kb));
}

using test::store_and_freeze;

// Decides and acts until Done; the records.
std::vector<StepRecord> drive_to_done(Agent& agent, Environment& env) {
  std::vector<StepRecord> out;
  for (int i = 0; i < 40; ++i) {
    StepRecord r = agent.decide(env.observe());
    if (!r.action) break;
    const ActResult res = env.act(*r.action);
    agent.observe_result(r, res);
    out.push_back(r);
    if (*r.action == Action::Done) break;
  }
  return out;
}

// One episode from the origin to a Done in `scene`, its outcome reported as `succeeded`: the
// Done and the stop entry the analytic process wrote for it.
struct OneStop {
  StepRecord done;
  KbEntry stop;
};
std::optional<OneStop> stop_once(const SyntheticScene& scene, bool succeeded) {
  FakeEnvironment env(scene);
  env.reset({{0, 0}, 0, 0});
  CogDdnAgent agent = mug_agent({});
  agent.reset("I want a hot drink", 1);
  const auto records = drive_to_done(agent, env);
  EXPECT_FALSE(records.empty());
  if (records.empty()) return std::nullopt;
  agent.observe_outcome({true, succeeded, std::nullopt});
  const std::vector<KbEntry> entries = agent.take_experiences();
  EXPECT_EQ(entries.size(), 1u);
  if (entries.size() != 1) return std::nullopt;
  return OneStop{records.back(), entries[0]};
}

// `episodes` identical episodes toward a mug, each Done's outcome reported as `succeeded`;
// their stop entries go into a fresh store, and a fresh agent meets the pose of that Done
// again.
struct Replayed {
  StepRecord first_done;
  StepRecord again;
  std::vector<int64_t> entry_ids;
  std::vector<KbEntry> written;
};
Replayed stop_then_meet_again(bool succeeded, int episodes) {
  SyntheticScene scene;
  scene.boxes.push_back({7, InstanceKind::Object, "Mug", {0.3, 0.8, 3.0}, {0.3, 0.3, 0.3}, 0});
  Replayed out;
  std::vector<KbEntry> written;
  for (int i = 0; i < episodes; ++i) {
    const std::optional<OneStop> one = stop_once(scene, succeeded);
    if (!one) return out;
    out.first_done = one->done;
    EXPECT_EQ(out.first_done.action, Action::Done);
    EXPECT_EQ(stop_outcome_of(one->stop), succeeded);
    EXPECT_EQ(one->stop.situation.target_categories, std::vector<std::string>{"Mug"});
    written.push_back(one->stop);
  }

  const test::FrozenKb kb = store_and_freeze(written);
  out.entry_ids = kb.ids;
  out.written = written;
  CogDdnAgent wiser = mug_agent(kb.snapshot);
  wiser.reset("I want a hot drink", 1);
  FakeEnvironment again(scene);
  again.reset(out.first_done.pose);
  out.again = wiser.decide(again.observe());
  return out;
}

TEST(CalibratedStopping, FailedStopsChangeTheDecisionInTheSameSituation) {
  // Three failed stops at the mug seen like this: the agent no longer trusts it (the Done was
  // already as close as a step allows) and looks on, saying which entries taught it so.
  const Replayed r = stop_then_meet_again(false, 3);
  ASSERT_TRUE(r.again.action);
  EXPECT_NE(*r.again.action, Action::Done) << r.again.thought.reasoning;
  EXPECT_EQ(r.again.process, StepProcess::Explore);
  ASSERT_EQ(r.entry_ids.size(), 3u);
  const std::string& why = r.again.thought.reasoning;
  for (int64_t id : r.entry_ids) {
    EXPECT_NE(std::find(r.again.kb_consulted.begin(), r.again.kb_consulted.end(), id),
              r.again.kb_consulted.end());
    EXPECT_NE(why.find("#" + std::to_string(id)), std::string::npos) << why;
  }
  EXPECT_NE(why.find("0 of 3 past stops at a Mug"), std::string::npos) << why;
  EXPECT_NE(why.find("not to be trusted"), std::string::npos) << why;
}

TEST(CalibratedStopping, AnInteractiveRunSeesStopEntriesAddedWhileItRuns) {
  // The live store (the studios, POST /v1/runs): entries a person adds in a KB editor after
  // the run started decide its next Done.
  namespace fs = std::filesystem;
  const Replayed taught = stop_then_meet_again(false, 3);
  ASSERT_EQ(taught.written.size(), 3u);
  const fs::path dir = fs::temp_directory_path() / ("cogddn_live_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto store = KbStore::open((dir / "kb.sqlite").string());
  ASSERT_TRUE(store.ok());
  auto retriever = KbRetriever::open(**store);
  ASSERT_TRUE(retriever.ok());
  CogDdnAgent agent =
      mug_agent(KbReader::live(std::shared_ptr<KbRetriever>(std::move(*retriever))));
  agent.reset("I want a hot drink", 1);
  SyntheticScene scene;
  scene.boxes.push_back({7, InstanceKind::Object, "Mug", {0.3, 0.8, 3.0}, {0.3, 0.3, 0.3}, 0});
  FakeEnvironment env(scene);
  env.reset(taught.first_done.pose);
  EXPECT_EQ(agent.decide(env.observe()).action, Action::Done) << "nothing learned yet";
  ASSERT_TRUE((*store)->insert_batch(taught.written).ok());
  const StepRecord after = agent.decide(env.observe());
  ASSERT_TRUE(after.action);
  EXPECT_NE(*after.action, Action::Done) << after.thought.reasoning;
  EXPECT_NE(after.thought.reasoning.find("0 of 3 past stops at a Mug"), std::string::npos)
      << after.thought.reasoning;
  fs::remove_all(dir);
}

TEST(CalibratedStopping, TwoFailedStopsAreNotEnoughToGiveUpOnATarget) {
  const Replayed r = stop_then_meet_again(false, 2);
  ASSERT_TRUE(r.again.action);
  EXPECT_EQ(*r.again.action, Action::Done);
  EXPECT_NE(r.again.thought.reasoning.find("failed too rarely to give up on it"), std::string::npos)
      << r.again.thought.reasoning;
}

TEST(CalibratedStopping, ASucceededStopKeepsTheDoneAndSaysSo) {
  const Replayed r = stop_then_meet_again(true, 1);
  ASSERT_TRUE(r.again.action);
  EXPECT_EQ(*r.again.action, Action::Done);
  EXPECT_NE(r.again.thought.reasoning.find("Stopping succeeded in 1 of 1 past stops at a Mug"),
            std::string::npos)
      << r.again.thought.reasoning;
}

TEST(StopCalibration, AnEmptyCategoryPoolsTheStopsOfEveryCategory) {
  StopCalibration c;
  c.add(stop_entry(1, "Bed", 1.2, 0.7, false));
  c.add(stop_entry(2, "Sofa", 1.1, 0.7, true));
  c.add(stop_entry(3, "Chair", 1.2, 0.7, true, "RGB-D"));  // another perception
  const StopEvidence e = c.evidence({"", "RGB", 1.2, 0.7});
  EXPECT_EQ(e.failed, 1);
  EXPECT_EQ(e.succeeded, 1);
  EXPECT_EQ(e.entries, (std::vector<int64_t>{1, 2}));
}

// A Done at a mug straight ahead with room to step (no stop entries yet), and the stop entry
// the analytic process writes for it.
struct OpenDone {
  SyntheticScene scene;
  StepRecord done;
  KbEntry stop;
};
OpenDone open_done() {
  OpenDone out;
  out.scene.boxes.push_back({7, InstanceKind::Object, "Mug", {0.0, 0.8, 3.0}, {0.3, 0.3, 0.3}, 0});
  if (const std::optional<OneStop> one = stop_once(out.scene, false))
    out.done = one->done, out.stop = one->stop;
  return out;
}

// With `stops` in a fresh store (their ids into `ids`), a fresh agent's decision at the open
// Done's pose.
StepRecord decide_at_done(const OpenDone& d, const std::vector<KbEntry>& stops,
                          std::vector<int64_t>* ids,
                          double reach_quantile = CogDdnSpec{}.reach_quantile) {
  const test::FrozenKb kb = store_and_freeze(stops);
  if (ids) *ids = kb.ids;
  CogDdnAgent agent = mug_agent(kb.snapshot, false, reach_quantile);
  agent.reset("I want a hot drink", 1);
  FakeEnvironment env(d.scene);
  env.reset(d.done.pose);
  return agent.decide(env.observe());
}

// Stops at other categories, `failed_here` failed ones at the Done's distance and
// `succeeded_nearer` succeeded ones a step nearer; the agent's next decision at that Done.
StepRecord meet_done_after(const OpenDone& d, int failed_here, int succeeded_nearer,
                           std::vector<int64_t>* ids = nullptr) {
  std::vector<KbEntry> stops;
  const double at = d.stop.situation.target_distance_m;
  for (int i = 0; i < failed_here + succeeded_nearer; ++i) {
    KbEntry e = d.stop;
    const bool nearer = i >= failed_here;
    e.situation.target_categories = {i % 2 ? "Bed" : "Sofa"};
    e.situation.target_distance_m = nearer ? at - 0.25 : at;
    e.tags = {kStopTag, nearer ? kStopSucceededTag : kStopFailedTag, stop_score_tag(1.0)};
    stops.push_back(e);
  }
  return decide_at_done(d, stops, ids);
}

TEST(CalibratedStopping, LearnsFromStopsAtAnyCategoryWhereToStop) {
  const OpenDone d = open_done();
  ASSERT_EQ(d.done.action, Action::Done);
  ASSERT_GT(d.stop.situation.target_distance_m, 0.7) << "the Done must leave room for a step";
  // Failed stops at this distance and succeeded ones a step nearer (other categories, the
  // same perception): the agent steps closer first and names the entries.
  std::vector<int64_t> ids;
  const StepRecord closer = meet_done_after(d, 3, 3, &ids);
  EXPECT_EQ(closer.action, Action::MoveAhead) << closer.thought.reasoning;
  EXPECT_EQ(closer.process, StepProcess::ExploitKb);
  const std::string& why = closer.thought.reasoning;
  EXPECT_NE(why.find("succeeded in 0 of 3"), std::string::npos) << why;
  EXPECT_NE(why.find("one step nearer"), std::string::npos) << why;
  EXPECT_NE(why.find("in 3 of 3"), std::string::npos) << why;
  for (int64_t id : ids)
    EXPECT_NE(std::find(closer.kb_consulted.begin(), closer.kb_consulted.end(), id),
              closer.kb_consulted.end());
  // Too few failures here, or nothing learned about stopping nearer: the Done stands.
  EXPECT_EQ(meet_done_after(d, 2, 3).action, Action::Done);
  EXPECT_EQ(meet_done_after(d, 3, 0).action, Action::Done);
}

TEST(StopCalibration, ReachIsAQuantileOfTrueOverJudgedDistance) {
  EXPECT_EQ(stop_goal_distance_tag(1.234), "goal_m:1.23");
  StopCalibration c;
  auto add = [&](int64_t id, const std::string& category, double judged, double truth,
                 const std::string& perception = "RGB") {
    KbEntry e = stop_entry(id, category, judged, 0.7, truth <= 1.5, perception);
    e.tags.push_back(stop_goal_distance_tag(truth));
    EXPECT_EQ(stop_goal_distance_of(e), std::round(truth * 100) / 100);
    c.add(e);
  };
  for (int i = 0; i < 10; ++i) add(i + 1, "Bed", 1.0, 1.0 + 0.1 * i);  // ratios 1.0 .. 1.9
  add(20, "Bed", 1.0, 5.0, "RGB-D");                                   // another perception
  add(21, "Bed", 5.0, 9.0);                      // judged farther than any Done: says little
  c.add(stop_entry(22, "Bed", 1.0, 0.7, true));  // no true distance
  const ReachEvidence bed = c.reach("RGB", "Bed", 0.75, 10);
  EXPECT_EQ(bed.stops, 10);
  EXPECT_TRUE(bed.per_category);
  EXPECT_NEAR(bed.ratio, 1.7, 1e-9);
  EXPECT_EQ(bed.entries, (std::vector<int64_t>{8, 9, 10}));
  // A category with too few stops of its own borrows the perception's.
  add(30, "Sofa", 2.0, 2.0);
  const ReachEvidence sofa = c.reach("RGB", "Sofa", 0.5, 10);
  EXPECT_FALSE(sofa.per_category);
  EXPECT_EQ(sofa.stops, 11);
  EXPECT_NEAR(sofa.ratio, 1.4, 1e-9);  // 1.0 .. 1.9 and Sofa's 1.0: the sixth of eleven
  EXPECT_EQ(c.reach("RGB-D", "Bed", 0.75, 10).stops, 0);
  EXPECT_EQ(c.reach("RGB", "Bed", 0.75, 12).stops, 0);
}

// The open Done's stop entry, ten times, each saying the mug really was `ratio` times as far
// as judged; the agent's next decision at that Done.
StepRecord meet_done_after_reach(const OpenDone& d, double ratio, std::vector<int64_t>* ids,
                                 double reach_quantile = CogDdnSpec{}.reach_quantile) {
  std::vector<KbEntry> stops;
  for (int i = 0; i < 10; ++i) {
    KbEntry e = d.stop;
    e.tags = {kStopTag, kStopSucceededTag, stop_score_tag(1.0),
              stop_goal_distance_tag(ratio * d.stop.situation.target_distance_m)};
    stops.push_back(e);
  }
  return decide_at_done(d, stops, ids, reach_quantile);
}

TEST(CalibratedReach, StopsThatWereFartherThanJudgedMakeTheAgentStepCloser) {
  const OpenDone d = open_done();
  ASSERT_EQ(d.done.action, Action::Done);
  const double judged = d.stop.situation.target_distance_m;
  ASSERT_GT(judged, 0.7) << "the Done must leave room for a step";
  ASSERT_LT(judged, 1.2);
  // Past mugs judged this far were 1.6 times as far: beyond the reasoner's reach.
  std::vector<int64_t> ids;
  const StepRecord closer = meet_done_after_reach(d, 1.6, &ids);
  EXPECT_EQ(closer.action, Action::MoveAhead) << closer.thought.reasoning;
  EXPECT_EQ(closer.process, StepProcess::ExploitKb);
  const std::string& why = closer.thought.reasoning;
  EXPECT_NE(why.find("Past stops with a known distance (10 at a Mug"), std::string::npos) << why;
  EXPECT_NE(why.find("at up to " + fixed1(judged * 1.6) + " m"), std::string::npos) << why;
  ASSERT_EQ(ids.size(), 10u);
  // the stops that set the quantile are the ones named
  EXPECT_NE(std::find(closer.kb_consulted.begin(), closer.kb_consulted.end(), ids[5]),
            closer.kb_consulted.end());
  EXPECT_NE(why.find("#" + std::to_string(ids[5])), std::string::npos) << why;
  // Judged right: the Done stands.
  const StepRecord stays = meet_done_after_reach(d, 1.0, &ids);
  EXPECT_EQ(stays.action, Action::Done) << stays.thought.reasoning;
  // Off (--reach-quantile 0): the Done stands whatever the stops say.
  EXPECT_EQ(meet_done_after_reach(d, 1.6, &ids, 0).action, Action::Done);
}

TEST(CalibratedReach, ABlockedWayKeepsTheDone) {
  OpenDone d = open_done();
  ASSERT_EQ(d.done.action, Action::Done);
  EXPECT_EQ(meet_done_after_reach(d, 1.6, nullptr).action, Action::MoveAhead);
  // A shelf at head height just in front of the agent at that Done (a level camera sees no
  // floor this near): the mug stays in view below it, and no step fits (it needs 0.53 m).
  ASSERT_EQ(d.done.pose.yaw_deg, 0);  // facing +z
  ASSERT_EQ(d.done.pose.horizon_deg, 0);
  const Vec2 at = d.done.pose.position;
  d.scene.boxes.push_back(
      {8, InstanceKind::Wall, "", {at.x, 1.55, at.z + 0.45}, {1.0, 0.4, 0.1}, 0});
  const StepRecord blocked = meet_done_after_reach(d, 1.6, nullptr);
  EXPECT_EQ(blocked.action, Action::Done) << blocked.thought.reasoning;
}

TEST(CalibratedReach, TheAnalyticProcessWritesHowFarTheGoalReallyWas) {
  SyntheticScene scene;
  scene.boxes.push_back({7, InstanceKind::Object, "Mug", {0.0, 0.8, 3.0}, {0.3, 0.3, 0.3}, 0});
  FakeEnvironment env(scene);
  env.reset({{0, 0}, 0, 0});
  CogDdnAgent agent = mug_agent({});
  agent.reset("I want a hot drink", 1);
  ASSERT_FALSE(drive_to_done(agent, env).empty());
  agent.observe_outcome({true, true, 1.234});
  const std::vector<KbEntry> entries = agent.take_experiences();
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(stop_goal_distance_of(entries[0]), 1.23);
}

TEST(ContextPrior, LiftsLandmarksSeenWhereAGoalWasFound) {
  ContextPrior prior;
  auto find = [&](int64_t id, const std::string& goal, std::vector<std::string> context) {
    KbEntry e = stop_entry(id, goal, 1.0, 0.8, true);
    for (const std::string& c : context) e.tags.push_back(context_tag(c));
    prior.add(e);
  };
  find(1, "Mug", {"CoffeeMachine", "Chair"});
  find(2, "Mug", {"CoffeeMachine"});
  find(3, "Pillow", {"Bed", "Chair"});
  find(4, "Pillow", {"Bed", "Chair"});
  KbEntry failed = stop_entry(5, "Mug", 1.0, 0.8, false);  // failures teach no context
  failed.tags.push_back(context_tag("Toilet"));
  prior.add(failed);
  EXPECT_EQ(prior.finds("RGB"), 4);
  auto ev = prior.best("RGB", {"Mug"}, {"Chair", "CoffeeMachine", "Toilet"});
  ASSERT_TRUE(ev);
  EXPECT_EQ(ev->landmark, "CoffeeMachine");  // Chair is in view at finds of anything
  EXPECT_EQ(ev->together, 2);
  EXPECT_NEAR(ev->lift, 2.0, 1e-12);  // (2/2) / (2/4)
  EXPECT_EQ(ev->entries, (std::vector<int64_t>{1, 2}));
  EXPECT_FALSE(prior.best("RGB", {"Mug"}, {"Chair", "Toilet"}));
  EXPECT_FALSE(prior.best("RGB-D", {"Mug"}, {"CoffeeMachine"}));
}

TEST(ExplorationPrior, HeadsForALandmarkWhereTheGoalWasFoundAndSaysWhy) {
  // A table 3 m ahead on the right, nothing else: the prior says mugs were found with it.
  SyntheticScene scene;
  scene.boxes.push_back(
      {8, InstanceKind::Object, "DiningTable", {1.5, 0.35, 3.0}, {1.2, 0.7, 0.8}, 0});
  std::vector<KbEntry> finds;
  for (int i = 0; i < 3; ++i) {
    KbEntry e = stop_entry(0, "Mug", 1.0, 0.9, true, "RGB-D + exact ids");
    e.tags.push_back(context_tag("DiningTable"));
    finds.push_back(e);
  }
  for (int i = 0; i < 3; ++i) {  // finds without a table: the table's lift is (3/3) / (3/6)
    KbEntry elsewhere = stop_entry(0, "Pillow", 1.0, 0.9, true, "RGB-D + exact ids");
    elsewhere.tags.push_back(context_tag("Bed"));
    finds.push_back(elsewhere);
  }
  const test::FrozenKb kb = store_and_freeze(finds);
  ASSERT_EQ(kb.ids.size(), finds.size());
  auto plan_with = [&](bool prior) {
    CogDdnAgent agent = mug_agent(kb.snapshot, prior);
    agent.reset("I want a hot drink", 1);
    FakeEnvironment env(scene);
    env.reset({{0, 0}, 0, 30});
    return agent.decide(env.observe());
  };
  const StepRecord with = plan_with(true);
  EXPECT_EQ(with.process, StepProcess::Explore);
  EXPECT_NE(with.thought.reasoning.find("a Mug was found with a DiningTable in view (3 of 3 finds"),
            std::string::npos)
      << with.thought.reasoning;
  for (int i = 0; i < 3; ++i)
    EXPECT_NE(std::find(with.kb_consulted.begin(), with.kb_consulted.end(), kb.ids[size_t(i)]),
              with.kb_consulted.end());
  ASSERT_FALSE(with.thought.decision.empty());
  EXPECT_EQ(with.thought.decision.front(), Action::RotateRight) << "the table is on the right";
  const StepRecord without = plan_with(false);
  EXPECT_EQ(without.thought.reasoning.find("past experiences"), std::string::npos);
}

}  // namespace
}  // namespace cogddn::core
