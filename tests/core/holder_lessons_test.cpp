// Holder lessons: the analytic process judges each detour to a receptacle by whether
// something that satisfies the demand came into view, and the fast process looks around
// first where going closer to that receptacle seldom paid.
#include "core/kb/holder_lessons.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/kb/kb_reader.h"
#include "core/loop/cogddn_agent.h"
#include "core/loop/holder_detour.h"
#include "core/reason/builtin/builtin_reasoner.h"
#include "core/runtime/agent_factory.h"
#include "tests/core/fake_environment.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::core {
namespace {

KbEntry holder_lesson(int64_t id, const std::string& receptacle, const std::string& wanted,
                      bool paid, const std::string& perception = "RGB") {
  HolderDetour d{receptacle, wanted, {}, {Action::MoveAhead}, 3};
  d.situation.perception = perception;
  KbEntry e = holder_entry(d, paid, paid ? wanted : "", "I want a hot drink");
  e.id = id;
  return e;
}

TEST(HolderLessons, AWantedCategoryHasItsOwnTriesOnceThereAreEnoughElseAllArePooled) {
  HolderLessons l;
  l.add(holder_lesson(1, "CounterTop", "Mug", false));
  l.add(holder_lesson(2, "CounterTop", "Mug", true));
  l.add(holder_lesson(3, "CounterTop", "Apple", false));
  l.add(holder_lesson(4, "CounterTop", "Apple", false));
  l.add(holder_lesson(5, "CounterTop", "Mug", false, "RGB-D"));  // another perception
  l.add(holder_lesson(6, "Sofa", "Mug", true));
  KbEntry plain = holder_lesson(7, "CounterTop", "Mug", false);
  plain.tags = {"reflection"};  // not a holder entry
  l.add(plain);
  EXPECT_EQ(l.size(), 6u);

  const HolderEvidence own = l.evidence("RGB", "CounterTop", "Mug", 2);
  EXPECT_TRUE(own.per_category);
  EXPECT_EQ(own.paid, 1);
  EXPECT_EQ(own.unpaid, 1);
  EXPECT_EQ(own.entries, (std::vector<int64_t>{2, 1}));  // the latest first

  const HolderEvidence pooled = l.evidence("RGB", "CounterTop", "Mug", 3);
  EXPECT_FALSE(pooled.per_category);
  EXPECT_EQ(pooled.count(), 4);
  EXPECT_NEAR(pooled.paid_rate(), 2.0 / 6.0, 1e-12);
  EXPECT_EQ(l.evidence("RGB", "CounterTop", "Mug", 5).count(), 0);  // too few tries either way

  const auto seldom =
      l.seldom_paid("RGB", {"Sofa", "CounterTop", "CounterTop", "Bed"}, "Apple", 2, 0.3);
  ASSERT_EQ(seldom.size(), 1u);  // the Sofa's 1 try is too few, the Bed has none
  EXPECT_EQ(seldom[0].receptacle, "CounterTop");
  EXPECT_EQ(seldom[0].evidence.unpaid, 2);
}

TEST(HolderLessons, ADetourIsPaidByAMatchUntilItsLookAroundIsOver) {
  const HolderDetour d{"CounterTop", "Mug", {}, {Action::RotateRight, Action::MoveAhead}, 10};
  EXPECT_EQ(d.judge_by(), 10 + 2 + kHolderLookSteps);
  EXPECT_EQ(judge_detour(d, 12, std::string("Kettle")), true);
  EXPECT_EQ(judge_detour(d, d.judge_by(), std::nullopt), std::nullopt);
  EXPECT_EQ(judge_detour(d, d.judge_by() + 1, std::nullopt), false);

  const KbEntry paid = holder_entry(d, true, "Kettle", "I want a hot drink");
  EXPECT_EQ(paid.decision, d.plan);
  const auto o = holder_outcome_of(paid);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->receptacle, "CounterTop");
  EXPECT_EQ(o->wanted, "Mug");
  EXPECT_TRUE(o->paid);
  const KbEntry unpaid = holder_entry(d, false, "", "I want a hot drink");
  EXPECT_FALSE(holder_outcome_of(unpaid)->paid);
  EXPECT_TRUE(std::all_of(unpaid.decision.begin(), unpaid.decision.end(),
                          [](Action a) { return a == Action::RotateRight; }));
}

using test::FakeEnvironment;
using test::SyntheticScene;

// A counter 3 m ahead (a common place for a mug) and no mug anywhere.
SyntheticScene counter_without_mug() {
  SyntheticScene scene;
  scene.boxes.push_back(
      {5, InstanceKind::Object, "CounterTop", {0.0, 0.45, 3.2}, {1.2, 0.9, 0.6}, 0});
  return scene;
}

CogDdnAgent mug_seeker(KbReader kb) {
  auto m = shared_matcher("");
  EXPECT_TRUE(m.ok());
  CogDdnSpec spec;
  spec.perception.mode = PerceptionSpec::Mode::Oracle;
  spec.oracle_categories = std::vector<std::string>{"Mug"};
  return CogDdnAgent(spec, std::make_shared<BuiltinReasoner>(*m), std::move(kb));
}

// One episode of `steps` steps from the origin; the records and what the analytic process
// wrote.
struct Walk {
  std::vector<StepRecord> records;
  std::vector<KbEntry> written;
};
Walk walk(CogDdnAgent& agent, int steps) {
  FakeEnvironment env(counter_without_mug());
  env.reset({{0, 0}, 0, 0});
  agent.reset("I want a hot drink", 1);
  Walk out;
  for (int i = 0; i < steps; ++i) {
    StepRecord r = agent.decide(env.observe());
    if (!r.action) break;
    agent.observe_result(r, env.act(*r.action));
    out.records.push_back(std::move(r));
  }
  out.written = agent.take_experiences();
  return out;
}

bool mentions(const std::vector<Action>& plan, Action a) {
  return std::find(plan.begin(), plan.end(), a) != plan.end();
}

TEST(HolderLessons, FruitlessDetoursChangeTheDecisionInTheSameSituation) {
  // Unlearned, the agent walks to the counter; nothing wanted comes into view there, and the
  // analytic process writes so.
  CogDdnAgent naive = mug_seeker({});
  const Walk first = walk(naive, 30);
  ASSERT_FALSE(first.records.empty());
  const StepRecord& opening = first.records.front();
  EXPECT_NE(opening.thought.reasoning.find("CounterTop"), std::string::npos)
      << opening.thought.reasoning;
  EXPECT_TRUE(mentions(opening.thought.decision, Action::MoveAhead));
  std::vector<KbEntry> lessons;
  for (const KbEntry& e : first.written)
    if (auto o = holder_outcome_of(e)) {
      EXPECT_EQ(o->receptacle, "CounterTop");
      EXPECT_EQ(o->wanted, "Mug");
      EXPECT_FALSE(o->paid);
      lessons.push_back(e);
    }
  ASSERT_FALSE(lessons.empty());

  // Five such detours later, the same start: the agent looks around first and says which
  // entries taught it so.
  const std::vector<KbEntry> five(5, lessons.front());
  const test::FrozenKb kb = test::store_and_freeze(five);
  ASSERT_EQ(kb.ids.size(), 5u);
  CogDdnAgent wiser = mug_seeker(kb.snapshot);
  const StepRecord again = walk(wiser, 1).records.at(0);
  EXPECT_FALSE(mentions(again.thought.decision, Action::MoveAhead)) << again.thought.reasoning;
  EXPECT_TRUE(mentions(again.thought.decision, Action::RotateRight));
  const std::string& why = again.thought.reasoning;
  EXPECT_NE(why.find("in only 0 of 5 past tries"), std::string::npos) << why;
  EXPECT_NE(why.find("look around here first"), std::string::npos) << why;
  for (size_t i = 0; i < 4; ++i) {  // the latest four are named and consulted
    const int64_t id = kb.ids[kb.ids.size() - 1 - i];
    EXPECT_NE(why.find("#" + std::to_string(id)), std::string::npos) << why;
    EXPECT_NE(std::find(again.kb_consulted.begin(), again.kb_consulted.end(), id),
              again.kb_consulted.end());
  }

  // With holder lessons off, the same knowledge base leaves the decision as it was.
  auto m = shared_matcher("");
  ASSERT_TRUE(m.ok());
  CogDdnSpec off;
  off.perception.mode = PerceptionSpec::Mode::Oracle;
  off.oracle_categories = std::vector<std::string>{"Mug"};
  off.holder_min_paid = 0;
  CogDdnAgent unmoved(off, std::make_shared<BuiltinReasoner>(*m), kb.snapshot);
  EXPECT_EQ(walk(unmoved, 1).records.at(0).thought.decision, opening.thought.decision);
}

}  // namespace
}  // namespace cogddn::core
