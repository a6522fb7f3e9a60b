#include "core/session/session.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "core/loop/cogddn_agent.h"
#include "core/reason/builtin/builtin_reasoner.h"
#include "core/runtime/agent_factory.h"
#include "tests/core/fake_environment.h"

namespace cogddn::core {
namespace {

// Counts every call into the reasoner it wraps, to prove that reads never decide.
class CountingReasoner : public Reasoner {
 public:
  explicit CountingReasoner(std::shared_ptr<Reasoner> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  MatchOutput match(const MatchInput& in) override { return ++calls, inner_->match(in); }
  Thought explore(const ExploreInput& in) override { return ++calls, inner_->explore(in); }
  Thought exploit(const ExploitInput& in) override { return ++calls, inner_->exploit(in); }
  Thought reflect(const ReflectInput& in) override { return ++calls, inner_->reflect(in); }
  std::atomic<int> calls{0};

 private:
  std::shared_ptr<Reasoner> inner_;
};

struct Fixture {
  std::shared_ptr<CountingReasoner> reasoner;
  std::unique_ptr<Session> session;
};

Fixture make_session(int max_steps = 100, bool with_mug = true) {
  auto matcher = shared_matcher("");
  EXPECT_TRUE(matcher.ok());
  Fixture f;
  f.reasoner = std::make_shared<CountingReasoner>(std::make_shared<BuiltinReasoner>(*matcher));
  test::SyntheticScene scene;
  if (with_mug)
    scene.boxes.push_back({7, InstanceKind::Object, "Mug", {0.5, 0.8, 3.0}, {0.3, 0.3, 0.3}, 0});
  CogDdnSpec spec;
  spec.perception.mode = PerceptionSpec::Mode::Oracle;
  spec.oracle_categories = std::vector<std::string>{"Mug"};
  SessionParts parts;
  parts.env = std::make_unique<test::FakeEnvironment>(scene);
  parts.agent = std::make_unique<CogDdnAgent>(spec, f.reasoner, KbSnapshot{});
  parts.spec.demand = "I want a hot drink";
  parts.spec.goal_categories = {"Mug"};
  parts.spec.start = {{0, 0}, 0, 0};
  parts.spec.max_steps = max_steps;
  f.session = std::make_unique<Session>(std::move(parts));
  return f;
}

TEST(Session, StartsWithObservationZero) {
  auto f = make_session();
  EXPECT_EQ(f.session->record_count(), 1);
  auto r0 = f.session->record(0);
  ASSERT_TRUE(r0);
  ASSERT_TRUE(r0->frame);
  EXPECT_FALSE(r0->action);
  EXPECT_EQ(f.session->status().state, RunState::Ready);
}

TEST(Session, CommandsFromTwoThreadsAreAppliedInOrder) {
  auto f = make_session();
  // Each thread submits its own recognisable pattern; each must appear in its order.
  const std::vector<Action> a_actions(6, Action::RotateLeft);
  const std::vector<Action> b_actions(6, Action::LookDown);
  std::vector<std::future<CommandResult>> fa, fb;
  std::thread ta([&] {
    for (Action x : a_actions) fa.push_back(f.session->submit(Command::act(x)));
  });
  std::thread tb([&] {
    for (int i = 0; i < 6; ++i)
      fb.push_back(f.session->submit(Command::act(i % 2 ? Action::LookUp : Action::LookDown)));
  });
  ta.join();
  tb.join();
  std::vector<int> steps_a, steps_b;
  for (auto& fut : fa) {
    CommandResult r = fut.get();
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.steps.size(), 1u);
    steps_a.push_back(r.steps[0]);
  }
  for (auto& fut : fb) {
    CommandResult r = fut.get();
    ASSERT_TRUE(r.ok()) << r.message;
    steps_b.push_back(r.steps[0]);
  }
  EXPECT_TRUE(std::is_sorted(steps_a.begin(), steps_a.end()));
  EXPECT_TRUE(std::is_sorted(steps_b.begin(), steps_b.end()));
  EXPECT_EQ(f.session->record_count(), 13);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(f.session->record(steps_a[size_t(i)])->action, Action::RotateLeft);
    EXPECT_EQ(f.session->record(steps_b[size_t(i)])->action,
              i % 2 ? Action::LookUp : Action::LookDown);
  }
  // the poses follow the actions: six left turns from yaw 0
  EXPECT_EQ(f.session->status().pose.yaw_deg, 180);
}

TEST(Session, ScrubbingReturnsTheRecordedStepWithoutCallingTheReasoner) {
  auto f = make_session();
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(f.session->execute(Command::agent_step()).ok());
  const int calls = f.reasoner->calls;
  EXPECT_GT(calls, 0);
  const CommandResult r = f.session->execute(Command::scrub(2));
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.record);
  EXPECT_EQ(r.record->step, 2);
  EXPECT_EQ(r.record->action, f.session->record(2)->action);
  EXPECT_EQ(f.reasoner->calls, calls);
  const CommandResult bad = f.session->execute(Command::scrub(99));
  EXPECT_EQ(bad.kind, CommandResult::Kind::Invalid);
  EXPECT_NE(bad.message.find("no step 99"), std::string::npos);
}

TEST(Session, RunsToDoneThenRefusesMoreSteps) {
  auto f = make_session();
  const CommandResult r = f.session->execute(Command::run());
  ASSERT_TRUE(r.ok()) << r.message;
  const SessionStatus s = f.session->status();
  EXPECT_EQ(s.state, RunState::Finished);
  EXPECT_TRUE(s.called_done);
  const CommandResult more = f.session->execute(Command::agent_step());
  EXPECT_EQ(more.kind, CommandResult::Kind::Finished);
  const CommandResult manual = f.session->execute(Command::act(Action::MoveAhead));
  EXPECT_EQ(manual.kind, CommandResult::Kind::Finished);
  // reset starts over at observation 0
  ASSERT_TRUE(f.session->execute(Command::reset()).ok());
  EXPECT_EQ(f.session->record_count(), 1);
  EXPECT_EQ(f.session->status().state, RunState::Ready);
}

TEST(Session, PauseStopsARunBetweenSteps) {
  auto f = make_session(1000, /*with_mug=*/false);
  // Nothing to find: the run would go on for 400 steps unless paused.
  auto running = f.session->submit(Command::run(400));
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  auto paused = f.session->submit(Command::pause());
  const CommandResult r = running.get();
  ASSERT_TRUE(paused.get().ok());
  const SessionStatus s = f.session->status();
  EXPECT_EQ(s.state, RunState::Paused);
  EXPECT_GT(int(r.steps.size()), 0);
  EXPECT_LT(int(r.steps.size()), 400);
  // it can go on afterwards
  EXPECT_TRUE(f.session->execute(Command::agent_step()).ok());
}

}  // namespace
}  // namespace cogddn::core
