#include "sim/nav/house_oracle.h"

#include <gtest/gtest.h>

#include "sim/house/instance_ids.h"
#include "sim/nav/astar.h"
#include "sim/nav/motion.h"
#include "sim/nav/wall_geometry.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

using core::Action;
using core::Pose;

House furnished_two_rooms(bool with_door) {
  House h = with_door ? test::two_rooms_with_door() : test::two_rooms_no_door();
  h.objects.push_back(test::make_object("Table|2|0", "DiningTable", {6.5, 0.4, 2}, {1, 0.8, 1}));
  h.objects.push_back(test::make_object("Mug|2|1", "Mug", {6.5, 0.85, 2}, {0.1, 0.1, 0.1}, 0, 0));
  h.objects.push_back(test::make_object("Cup|1|2", "Cup", {1, 0.5, 3.5}, {0.1, 0.1, 0.1}));
  h.windows.push_back(test::make_hole(h, "window|1|0", "Window_Slider_1", {0, 0}, {0, 4}, "room|1",
                                      "room|1", 1, 3, 0.9, 1.9));
  return h;
}

// Replays the actions; each must succeed.
Pose execute(const HouseOracle& oracle, Pose pose, const std::vector<Action>& actions) {
  for (Action a : actions) {
    const MotionResult r = apply_action(oracle.occupancy(), oracle.agent(), pose, a);
    EXPECT_TRUE(r.success) << r.message;
    pose = r.pose;
  }
  return pose;
}

TEST(HouseOracle, ObjectsOfMatchesCategoriesExactlyWithInstanceIds) {
  const House h = furnished_two_rooms(true);
  const HouseOracle oracle(h, Occupancy::build(h));
  const auto mugs = oracle.objects_of({"Mug"});
  ASSERT_EQ(mugs.size(), 1u);
  EXPECT_EQ(mugs[0].object_id, "Mug|2|1");
  EXPECT_EQ(mugs[0].instance_id, object_instance_id(1));
  EXPECT_EQ(mugs[0].center, (Vec3{6.5, 0.85, 2}));
  EXPECT_EQ(oracle.objects_of({"Mug", "Cup"}).size(), 2u);
  EXPECT_TRUE(oracle.objects_of({"mug"}).empty());
  EXPECT_TRUE(oracle.objects_of({}).empty());
}

TEST(HouseOracle, DoorsAndWindowsAreGoalsAtTheirHoleCentres) {
  const House h = furnished_two_rooms(true);
  const HouseOracle oracle(h, Occupancy::build(h));
  const auto doors = oracle.objects_of({"Doorway"});
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_EQ(doors[0].object_id, "door|1|2");
  EXPECT_EQ(doors[0].instance_id, door_instance_id(0));
  // hole [1.5, 2.5] along room|1's wall from (4, 4) towards (4, 0), 0 to 2.1 m high
  EXPECT_NEAR(doors[0].center.x, 4, 1e-12);
  EXPECT_NEAR(doors[0].center.z, 2, 1e-12);
  EXPECT_NEAR(doors[0].center.y, 1.05, 1e-12);
  const auto windows = oracle.objects_of({"Window"});
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_EQ(windows[0].instance_id, window_instance_id(0));
  EXPECT_NEAR(windows[0].center.z, 2, 1e-12);
  EXPECT_NEAR(windows[0].center.x, 0, 1e-12);
}

TEST(HouseOracle, RealHouseDoorsResolveToTheirAssetCategories) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_2.json");
  const AssetResolver assets(core::CategoryTable::builtin(), test::procthor_asset_db());
  const HouseOracle oracle(h, Occupancy::build(h), {}, assets);
  const auto holes = oracle.objects_of({"Doorway", "Doorframe", "Window"});
  ASSERT_EQ(holes.size(), h.doors.size() + h.windows.size());
  for (size_t j = 0; j < h.doors.size(); ++j) {
    EXPECT_EQ(holes[j].object_id, h.doors[j].id);
    EXPECT_EQ(holes[j].category, assets.resolve(h.doors[j].asset_id)->category);
    // the centre lies on wall0's line
    const auto line = wall_line(*h.find_wall(h.doors[j].wall0));
    ASSERT_TRUE(line);
    EXPECT_NEAR(line->dir.cross(holes[j].center.xz() - line->start), 0, 1e-9);
  }
  EXPECT_EQ(oracle.objects_of({"Doorframe"}).size(), 1u);
}

TEST(HouseOracle, GeodesicIsNulloptForAnUnreachableGoal) {
  const House closed = furnished_two_rooms(false);
  const HouseOracle walled(closed, Occupancy::build(closed));
  EXPECT_FALSE(walled.geodesic_to_goal({1, 2}, {"Mug"}, 1.5).has_value());
  EXPECT_FALSE(walled.geodesic_to_goal({1, 2}, {"Sofa"}, 1.5).has_value());
  const auto near = walled.geodesic_to_goal({2, 2}, {"Cup"}, 1.5);
  ASSERT_TRUE(near.has_value());
  const House open = furnished_two_rooms(true);
  const HouseOracle oracle(open, Occupancy::build(open));
  const auto far = oracle.geodesic_to_goal({1, 2}, {"Mug"}, 1.5);
  ASSERT_TRUE(far.has_value());
  EXPECT_NEAR(*far, shortest_path_to_any(oracle.occupancy(), {1, 2}, {{6.5, 2}}, 1.5).length_m,
              1e-12);
  EXPECT_NEAR(*far, 6.5 - 1.5 - 1, 0.05);  // straight through the door to the disc
}

TEST(HouseOracle, ExpertPlanEndsFramingTheGoal) {
  const House h = furnished_two_rooms(true);
  const HouseOracle oracle(h, Occupancy::build(h));
  const Pose start{{1, 1}, 270, 0};
  const auto actions = oracle.expert_plan(start, {"Mug"});
  ASSERT_FALSE(actions.empty());
  const Pose end = execute(oracle, start, actions);
  EXPECT_LE(core::distance(end.position, {6.5, 2}), oracle.agent().success_distance_m);
  EXPECT_TRUE(centre_in_frame(oracle.agent(), {}, end, {6.5, 0.85, 2}));
  EXPECT_TRUE(oracle.occupancy().line_of_sight(end.position, {6.5, 2}, 0));
}

TEST(HouseOracle, ExpertPlanIsEmptyWhenNothingIsReachable) {
  const House h = furnished_two_rooms(false);
  const HouseOracle oracle(h, Occupancy::build(h));
  EXPECT_TRUE(oracle.expert_plan({{1, 1}, 0, 0}, {"Mug"}).empty());
  EXPECT_FALSE(oracle.expert_lattice_plan({{1, 1}, 0, 0}, {"Mug"}).found());
  // the plan says "already there" apart from "unreachable"
  const LatticePlan here = oracle.expert_lattice_plan({{1, 2.6}, 0, 0}, {"Cup"});
  EXPECT_TRUE(here.found());
}

TEST(HouseOracle, RealHouseExpertWalksNoLessThanTheGeodesic) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_2.json");
  const AssetResolver assets(core::CategoryTable::builtin(), test::procthor_asset_db());
  const HouseOracle oracle(h, Occupancy::build(h), {}, assets);
  const Pose start = *h.agent_start();
  int checked = 0;
  for (const char* category : {"Fridge", "Bed", "Toilet", "Doorway", "Window"}) {
    SCOPED_TRACE(category);
    const auto geodesic = oracle.geodesic_to_goal(start.position, {category}, 1.5);
    const LatticePlan plan = oracle.expert_lattice_plan(start, {category});
    ASSERT_EQ(geodesic.has_value(), plan.found());
    if (!plan.found()) continue;
    const Pose end = execute(oracle, start, plan.actions);
    EXPECT_EQ(end, plan.final_pose);
    const long moves = std::count(plan.actions.begin(), plan.actions.end(), Action::MoveAhead);
    EXPECT_GE(moves * oracle.agent().move_step_m, *geodesic - 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace cogddn::sim
