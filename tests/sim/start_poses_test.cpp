#include "sim/nav/start_poses.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

bool contains(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(StartPoses, SamplingIsDeterministicForASeed) {
  const Occupancy occ = Occupancy::build(test::two_rooms_with_door());
  const auto a = sample_start_poses(occ, 42, 20);
  const auto b = sample_start_poses(occ, 42, 20);
  const auto c = sample_start_poses(occ, 43, 20);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(*a, *b);
  EXPECT_NE(*a, *c);
  // a longer draw starts with the shorter one
  const auto longer = sample_start_poses(occ, 42, 30);
  ASSERT_TRUE(longer.ok());
  EXPECT_TRUE(std::equal(a->begin(), a->end(), longer->begin()));
}

TEST(StartPoses, PosesAreFreeInTheMainRegionWithYawAndHorizonFromTheSets) {
  // the larger room is reachable, the small closet behind a wall is not
  House h;
  test::add_room(h, "room|1", "LivingRoom", 0, 0, 5, 4);
  test::add_room(h, "room|2", "Bathroom", 5, 0, 6.5, 4);
  const Occupancy occ = Occupancy::build(h);
  ASSERT_EQ(occ.region_count(), 2);
  const StartPoseSpec spec;
  const auto poses = sample_start_poses(occ, 7, 200, spec);
  ASSERT_TRUE(poses.ok());
  ASSERT_EQ(poses->size(), 200u);
  std::set<int> yaws, horizons;
  for (const core::Pose& p : *poses) {
    EXPECT_TRUE(occ.is_free(p.position));
    EXPECT_EQ(occ.region_of(p.position), occ.largest_region());
    EXPECT_LT(p.position.x, 5);
    EXPECT_TRUE(contains(spec.yaws_deg, p.yaw_deg));
    EXPECT_TRUE(contains(spec.horizons_deg, p.horizon_deg));
    yaws.insert(p.yaw_deg), horizons.insert(p.horizon_deg);
  }
  EXPECT_EQ(yaws.size(), 4u);
  EXPECT_EQ(horizons.size(), 3u);
}

TEST(StartPoses, ConfigurableSetsAndClearance) {
  House h = test::one_room(5, 5);
  h.objects.push_back(
      test::make_object("Table|1", "DiningTable", {2.5, 0.4, 2.5}, {1.5, 0.8, 1.5}));
  const Occupancy occ = Occupancy::build(h);
  StartPoseSpec spec;
  spec.yaws_deg = {30};
  spec.horizons_deg = {60};
  spec.min_clearance_m = 0.4;
  const auto poses = sample_start_poses(occ, 3, 50, spec);
  ASSERT_TRUE(poses.ok());
  for (const core::Pose& p : *poses) {
    EXPECT_EQ(p.yaw_deg, 30);
    EXPECT_EQ(p.horizon_deg, 60);
    EXPECT_GT(occ.clearance_m(occ.cell_of(p.position)), 0.4);
  }
}

TEST(StartPoses, BadRequestsAreErrorsThatSayWhy) {
  const Occupancy occ = Occupancy::build(test::one_room());
  StartPoseSpec no_yaws;
  no_yaws.yaws_deg.clear();
  const auto a = sample_start_poses(occ, 1, 5, no_yaws);
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message().find("yaw set is empty"), std::string::npos);
  EXPECT_FALSE(sample_start_poses(occ, 1, -1).ok());
  const auto none = sample_start_poses(Occupancy::build(House{}), 1, 5);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("no free floor"), std::string::npos);
  EXPECT_TRUE(sample_start_poses(occ, 1, 0)->empty());
}

TEST(StartPoses, RealHousePosesAreFreeAndReachTheAgentStart) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_2.json");
  const Occupancy occ = Occupancy::build(h);
  const auto poses = sample_start_poses(occ, 11, 50);
  ASSERT_TRUE(poses.ok());
  for (const core::Pose& p : *poses) {
    EXPECT_TRUE(occ.is_free(p.position));
    EXPECT_EQ(occ.region_of(p.position), occ.region_of(h.agent_start()->position));
  }
}

}  // namespace
}  // namespace cogddn::sim
