#include "core/loop/cogddn_agent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>

#include "core/kb/store.h"
#include "core/kb/transfer.h"
#include "core/loop/baseline_agents.h"
#include "core/reason/builtin/builtin_reasoner.h"
#include "core/runtime/agent_factory.h"
#include "tests/core/fake_environment.h"

namespace cogddn::core {
namespace {

using test::FakeEnvironment;
using test::HiddenWall;
using test::SceneBox;
using test::SyntheticScene;

std::shared_ptr<Reasoner> builtin() {
  auto m = shared_matcher("");
  EXPECT_TRUE(m.ok());
  return std::make_shared<BuiltinReasoner>(*m);
}

// An agent whose matcher is the oracle's (so tests exercise the processes, not matching),
// with oracle perception unless noisy is asked for.
CogDdnAgent make_agent(std::vector<std::string> goals, KbSnapshot kb = {}, bool reflection = true,
                       const std::string& house = "gen:1", bool across_houses = false) {
  CogDdnSpec spec;
  spec.perception.mode = PerceptionSpec::Mode::Oracle;
  spec.oracle_categories = std::move(goals);
  spec.reflection = reflection;
  spec.house = house;
  spec.copy_reflection_across_houses = across_houses;
  return CogDdnAgent(spec, builtin(), std::move(kb));
}

SceneBox mug_at(double x, double z) {
  return {7, InstanceKind::Object, "Mug", {x, 0.8, z}, {0.3, 0.3, 0.3}, 0};
}
SceneBox table_at(double x, double z) {
  return {8, InstanceKind::Object, "DiningTable", {x, 0.35, z}, {1.2, 0.7, 0.8}, 0};
}

// Runs decide/act until Done or `max_steps`, returning the records.
std::vector<StepRecord> drive(Agent& agent, Environment& env, int max_steps) {
  std::vector<StepRecord> out;
  for (int i = 0; i < max_steps; ++i) {
    StepRecord r = agent.decide(env.observe());
    if (!r.action) break;
    const ActResult res = env.act(*r.action);
    r.action_success = res.success;
    agent.observe_result(r, res);
    out.push_back(r);
    if (*r.action == Action::Done) break;
  }
  return out;
}

TEST(ShortTermMemory, RecordsRepeatedRotationsOnce) {
  ShortTermMemory m;
  m.record(Action::MoveAhead, true);
  for (int i = 0; i < 4; ++i) m.record(Action::RotateLeft, true);
  m.record(Action::RotateRight, true);
  m.record(Action::MoveAhead, false);
  ASSERT_EQ(m.items().size(), 4u);
  EXPECT_EQ(m.items()[1].action, Action::RotateLeft);
  EXPECT_EQ(m.items()[1].count, 4);
  EXPECT_EQ(m.to_text(), "MoveAhead, RotateLeft x4, RotateRight, MoveAhead (blocked)");
  // moves are not folded: two steps forward are two items
  m.record(Action::MoveAhead, true);
  m.record(Action::MoveAhead, true);
  EXPECT_EQ(m.items().size(), 6u);
  EXPECT_EQ(m.rotation_since_move_deg(), 0);
}

// Only oracle perception hands the renderer's instance ids on; noisy detections carry the
// agent's own track ids (1, 2, ... per episode).
TEST(CogDdnAgent, NoisyTracksAreTheAgentsOwnNotTheRenderers) {
  SyntheticScene scene;
  scene.boxes.push_back({700, InstanceKind::Object, "Mug", {0.3, 0.8, 2.0}, {0.3, 0.3, 0.3}, 0});
  scene.boxes.push_back(
      {900, InstanceKind::Object, "DiningTable", {-0.6, 0.35, 3.0}, {1.2, 0.7, 0.8}, 0});
  for (PerceptionSpec::Mode mode : {PerceptionSpec::Mode::Oracle, PerceptionSpec::Mode::Noisy}) {
    FakeEnvironment env(scene);
    env.reset({{0, 0}, 0, 30});
    CogDdnSpec spec;
    spec.perception.mode = mode;
    spec.perception.false_positives_per_frame = 0;  // only the two boxes, for the id check
    spec.oracle_categories = {"Mug"};
    CogDdnAgent agent(spec, builtin(), KbSnapshot{});
    agent.reset("I want a hot drink", 3);
    std::set<uint32_t> ids;
    for (const StepRecord& r : drive(agent, env, 6))
      for (const Detection& d : r.detections) ids.insert(d.instance_id);
    ASSERT_FALSE(ids.empty());
    for (uint32_t id : ids)
      if (mode == PerceptionSpec::Mode::Oracle)
        EXPECT_TRUE(id == 700 || id == 900) << id;
      else
        EXPECT_TRUE(id >= 1 && id < 100) << "noisy passed on the renderer's id " << id;
  }
}

TEST(CogDdnAgent, ExploreReturnsASequenceAndPopsItWhileNothingMatches) {
  SyntheticScene scene;  // open floor, nothing that satisfies "Mug"
  scene.boxes.push_back(table_at(0, 5));
  FakeEnvironment env(scene);
  env.reset({{0, 0}, 0, 30});
  CogDdnAgent agent = make_agent({"Mug"});
  agent.reset("I want a hot drink", 1);
  StepRecord first = agent.decide(env.observe());
  EXPECT_EQ(first.process, StepProcess::Explore);
  EXPECT_GT(first.thought.decision.size(), 1u) << "explore must plan a sequence";
  EXPECT_FALSE(first.thought.description.empty());
  EXPECT_FALSE(first.thought.reasoning.empty());
  ASSERT_TRUE(first.action);
  const ActResult r = env.act(*first.action);
  agent.observe_result(first, r);
  StepRecord second = agent.decide(env.observe());
  EXPECT_EQ(second.process, StepProcess::ExploreQueued);
  ASSERT_TRUE(second.action);
  EXPECT_EQ(*second.action, first.thought.decision[1]);
}

// Steps a reflection-free agent (X is then the fast process's alone to heed) until a MoveAhead
// is blocked: that step's record and the decision right after it.
struct FirstBlock {
  StepRecord blocked;
  StepRecord next;
};
std::optional<FirstBlock> first_block(FakeEnvironment& env, int max_steps) {
  CogDdnAgent agent = make_agent({"Mug"}, {}, /*reflection=*/false);
  agent.reset("I want a hot drink", 1);
  for (int i = 0; i < max_steps; ++i) {
    StepRecord rec = agent.decide(env.observe());
    EXPECT_TRUE(rec.action);
    if (!rec.action) return std::nullopt;
    const ActResult res = env.act(*rec.action);
    agent.observe_result(rec, res);
    if (*rec.action == Action::MoveAhead && !res.success)
      return FirstBlock{std::move(rec), agent.decide(env.observe())};
  }
  return std::nullopt;
}

TEST(CogDdnAgent, ASetObstacleFlagMakesExploreReplan) {
  SyntheticScene scene;
  FakeEnvironment env(scene);
  // a box of glass around the start, invisible to depth: whichever way the plan walks, it hits it
  for (auto [a, b] : {std::pair<Vec2, Vec2>{{-0.6, -0.6}, {0.6, -0.6}},
                      {{0.6, -0.6}, {0.6, 0.6}},
                      {{0.6, 0.6}, {-0.6, 0.6}},
                      {{-0.6, 0.6}, {-0.6, -0.6}}})
    env.hidden.push_back({a, b});
  env.reset({{0, 0}, 0, 30});
  const std::optional<FirstBlock> b = first_block(env, 60);
  ASSERT_TRUE(b);
  ASSERT_FALSE(b->blocked.queue.empty()) << "the block should interrupt a queued plan";
  EXPECT_TRUE(b->next.obstacle_flag);
  EXPECT_EQ(b->next.process, StepProcess::Explore)
      << "X must force a new plan, not pop the old one";
  ASSERT_FALSE(b->next.thought.decision.empty());
  EXPECT_NE(b->next.thought.decision.front(), Action::MoveAhead)
      << "not straight into the obstacle again";
}

TEST(CogDdnAgent, ASetObstacleFlagStopsExploitWalkingIntoTheSameObstacle) {
  // A mug straight ahead behind glass that depth does not see: the free floor looks clear,
  // yet the step is blocked. Without reflection to step in, the fast process itself must
  // not take that step again.
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.0, 3.0));
  FakeEnvironment env(scene);
  env.hidden.push_back({{-1.5, 1.0}, {1.5, 1.0}});
  env.reset({{0, 0}, 0, 0});
  const std::optional<FirstBlock> b = first_block(env, 40);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->blocked.process, StepProcess::Exploit);
  EXPECT_TRUE(b->next.obstacle_flag);
  ASSERT_TRUE(b->next.action);
  EXPECT_NE(*b->next.action, Action::MoveAhead) << b->next.thought.reasoning;
}

TEST(CogDdnAgent, ExploitTakesSingleActionsAndDoneCarriesTheMatchedBox) {
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.3, 3.0));
  FakeEnvironment env(scene);
  env.reset({{0, 0}, 0, 0});
  CogDdnAgent agent = make_agent({"Mug"});
  agent.reset("I want a hot drink", 1);
  const auto records = drive(agent, env, 40);
  ASSERT_FALSE(records.empty());
  bool exploited = false;
  for (const StepRecord& r : records)
    if (r.process == StepProcess::Exploit) {
      exploited = true;
      EXPECT_EQ(r.thought.decision.size(), 1u) << "exploit decides one action at a time";
    }
  EXPECT_TRUE(exploited);
  const StepRecord& last = records.back();
  ASSERT_EQ(last.action, Action::Done);
  ASSERT_TRUE(last.selected_box);
  ASSERT_FALSE(last.matched.empty());
  const Detection& target = last.detections[last.matched.front().detection];
  EXPECT_EQ(target.category, "Mug");
  EXPECT_EQ(*last.selected_box, target.box);
  EXPECT_LE(distance(env.pose().position, {0.3, 3.0}), 1.5);
}

TEST(CogDdnAgent, ReflectionWritesAnEntryThatTheFastPathUsesNextTime) {
  namespace fs = std::filesystem;
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(0.0, 3.5));
  FakeEnvironment env(scene);
  env.hidden.push_back({{-0.4, 0.5}, {0.4, 0.5}});  // a glass pane between the agent and the mug
  const Pose start{{0, 0}, 0, 0};
  env.reset(start);
  CogDdnAgent agent = make_agent({"Mug"});
  agent.reset("I want a hot drink", 1);
  std::optional<StepRecord> blocked_step, reflect_step;
  for (int i = 0; i < 20 && !reflect_step; ++i) {
    StepRecord rec = agent.decide(env.observe());
    ASSERT_TRUE(rec.action);
    const ActResult res = env.act(*rec.action);
    agent.observe_result(rec, res);
    if (rec.process == StepProcess::Reflect)
      reflect_step = rec;
    else if (*rec.action == Action::MoveAhead && !res.success)
      blocked_step = rec;
  }
  ASSERT_TRUE(blocked_step) << "the exploit move into the pane must be blocked";
  ASSERT_TRUE(reflect_step) << "a blocked exploit move calls the analytic process";
  ASSERT_TRUE(reflect_step->hindrance);
  EXPECT_EQ(reflect_step->hindrance->kind, HindranceKind::BlockedMove);
  ASSERT_EQ(reflect_step->kb_written.size(), 1u);
  const Action corrected = reflect_step->thought.decision.front();
  EXPECT_NE(corrected, Action::MoveAhead);

  const std::vector<KbEntry> written = agent.take_experiences();
  ASSERT_EQ(written.size(), 1u);
  EXPECT_EQ(written[0].source, KbSource::Reflection);
  EXPECT_EQ(written[0].situation.process, KbProcess::Exploit);
  EXPECT_EQ(written[0].situation.target_categories, std::vector<std::string>{"Mug"});
  EXPECT_NE(std::find(written[0].tags.begin(), written[0].tags.end(), "house:gen:1"),
            written[0].tags.end());

  // Store it, and meet the same situation again with a fresh agent.
  const fs::path dir = fs::temp_directory_path() / ("cogddn_reflect_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto store = KbStore::open((dir / "kb.sqlite").string());
  ASSERT_TRUE(store.ok());
  ASSERT_TRUE((*store)->insert_batch(written).ok());
  auto snapshot = KbSnapshot::load(**store);
  ASSERT_TRUE(snapshot.ok());
  CogDdnAgent wiser = make_agent({"Mug"}, *snapshot);
  wiser.reset("I want a hot drink", 1);
  FakeEnvironment again(scene);
  again.hidden = env.hidden;
  again.reset(blocked_step->pose);
  const StepRecord first = wiser.decide(again.observe());
  EXPECT_EQ(first.process, StepProcess::ExploitKb);
  ASSERT_TRUE(first.action);
  EXPECT_EQ(*first.action, corrected) << "the stored correction decides, not the straight move";
  ASSERT_TRUE(first.thought.kb_entry);
  EXPECT_EQ(first.kb_consulted.front(), *first.thought.kb_entry);

  // In another house the correction is not copied (kb/transfer.h) unless asked for.
  auto meet_in = [&](const std::string& house, bool across) {
    CogDdnAgent other = make_agent({"Mug"}, *snapshot, true, house, across);
    other.reset("I want a hot drink", 1);
    FakeEnvironment there(scene);
    there.hidden = env.hidden;
    there.reset(blocked_step->pose);
    return other.decide(there.observe());
  };
  const StepRecord elsewhere = meet_in("gen:2", false);
  EXPECT_EQ(elsewhere.process, StepProcess::Exploit);
  EXPECT_FALSE(elsewhere.thought.kb_entry);
  EXPECT_TRUE(elsewhere.kb_consulted.empty());
  EXPECT_EQ(elsewhere.action, Action::MoveAhead);
  const StepRecord copied = meet_in("gen:2", true);
  EXPECT_EQ(copied.process, StepProcess::ExploitKb);
  EXPECT_EQ(copied.action, corrected);
  fs::remove_all(dir);
}

TEST(KbTransfer, ReflectionEntriesDecideInTheirOwnHouseExpertAndUserEntriesEverywhere) {
  KbEntry e;
  e.source = KbSource::Reflection;
  e.tags = {"reflection", house_tag("gen:7")};
  EXPECT_TRUE(transfers_to(e, "gen:7", false));
  EXPECT_FALSE(transfers_to(e, "gen:8", false));
  EXPECT_FALSE(transfers_to(e, "", false));
  EXPECT_TRUE(transfers_to(e, "gen:8", true));
  e.tags = {"reflection"};  // written before entries named their house
  EXPECT_FALSE(transfers_to(e, "gen:7", false));
  e.source = KbSource::Expert;
  EXPECT_TRUE(transfers_to(e, "gen:8", false));
  e.source = KbSource::User;
  EXPECT_TRUE(transfers_to(e, "", false));
}

TEST(CogDdnAgent, RunsAnEpisodeWithNoOracleAnywhere) {
  // The agent is built from a spec, a reasoner and a knowledge base: no Oracle exists in
  // this test, so nothing privileged can reach the reasoners.
  SyntheticScene scene;
  scene.boxes.push_back(mug_at(-1.0, 2.5));
  FakeEnvironment env(scene);
  env.reset({{0, 0}, 0, 0});
  CogDdnSpec spec;  // learned matcher, noisy perception: the headline configuration
  CogDdnAgent agent(spec, builtin(), KbSnapshot{});
  agent.reset("I would like a cup of coffee", 3);
  const auto records = drive(agent, env, 60);
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records.front().memory_mode, "short");
  EXPECT_EQ(records.front().modality, "depth + detections");
}

TEST(RandomAgent, IsDeterministicForASeedAndSelectsOneOfItsDetectionsAtDone) {
  SyntheticScene scene;
  scene.boxes.push_back(table_at(0, 3));
  scene.boxes.push_back(mug_at(0.4, 2.0));
  FakeEnvironment env(scene);
  RandomAgent a{PerceptionSpec{}}, b{PerceptionSpec{}};
  a.reset("", 5);
  b.reset("", 5);
  env.reset({{0, 0}, 0, 0});
  int dones = 0, selected = 0;
  for (int i = 0; i < 200; ++i) {
    const Observation obs = env.observe();
    StepRecord ra = a.decide(obs), rb = b.decide(obs);
    ASSERT_EQ(ra.action, rb.action);
    ASSERT_EQ(ra.selected_box.has_value(), rb.selected_box.has_value());
    if (ra.action != Action::Done) {
      EXPECT_TRUE(ra.detections.empty()) << "perception runs only for Done";
      continue;
    }
    ++dones;
    EXPECT_EQ(ra.selected_box.has_value(), !ra.detections.empty());
    if (!ra.selected_box) continue;
    ++selected;
    EXPECT_EQ(*ra.selected_box, *rb.selected_box);
    const bool one_of_them =
        std::any_of(ra.detections.begin(), ra.detections.end(),
                    [&](const Detection& d) { return d.box == *ra.selected_box; });
    EXPECT_TRUE(one_of_them) << "the box is one of the detections";
  }
  EXPECT_GT(dones, 0);
  EXPECT_GT(selected, 0) << "the synthetic scene has objects in view";
}

}  // namespace
}  // namespace cogddn::core
