// The whole loop in the simulator: a generated or hand-built house, the renderer, the
// builtin reasoner, the metrics.
#include <gtest/gtest.h>

#include "core/loop/episode_runner.h"
#include "sim/env/run_factory.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

std::shared_ptr<RunFactory> factory() {
  static std::shared_ptr<RunFactory> f = [] {
    RunFactorySpec spec;
    spec.mesh_models = false;  // primitives: fast start-up, same geometry sizes
    auto r = RunFactory::create(spec);
    EXPECT_TRUE(r.ok());
    return *r;
  }();
  return f;
}

// Two rooms joined by a door; the fridge stands in the far one, out of sight from the start.
House fridge_next_door() {
  House h = test::two_rooms_with_door();
  h.objects.push_back(
      test::make_object("Fridge|2|0", "Fridge", {7.55, 0.92, 2.0}, {0.8, 1.84, 0.72}, 270));
  return h;
}

TEST(Episode, TheAgentFindsTheTargetInTheNextRoom) {
  const World world = make_world(fridge_next_door(), factory()->assets());
  RunRequest req;
  req.demand = "I want to keep my food cold";
  req.goals = {"Fridge"};
  req.start = core::Pose{{1.0, 2.0}, 180, 0};  // facing away from the door
  req.agent.perception.mode = core::PerceptionSpec::Mode::Oracle;
  auto prepared = factory()->prepare_in(world, req, sim::KbBinding::none());
  ASSERT_TRUE(prepared.ok()) << prepared.error().message();
  const core::EpisodeOutcome out = core::run_episode(*prepared->parts.env, *prepared->parts.agent,
                                                     *world.oracle, prepared->parts.spec, 1);
  std::string trace;
  for (const auto& r : out.records)
    trace += std::to_string(r.step) + " " + core::step_process_name(r.process) + " " +
             (r.action ? std::string(core::action_name(*r.action)) : "-") + " " +
             core::to_string(r.pose) + "\n";
  EXPECT_TRUE(out.score.navigation_success) << core::failure_reason_name(out.failure) << "\n"
                                            << trace;
  EXPECT_TRUE(out.score.selection_success) << trace;
  EXPECT_GT(out.score.spl, 0.2);
  EXPECT_GT(out.end.shortest_length_m, 3.0);
}

TEST(Episode, AGeneratedHouseRunsToAScoredEnd) {
  RunRequest req;
  req.house = "gen:5";
  req.demand = "I am thirsty";
  req.max_steps = 40;
  auto prepared = factory()->prepare(req, sim::KbBinding::none());
  ASSERT_TRUE(prepared.ok()) << prepared.error().message();
  EXPECT_FALSE(prepared->parts.spec.goal_categories.empty());
  const core::EpisodeOutcome out =
      core::run_episode(*prepared->parts.env, *prepared->parts.agent, *prepared->world.oracle,
                        prepared->parts.spec, 2);
  ASSERT_FALSE(out.records.empty());
  EXPECT_LE(out.steps, 40);
  for (const auto& r : out.records) {
    ASSERT_TRUE(r.frame);
    EXPECT_EQ(r.frame->width, 300);
    EXPECT_FALSE(r.thought.decision.empty());
  }
  EXPECT_EQ(out.score.navigation_success, out.failure == core::FailureReason::None);
}

TEST(Episode, BadRequestsSayWhatIsWrong) {
  RunRequest req;
  req.house = "gen:abc";
  req.demand = "I am thirsty";
  auto r = factory()->prepare(req, sim::KbBinding::none());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("gen:abc"), std::string::npos) << r.error().message();
  req.house = "gen:1";
  req.demand = "";
  r = factory()->prepare(req, sim::KbBinding::none());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "demand: must not be empty");
  req.demand = "I am thirsty";
  req.goals = {"Spaceship"};
  r = factory()->prepare(req, sim::KbBinding::none());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message(), "goals: unknown category \"Spaceship\"");
  req.goals = {};
  req.start = core::Pose{{-50, -50}, 0, 0};
  r = factory()->prepare(req, sim::KbBinding::none());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("start: the agent cannot stand at"), std::string::npos);
}

}  // namespace
}  // namespace cogddn::sim
