#include "sim/nav/lattice_planner.h"

#include <gtest/gtest.h>

#include "sim/nav/motion.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

using core::Action;
using core::Pose;

// Replays the plan with the motion model; every action must succeed and end at final_pose.
Pose execute(const Occupancy& occ, const core::AgentSpec& agent, Pose pose,
             const LatticePlan& plan) {
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    const MotionResult r = apply_action(occ, agent, pose, plan.actions[i]);
    EXPECT_TRUE(r.success) << "action " << i << ": " << r.message;
    pose = r.pose;
  }
  EXPECT_EQ(pose, plan.final_pose);
  return pose;
}

void expect_sees(const Occupancy& occ, const core::AgentSpec& agent, const Pose& pose,
                 const LatticeGoal& goal) {
  EXPECT_LE(core::distance(pose.position, goal.center.xz()), agent.success_distance_m);
  EXPECT_TRUE(centre_in_frame(agent, {}, pose, goal.center)) << core::to_string(pose);
  EXPECT_TRUE(occ.line_of_sight(pose.position, goal.center.xz(), goal.object_index));
}

TEST(LatticePlanner, PlanExecutedWithMotionEndsWithinReachAndFacingTheGoal) {
  const Occupancy occ = Occupancy::build(test::two_rooms_with_door());
  const core::AgentSpec agent;
  const Pose start{{1, 1}, 180, 0};
  const LatticeGoal mug{{7.2, 0.4, 3.4}};
  const LatticePlan plan = plan_on_lattice(occ, agent, start, {mug});
  ASSERT_TRUE(plan.found());
  EXPECT_EQ(plan.goal_index, 0);
  EXPECT_GT(plan.actions.size(), 20u);
  EXPECT_NE(plan.actions.back(), Action::Done);
  const Pose end = execute(occ, agent, start, plan);
  expect_sees(occ, agent, end, mug);
  EXPECT_GT(end.position.x, 4);  // through the door into the goal's room
}

TEST(LatticePlanner, WalksStraightWhenAlreadyFacingTheGoal) {
  const Occupancy occ = Occupancy::build(test::one_room(4, 5));
  const core::AgentSpec agent;
  const Pose start{{2, 0.5}, 0, 0};
  // 3 m ahead; reach is 1.5 - 0.15 m, so ceil(1.65 / 0.25) = 7 moves and nothing else
  const LatticePlan plan = plan_on_lattice(occ, agent, start, {{{2, 0.9, 3.5}}});
  ASSERT_TRUE(plan.found());
  EXPECT_EQ(plan.actions, std::vector<Action>(7, Action::MoveAhead));
}

TEST(LatticePlanner, LooksDownAtAnObjectOnTheFloorNearby) {
  const Occupancy occ = Occupancy::build(test::one_room(4, 4));
  const core::AgentSpec agent;
  const Pose start{{2, 1}, 0, -30};
  const LatticeGoal shoe{{2, 0.05, 1.6}};
  const LatticePlan plan = plan_on_lattice(occ, agent, start, {shoe});
  ASSERT_TRUE(plan.found());
  ASSERT_FALSE(plan.actions.empty());
  for (Action a : plan.actions) EXPECT_EQ(a, Action::LookDown);
  EXPECT_GE(plan.final_pose.horizon_deg, 30);
  expect_sees(occ, agent, execute(occ, agent, start, plan), shoe);
}

TEST(LatticePlanner, NoPlanWhenTheGoalIsBehindAWall) {
  const Occupancy occ = Occupancy::build(test::two_rooms_no_door());
  const core::AgentSpec agent;
  const Pose start{{1, 2}, 90, 0};
  const LatticePlan plan = plan_on_lattice(occ, agent, start, {{{6.5, 0.9, 2}}});
  EXPECT_FALSE(plan.found());
  EXPECT_TRUE(plan.actions.empty());
  EXPECT_EQ(plan.final_pose, start);
  // within 1.5 m straight through the wall, but never in sight from this side
  EXPECT_FALSE(plan_on_lattice(occ, agent, start, {{{4.3, 0.9, 2}}}).found());
}

TEST(LatticePlanner, ATallGoalHidesOthersButNotItself) {
  House h = test::one_room(6, 6);
  h.objects.push_back(test::make_object("Fridge|1", "Fridge", {3, 0.9, 3}, {0.8, 1.8, 0.8}));
  const Occupancy occ = Occupancy::build(h);
  const core::AgentSpec agent;
  const Pose start{{3, 1}, 0, 0};
  const LatticeGoal fridge{{3, 0.9, 3}, 0};
  const LatticePlan plan = plan_on_lattice(occ, agent, start, {fridge});
  ASSERT_TRUE(plan.found());
  expect_sees(occ, agent, execute(occ, agent, start, plan), fridge);
  // a mug behind the fridge must be approached from its own side
  const LatticeGoal mug{{3, 0.5, 3.9}};
  const LatticePlan round = plan_on_lattice(occ, agent, start, {mug});
  ASSERT_TRUE(round.found());
  const Pose end = execute(occ, agent, start, round);
  expect_sees(occ, agent, end, mug);
  EXPECT_TRUE(occ.line_of_sight(end.position, mug.center.xz()));
}

TEST(LatticePlanner, PlansInARealHouseReplayExactly) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_6.json");
  const Occupancy occ = Occupancy::build(h);
  const core::AgentSpec agent;
  const Pose start = *h.agent_start();
  int planned = 0;
  for (const char* category : {"Fridge", "Bed", "Toilet", "Sofa", "Television"}) {
    std::vector<LatticeGoal> goals;
    for (size_t i = 0; i < h.objects.size(); ++i)
      if (h.objects[i].category == category)
        goals.push_back({h.objects[i].position, h.objects[i].parent < 0 ? int(i) : -1});
    if (goals.empty()) continue;
    SCOPED_TRACE(category);
    const LatticePlan plan = plan_on_lattice(occ, agent, start, goals);
    ASSERT_TRUE(plan.found());
    ASSERT_GE(plan.goal_index, 0);
    expect_sees(occ, agent, execute(occ, agent, start, plan), goals[size_t(plan.goal_index)]);
    ++planned;
  }
  EXPECT_GE(planned, 3);
}

}  // namespace
}  // namespace cogddn::sim
