#include "sim/nav/occupancy.h"

#include <gtest/gtest.h>

#include "sim/nav/reachability.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

TEST(Occupancy, RoomCentreIsFreeAndTheBodyKeepsClearOfWalls) {
  const Occupancy occ = Occupancy::build(test::one_room(4, 4));
  EXPECT_TRUE(occ.is_free({2, 2}));
  // wall at x = 0 is 8 cm thick: the centre needs 0.2 m from its blocked cells
  EXPECT_FALSE(occ.is_free({0.1, 2}));
  EXPECT_FALSE(occ.is_free({0.17, 2}));
  EXPECT_TRUE(occ.is_free({0.35, 2}));
  EXPECT_FALSE(occ.is_free({3.9, 2}));
  EXPECT_FALSE(occ.is_free({-1, 2}));
  EXPECT_FALSE(occ.is_free({2, 50}));
  EXPECT_EQ(occ.region_of({-1, 2}), -1);
  EXPECT_EQ(occ.region_count(), 1);
  // free cells keep their centre a body radius from the wall's cells: 0.2 m to 3.8 m
  EXPECT_NEAR(occ.free_area_m2(), 3.6 * 3.6, 0.2);
}

TEST(Occupancy, OutsideTheFloorIsBlockedEvenWithoutWalls) {
  House h = test::one_room(4, 4);
  h.walls.clear();
  const Occupancy occ = Occupancy::build(h);
  EXPECT_TRUE(occ.is_free({2, 2}));
  EXPECT_FALSE(occ.is_free({0.1, 2}));
  EXPECT_TRUE(occ.cell_blocked_raw(occ.cell_of({-0.05, 2})));
}

TEST(Occupancy, CellConversionRoundTrips) {
  const Occupancy occ = Occupancy::build(test::one_room(3, 2));
  const Cell c = occ.cell_of({1.23, 0.77});
  ASSERT_TRUE(occ.in_bounds(c));
  const Vec2 centre = occ.center_of(c);
  EXPECT_LE(std::abs(centre.x - 1.23), occ.cell_m() / 2 + 1e-9);
  EXPECT_LE(std::abs(centre.z - 0.77), occ.cell_m() / 2 + 1e-9);
  EXPECT_EQ(occ.cell_of(centre), c);
  EXPECT_EQ(occ.cell_at(occ.index_of(c)), c);
  EXPECT_EQ(occ.free_cells().size(), size_t(occ.width() * occ.height()));
  EXPECT_FALSE(occ.in_bounds(occ.cell_of({std::nan(""), 0})));
}

TEST(Occupancy, HugeOrEmptyHousesStillGiveABoundedRaster) {
  const Occupancy empty = Occupancy::build(House{});
  EXPECT_EQ(empty.region_count(), 0);
  EXPECT_EQ(empty.largest_region(), -1);
  EXPECT_FALSE(empty.is_free({0, 0}));
  House huge = test::one_room(5000, 3);
  const Occupancy coarse = Occupancy::build(huge);
  EXPECT_LE(coarse.width(), 4010);
  EXPECT_GT(coarse.cell_m(), 1.0);
}

TEST(Occupancy, WallWithoutDoorSplitsFreeSpace) {
  const Occupancy occ = Occupancy::build(test::two_rooms_no_door());
  EXPECT_EQ(occ.region_count(), 2);
  EXPECT_NE(occ.region_of({2, 2}), occ.region_of({6, 2}));
  EXPECT_FALSE(occ.segment_free({2, 2}, {6, 2}));
  EXPECT_FALSE(occ.line_of_sight({2, 2}, {6, 2}));
}

TEST(Occupancy, DoorJoinsTheRoomsAndIsSeenThrough) {
  const Occupancy occ = Occupancy::build(test::two_rooms_with_door());
  EXPECT_EQ(occ.region_count(), 1);
  EXPECT_EQ(occ.region_of({2, 2}), occ.region_of({6, 2}));
  EXPECT_TRUE(occ.is_free({4, 2}));
  EXPECT_TRUE(occ.segment_free({2, 2}, {6, 2}));
  EXPECT_TRUE(occ.line_of_sight({2, 2}, {6, 2}));
  // beside the door the wall still stands
  EXPECT_FALSE(occ.segment_free({2, 0.8}, {6, 0.8}));
  EXPECT_FALSE(occ.line_of_sight({2, 3.5}, {6, 3.5}));
}

TEST(Occupancy, ClosedDoorIsAWall) {
  House h = test::two_rooms_with_door();
  h.doors[0].extra = {{"openable", true}, {"openness", 0}};
  const Occupancy closed = Occupancy::build(h);
  EXPECT_EQ(closed.region_count(), 2);
  EXPECT_FALSE(closed.line_of_sight({2, 2}, {6, 2}));
  h.doors[0].extra = {{"openable", true}, {"openness", 1}};
  EXPECT_EQ(Occupancy::build(h).region_count(), 1);
  // a frame that cannot close (exterior doorways, doorframes) never blocks
  h.doors[0].extra = {{"openable", false}, {"openness", 0}};
  EXPECT_EQ(Occupancy::build(h).region_count(), 1);
}

TEST(Occupancy, APointOnAWallIsSeenFromBothSidesButNotThroughIt) {
  House h = test::two_rooms_with_door();
  h.doors[0].extra = {{"openable", true}, {"openness", 0}};
  const Occupancy occ = Occupancy::build(h);
  // the closed door's centre lies on the wall line
  EXPECT_TRUE(occ.line_of_sight({2, 2}, {4, 2}));
  EXPECT_TRUE(occ.line_of_sight({6, 2}, {4, 2}));
  // a painting hung 3 cm into room|2 is hidden from room|1
  EXPECT_TRUE(occ.line_of_sight({6, 3}, {4.03, 3.2}));
  EXPECT_FALSE(occ.line_of_sight({2, 3}, {4.03, 3.2}));
}

TEST(Occupancy, DoorCutsBothFacesOfTheSharedWall) {
  // the hole is given on room|2's face; room|1's face lies on the same line and opens too
  House h = test::two_rooms_no_door();
  h.doors.push_back(test::make_hole(h, "door|2|1", "Doorway_1", {4, 0}, {4, 4}, "room|2", "room|1",
                                    1.5, 2.5, 0, 2.1));
  const Occupancy occ = Occupancy::build(h);
  EXPECT_TRUE(occ.segment_free({2, 2}, {6, 2}));
}

TEST(Occupancy, OpenPlanWallsMarkedEmptyDoNotBlock) {
  House h = test::two_rooms_no_door();
  for (Wall& w : h.walls)
    if (w.start().x == 4 && w.end().x == 4) w.extra["empty"] = true;
  const Occupancy occ = Occupancy::build(h);
  EXPECT_EQ(occ.region_count(), 1);
  EXPECT_TRUE(occ.segment_free({2, 0.5}, {6, 3.5}));
  EXPECT_TRUE(occ.line_of_sight({2, 0.5}, {6, 3.5}));
}

TEST(Occupancy, WindowNeverLetsTheAgentThroughButLetsSightThrough) {
  House h = test::two_rooms_no_door();
  h.windows.push_back(test::make_hole(h, "window|1|2", "Window_1", {4, 4}, {4, 0}, "room|1",
                                      "room|2", 1.0, 3.0, 0.9, 1.9));
  // a hole that starts 1 m up is not a doorway either, whatever list it is in
  h.doors.push_back(test::make_hole(h, "door|1|2", "Doorway_1", {4, 4}, {4, 0}, "room|1", "room|2",
                                    1.0, 3.0, 1.0, 2.1));
  const Occupancy occ = Occupancy::build(h);
  EXPECT_EQ(occ.region_count(), 2);
  EXPECT_FALSE(occ.segment_free({2, 2}, {6, 2}));
  EXPECT_TRUE(occ.line_of_sight({2, 2}, {6, 2}));
}

TEST(Occupancy, FloorFurnitureBlocksItsRotatedFootprint) {
  House h = test::one_room(6, 6);
  // a 2 x 1 m bed turned 90 degrees: 1 m along x, 2 m along z
  h.objects.push_back(test::make_object("Bed|1", "Bed", {3, 0.3, 3}, {2, 0.6, 1}, 90));
  const Occupancy occ = Occupancy::build(h);
  EXPECT_TRUE(occ.cell_blocked_raw(occ.cell_of({3, 3.9})));
  EXPECT_FALSE(occ.cell_blocked_raw(occ.cell_of({3.7, 3})));
  EXPECT_FALSE(occ.is_free({3.6, 3}));  // 0.1 m from the side: the body does not fit
  EXPECT_TRUE(occ.is_free({3.8, 3}));
  EXPECT_FALSE(occ.is_free({3, 4.1}));
  EXPECT_TRUE(occ.is_free({3, 4.3}));
  EXPECT_FALSE(occ.segment_free({1, 3}, {5, 3}));
  // a bed is low: it does not block the view
  EXPECT_TRUE(occ.line_of_sight({1, 3}, {5, 3}));
}

TEST(Occupancy, WallMountedHighAndChildObjectsLeaveTheFloorFree) {
  House h = test::one_room(6, 6);
  h.objects.push_back(test::make_object("Painting|1", "Painting", {3, 1.5, 3}, {1, 0.8, 1}));
  h.objects.push_back(test::make_object("Shelf|1", "Shelf", {1.5, 1.9, 1.5}, {1, 0.3, 1}));
  h.objects.push_back(test::make_object("Table|1", "SideTable", {4.5, 0.3, 4.5}, {0.5, 0.6, 0.5}));
  h.objects.push_back(test::make_object("Box|1", "Box", {4.5, 0.7, 1.5}, {1, 0.2, 1}, 0, 2));
  const Occupancy occ = Occupancy::build(h);
  EXPECT_TRUE(occ.is_free({3, 3}));
  EXPECT_TRUE(occ.is_free({1.5, 1.5}));
  EXPECT_TRUE(occ.is_free({4.5, 1.5}));
  EXPECT_FALSE(occ.is_free({4.5, 4.5}));
}

TEST(Occupancy, TallFurnitureBlocksTheViewExceptOfItself) {
  House h = test::one_room(6, 6);
  h.objects.push_back(test::make_object("Fridge|1", "Fridge", {3, 0.9, 3}, {0.8, 1.8, 0.8}));
  const Occupancy occ = Occupancy::build(h);
  EXPECT_FALSE(occ.line_of_sight({1, 3}, {5, 3}));
  EXPECT_FALSE(occ.line_of_sight({1, 3}, {3, 3}));
  EXPECT_TRUE(occ.line_of_sight({1, 3}, {3, 3}, 0));
  EXPECT_TRUE(occ.line_of_sight({1, 3}, {5, 3}, 0));
  EXPECT_TRUE(occ.line_of_sight({1, 1}, {5, 1}));
  // far outside the grid only the walls count; nonsense input is never visible
  EXPECT_FALSE(occ.line_of_sight({3, 1}, {3, 1e7}));
  EXPECT_TRUE(occ.line_of_sight({-1e7, -5}, {1e7, -5}));
  EXPECT_FALSE(occ.line_of_sight({1, 1}, {std::nan(""), 1}));
}

TEST(Occupancy, SegmentFreeChecksEveryCellCrossed) {
  House h = test::one_room(6, 6);
  h.objects.push_back(test::make_object("Box|1", "Box", {3, 0.2, 3}, {0.1, 0.4, 0.1}));
  const Occupancy occ = Occupancy::build(h);
  EXPECT_FALSE(occ.is_free({3, 3}));
  EXPECT_FALSE(occ.segment_free({1, 1}, {5, 5}));
  EXPECT_FALSE(occ.segment_free({5, 3}, {1, 3}));
  EXPECT_TRUE(occ.segment_free({1, 1}, {5, 1}));
  EXPECT_TRUE(occ.segment_free({2, 2}, {2, 2}));
  EXPECT_FALSE(occ.segment_free({2, 2}, {2, 9}));
}

TEST(Occupancy, EverySharedHouseWithAnAgentStartsItOnFreeFloor) {
  COGDDN_NEEDS_SHARED_DATA();
  int checked = 0;
  for (const std::string& rel : test::shared_house_paths()) {
    const House h = test::load_shared_house(rel);
    const auto start = h.agent_start();
    if (!start) continue;
    SCOPED_TRACE(rel);
    const Occupancy occ = Occupancy::build(h);
    EXPECT_TRUE(occ.is_free(start->position)) << core::to_string(*start);
    EXPECT_EQ(occ.region_of(start->position), occ.largest_region());
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(Occupancy, EveryRoomOfTheRealFourRoomHousesReachesEveryOther) {
  COGDDN_NEEDS_SHARED_DATA();
  int checked = 0;
  for (const std::string& rel : test::shared_house_paths()) {
    const House h = test::load_shared_house(rel);
    if (h.rooms.size() != 4) continue;
    SCOPED_TRACE(rel);
    const Occupancy occ = Occupancy::build(h);
    const auto rooms = room_reachability(h, occ);
    for (const RoomReach& r : rooms) EXPECT_TRUE(r.reachable) << r.room_id;
    EXPECT_TRUE(all_rooms_connected(rooms));
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(Reachability, RoomBehindAWallIsNotReachable) {
  const House h = test::two_rooms_no_door();
  const auto rooms = room_reachability(h, Occupancy::build(h));
  ASSERT_EQ(rooms.size(), 2u);
  EXPECT_NE(rooms[0].reachable, rooms[1].reachable);
  EXPECT_FALSE(all_rooms_connected(rooms));
  EXPECT_GT(rooms[0].free_area_m2, 10);
  const House d = test::two_rooms_with_door();
  EXPECT_TRUE(all_rooms_connected(room_reachability(d, Occupancy::build(d))));
}

}  // namespace
}  // namespace cogddn::sim
