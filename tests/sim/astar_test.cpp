#include "sim/nav/astar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

// Every leg of the path is a straight slide the agent can make, and the ends are right.
void expect_valid(const Occupancy& occ, const ShortestPath& p, Vec2 from) {
  ASSERT_TRUE(p.found());
  ASSERT_FALSE(p.points.empty());
  EXPECT_EQ(p.points.front(), from);
  double len = 0;
  for (size_t i = 1; i < p.points.size(); ++i) {
    EXPECT_TRUE(occ.segment_free(p.points[i - 1], p.points[i])) << "leg " << i;
    len += core::distance(p.points[i - 1], p.points[i]);
  }
  EXPECT_NEAR(len, p.length_m, 1e-9);
}

// An L-shaped room: the square [0,6]^2 without its [2,6] x [2,6] quarter.
House l_shaped_room() {
  House h;
  Room r;
  r.id = "room|1";
  r.room_type = "LivingRoom";
  const std::vector<Vec2> c = {{0, 0}, {0, 6}, {2, 6}, {2, 2}, {6, 2}, {6, 0}};
  for (Vec2 p : c) r.floor_polygon.push_back({p.x, 0, p.z});
  h.rooms.push_back(r);
  for (size_t i = 0; i < c.size(); ++i)
    h.walls.push_back(test::make_wall("room|1", c[i], c[(i + 1) % c.size()]));
  return h;
}

// Length of the shortest path from a to b that bends round a disc of radius rho at corner.
double around_disc(Vec2 a, Vec2 b, Vec2 corner, double rho) {
  const double da = core::distance(a, corner), db = core::distance(b, corner);
  const double between = std::acos((a - corner).dot(b - corner) / (da * db));
  const double arc = core::kPi - between + std::asin(rho / da) + std::asin(rho / db);
  return std::sqrt(da * da - rho * rho) + std::sqrt(db * db - rho * rho) + rho * arc;
}

TEST(AStar, AnyAngleLengthInAnEmptyRoomIsTheStraightLine) {
  const Occupancy occ = Occupancy::build(test::one_room(6, 5));
  for (auto [from, to] : {std::pair<Vec2, Vec2>{{0.5, 0.5}, {5.3, 4.1}},
                          {{1.0, 4.2}, {5.1, 0.7}},
                          {{0.6, 2.5}, {5.4, 2.6}}}) {
    const ShortestPath p = shortest_path(occ, from, to);
    expect_valid(occ, p, from);
    EXPECT_EQ(p.points.back(), to);
    const double straight = core::distance(from, to);
    EXPECT_LE(std::abs(p.length_m - straight), 0.01 * straight);
  }
}

TEST(AStar, LShapedPathLengthIsCloseToAnalytic) {
  const Occupancy occ = Occupancy::build(l_shaped_room());
  const Vec2 from{1, 5}, to{5, 1};
  const ShortestPath p = shortest_path(occ, from, to);
  expect_valid(occ, p, from);
  // bends round the inner corner, kept a body radius plus half a wall from it
  const double analytic = around_disc(from, to, {2, 2}, 0.2 + 0.04);
  EXPECT_NEAR(p.length_m, analytic, 0.02 * analytic);
  EXPECT_GT(p.length_m, core::distance(from, {2, 2}) + core::distance({2, 2}, to));
  EXPECT_GE(p.points.size(), 3u);
}

TEST(AStar, FindsAPathThroughADoor) {
  const House h = test::two_rooms_with_door();
  const Occupancy occ = Occupancy::build(h);
  const Vec2 from{1, 0.8}, to{7, 0.8};
  const ShortestPath p = shortest_path(occ, from, to);
  expect_valid(occ, p, from);
  // through the 1 m door at z in [1.5, 2.5]: at least the bend at its lower free edge
  const double lower_bound = 2 * std::hypot(3.0, 0.7 + 0.2);
  EXPECT_GT(p.length_m, lower_bound - 0.05);
  EXPECT_LT(p.length_m, lower_bound + 0.25);
  bool crossed_in_door = false;
  for (size_t i = 1; i < p.points.size(); ++i) {
    const Vec2 a = p.points[i - 1], b = p.points[i];
    if ((a.x - 4) * (b.x - 4) <= 0 && a.x != b.x) {
      const double z = a.z + (4 - a.x) * (b.z - a.z) / (b.x - a.x);
      crossed_in_door = z > 1.5 && z < 2.5;
    }
  }
  EXPECT_TRUE(crossed_in_door);
}

TEST(AStar, FindsNoPathThroughAClosedDoor) {
  const Occupancy wall = Occupancy::build(test::two_rooms_no_door());
  EXPECT_FALSE(shortest_path(wall, {1, 2}, {7, 2}).found());
  EXPECT_TRUE(shortest_path(wall, {1, 2}, {3, 3}).found());
  House h = test::two_rooms_with_door();
  h.doors[0].extra = {{"openable", true}, {"openness", 0}};
  const Occupancy shut = Occupancy::build(h);
  const ShortestPath p = shortest_path(shut, {1, 2}, {7, 2});
  EXPECT_FALSE(p.found());
  EXPECT_TRUE(p.points.empty());
  EXPECT_LT(p.length_m, 0);
}

TEST(AStar, NoPathFromOrToABlockedPoint) {
  const Occupancy occ = Occupancy::build(test::one_room(4, 4));
  EXPECT_FALSE(shortest_path(occ, {0.05, 2}, {2, 2}).found());
  EXPECT_FALSE(shortest_path(occ, {2, 2}, {9, 9}).found());
  EXPECT_FALSE(shortest_path(occ, {2, 2}, {std::nan(""), 1}).found());
}

TEST(AStar, PathWithinOneCellIsTheStraightStep) {
  const Occupancy occ = Occupancy::build(test::one_room(4, 4));
  const ShortestPath p = shortest_path(occ, {2.01, 2.01}, {2.02, 2.03});
  ASSERT_TRUE(p.found());
  EXPECT_NEAR(p.length_m, std::hypot(0.01, 0.02), 1e-12);
}

TEST(AStar, MultiGoalReachesTheNearestDiscOfAnyGoal) {
  const House h = test::two_rooms_with_door();
  const Occupancy occ = Occupancy::build(h);
  const Vec2 from{1, 2};
  // one goal in the far room, one close by in the same room
  const std::vector<Vec2> goals = {{7.5, 2}, {1.5, 3.5}};
  const ShortestPath p = shortest_path_to_any(occ, from, goals, 1.0);
  expect_valid(occ, p, from);
  EXPECT_LE(core::distance(p.points.back(), goals[1]), 1.0 + 1e-9);
  const double direct_to_disc = core::distance(from, goals[1]) - 1.0;
  EXPECT_NEAR(p.length_m, direct_to_disc, occ.cell_m());
  // already within reach: nothing to walk
  const ShortestPath here = shortest_path_to_any(occ, {1.4, 3}, goals, 1.0);
  ASSERT_TRUE(here.found());
  EXPECT_EQ(here.length_m, 0);
}

TEST(AStar, MultiGoalThroughTheDoorAndNotThroughTheWall) {
  const Occupancy open = Occupancy::build(test::two_rooms_with_door());
  const ShortestPath p = shortest_path_to_any(open, {1, 0.8}, {{7.5, 0.8}}, 1.5);
  ASSERT_TRUE(p.found());
  EXPECT_GT(p.length_m, 4.5);
  const Occupancy wall = Occupancy::build(test::two_rooms_no_door());
  EXPECT_FALSE(shortest_path_to_any(wall, {1, 0.8}, {{7.5, 0.8}}, 1.5).found());
  // the disc is a straight-line x-z reach: it counts from across a wall only where it
  // covers free floor on this side
  EXPECT_FALSE(shortest_path_to_any(wall, {1, 0.8}, {{4.5, 0.8}}, 0.6).found());
  const ShortestPath across = shortest_path_to_any(wall, {1, 0.8}, {{4.5, 0.8}}, 1.0);
  ASSERT_TRUE(across.found());
  EXPECT_NEAR(across.length_m, 3.5 - 1, 0.05);
}

TEST(AStar, GoalCellsAreFreeAndWithinTheRadius) {
  const Occupancy occ = Occupancy::build(test::one_room(4, 4));
  const std::vector<int> cells = goal_cells(occ, {{0.1, 0.1}}, 0.5);
  ASSERT_FALSE(cells.empty());
  for (int i : cells) {
    const Cell c = occ.cell_at(i);
    EXPECT_TRUE(occ.cell_free(c));
    EXPECT_LE(core::distance(occ.center_of(c), {0.1, 0.1}), 0.5);
  }
  EXPECT_TRUE(goal_cells(occ, {{0.1, 0.1}}, 0.1).empty());
}

TEST(AStar, PathsInARealHouseAreValidAndNoShorterThanStraight) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_2.json");
  const Occupancy occ = Occupancy::build(h);
  const Vec2 from = h.agent_start()->position;
  int found = 0;
  for (const Room& r : h.rooms) {
    const std::vector<int> near = goal_cells(occ, {r.centroid()}, 1.5);
    const auto in_main = std::find_if(near.begin(), near.end(), [&](int i) {
      return occ.region_cells()[size_t(i)] == occ.region_of(from);
    });
    ASSERT_NE(in_main, near.end()) << r.id;
    const Vec2 to = occ.center_of(occ.cell_at(*in_main));
    const ShortestPath p = shortest_path(occ, from, to);
    expect_valid(occ, p, from);
    EXPECT_GE(p.length_m, core::distance(from, to) - 1e-9);
    ++found;
  }
  EXPECT_EQ(found, int(h.rooms.size()));
}

}  // namespace
}  // namespace cogddn::sim
