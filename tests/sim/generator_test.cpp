// The procedural house generator: determinism, ProcTHOR validity through the project's own
// loader, size and variety targets, reachability on sim/nav's occupancy raster, placement
// rules, house references, and the realism statistics.
#include "sim/house/generator.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "core/common/rng.h"
#include "sim/house/category_stats.h"
#include "sim/house/house_ref.h"
#include "sim/house/procthor_io.h"
#include "sim/nav/occupancy.h"
#include "sim/nav/reachability.h"
#include "tests/test_paths.h"

namespace cogddn::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kSeeds = 200;

House generate(uint64_t seed, int rooms = 0) {
  auto h = generate_house({seed, rooms});
  if (!h) throw std::runtime_error(h.error().message());
  return std::move(h).value();
}

// Seeds 0..199 of the room-spec mix, generated once for the tests that sweep them.
const std::vector<House>& mix_houses() {
  static const std::vector<House> houses = [] {
    std::vector<House> out;
    for (int s = 0; s < kSeeds; ++s) out.push_back(generate(uint64_t(s)));
    return out;
  }();
  return houses;
}

const core::Category& category(const Object& o) {
  return *core::CategoryTable::builtin().find(o.category);
}

bool is_wall_item(const Object& o) {
  return category(o).placement == core::Placement::Wall;
}

// Axis-aligned bounds of a footprint (rotations are multiples of 90 degrees).
struct Box {
  double x0, z0, x1, z1;
};
Box bounds(const std::vector<Vec2>& pts) {
  Box b{1e9, 1e9, -1e9, -1e9};
  for (Vec2 p : pts)
    b = {std::min(b.x0, p.x), std::min(b.z0, p.z), std::max(b.x1, p.x), std::max(b.z1, p.z)};
  return b;
}
Box room_box(const Room& r) {
  std::vector<Vec2> pts;
  for (const Vec3& p : r.floor_polygon) pts.push_back(p.xz());
  return bounds(pts);
}
double overlap_area(const Box& a, const Box& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const double d = std::min(a.z1, b.z1) - std::max(a.z0, b.z0);
  return w > 0 && d > 0 ? w * d : 0.0;
}

size_t category_count(const House& h) {
  std::set<std::string> cats;
  for (const Object& o : h.objects) cats.insert(o.category);
  return cats.size();
}

// ---- determinism and validity -----------------------------------------------------------

TEST(Generator, SameSeedGivesTheSameBytes) {
  for (int rooms : {0, 1, 4, 8}) {
    const std::string a = house_to_text(generate(17, rooms));
    const std::string b = house_to_text(generate(17, rooms));
    EXPECT_EQ(a, b) << "rooms " << rooms;
  }
}

TEST(Generator, DifferentSeedsGiveDifferentHouses) {
  std::set<std::string> texts;
  for (uint64_t s = 0; s < 20; ++s) texts.insert(house_to_text(generate(s, 4)));
  EXPECT_EQ(texts.size(), 20u);
}

// Pins the bytes of version 1, so a change that alters houses cannot go unnoticed: if it
// fails on purpose, bump kGeneratorVersion and update the digests; if it fails on another
// machine or compiler, determinism broke.
// Version 1's houses (":nohidden" now) are pinned in tests/golden/generator_v1_sha256.txt
// (hidden_objects_test.cpp); these are version 2's.
TEST(Generator, VersionTwoOutputIsPinned) {
  EXPECT_EQ(kGeneratorVersion, 2);
  std::string digests;
  for (uint64_t s : {0, 1, 2}) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx ",
                  (unsigned long long)core::hash_string(house_to_text(generate(s))));
    digests += buf;
  }
  EXPECT_EQ(digests, "16b304d6635506ff 6ee3860588bbf81a 7e55562ab0752108 ");
}

TEST(Generator, SavingTheReloadedHouseGivesTheSameBytes) {
  const AssetResolver resolver;
  for (int rooms = 0; rooms <= 8; ++rooms)
    for (uint64_t s = 0; s < 6; ++s) {
      const House h = generate(s, rooms);
      const std::string text = house_to_text(h);
      auto json = core::parse_json_text(text, h.source);
      ASSERT_TRUE(json.ok());
      auto back = parse_house(*json, h.source, resolver);
      ASSERT_TRUE(back.ok()) << back.error().message();
      EXPECT_EQ(house_to_text(*back), text) << h.source;
      ASSERT_EQ(back->objects.size(), h.objects.size());
      for (size_t i = 0; i < h.objects.size(); ++i) {
        EXPECT_EQ(back->objects[i].category, h.objects[i].category);
        EXPECT_EQ(back->objects[i].size_m, h.objects[i].size_m);
        EXPECT_EQ(back->objects[i].parent, h.objects[i].parent);
        EXPECT_EQ(back->objects[i].enclosed, h.objects[i].enclosed) << h.objects[i].id;
      }
    }
}

TEST(Generator, WritesCoordinatesWithAtMostFourDecimals) {
  const std::string text = house_to_text(generate(3, 4));
  const std::regex position(R"re("(x|y|z)": (-?[0-9]+\.[0-9]+))re");
  int checked = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), position);
       it != std::sregex_iterator(); ++it) {
    const std::string digits = (*it)[2].str();
    EXPECT_LE(digits.size() - digits.find('.') - 1, 4u) << digits;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(Generator, HonoursTheRoomCount) {
  const std::set<std::string> types = {"Kitchen", "LivingRoom", "Bedroom", "Bathroom"};
  for (int rooms = 1; rooms <= 8; ++rooms)
    for (uint64_t s = 0; s < 10; ++s) {
      const House h = generate(s, rooms);
      EXPECT_EQ(int(h.rooms.size()), rooms);
      for (const Room& r : h.rooms) EXPECT_TRUE(types.count(r.room_type)) << r.room_type;
      EXPECT_EQ(h.source, "gen:" + std::to_string(s) + ":" + std::to_string(rooms));
    }
  std::set<size_t> counts;
  for (const House& h : mix_houses()) counts.insert(h.rooms.size());
  EXPECT_EQ(*counts.begin(), 1u);
  EXPECT_EQ(*counts.rbegin(), 8u);
}

TEST(Generator, RejectsARoomCountOutsideOneToEight) {
  for (int rooms : {-1, 9}) {
    auto h = generate_house({5, rooms});
    ASSERT_FALSE(h.ok());
    EXPECT_NE(h.error().message().find("rooms must be"), std::string::npos) << h.error().message();
  }
}

TEST(Generator, MetadataHoldsSchemaSpecAndAFreeAgentStart) {
  const House h = generate(11, 4);
  EXPECT_EQ(h.metadata["schema"], "1.0.0");
  EXPECT_EQ(h.metadata["roomSpecId"], "4-room");
  EXPECT_EQ(h.metadata["generator"]["version"], kGeneratorVersion);
  ASSERT_TRUE(h.agent_start().has_value());
  const core::Pose start = *h.agent_start();
  EXPECT_EQ(start.yaw_deg % 90, 0);
  EXPECT_DOUBLE_EQ(std::fmod(start.position.x, 0.25), 0.0);
  EXPECT_DOUBLE_EQ(std::fmod(start.position.z, 0.25), 0.0);
  EXPECT_TRUE(h.procedural_parameters.contains("ceilingMaterial"));
  EXPECT_EQ(h.procedural_parameters["lights"].size(), h.rooms.size() + 1);
}

TEST(Generator, RoomsDifferInFloorOrWallColour) {
  for (uint64_t s = 0; s < 20; ++s) {
    const House h = generate(s, 4);
    std::set<std::string> looks;
    for (const Room& r : h.rooms) {
      std::string wall;
      for (const Wall& w : h.walls)
        if (w.room_id == r.id) wall = w.extra["material"].dump();
      looks.insert(r.extra["floorMaterial"].dump() + wall);
    }
    EXPECT_EQ(looks.size(), h.rooms.size()) << h.source;
  }
}

// The builtin table without the named categories (and the receptacle rules naming them).
core::CategoryTable table_without(const std::set<std::string>& names) {
  auto json = core::read_json_file(test::asset("categories.json"));
  if (!json) throw std::runtime_error(json.error().message());
  Json& cats = (*json)["categories"];
  for (size_t i = cats.size(); i-- > 0;)
    if (names.count(cats[i]["name"].get<std::string>())) cats.erase(i);
  for (Json& c : cats)
    for (const std::string& n : names)
      if (c.contains("receptacles")) c["receptacles"].erase(n);
  auto table = core::CategoryTable::parse(json->dump(), "trimmed table");
  if (!table) throw std::runtime_error(table.error().message());
  return std::move(table).value();
}

TEST(Generator, FurnishesFromTheCategoryTableItIsGiven) {
  const core::CategoryTable no_beds = table_without({"Bed", "Pillow"});
  for (uint64_t s = 0; s < 10; ++s) {
    auto h = generate_house({s, 4}, no_beds);
    ASSERT_TRUE(h.ok()) << h.error().message();
    for (const Object& o : h->objects) {
      EXPECT_NE(o.category, "Bed");
      EXPECT_NE(o.category, "Pillow");
    }
  }
  auto doorless = generate_house({3, 4}, table_without({"Doorway"}));
  ASSERT_FALSE(doorless.ok());
  EXPECT_NE(doorless.error().message().find("Doorway"), std::string::npos)
      << doorless.error().message();
}

// ---- structure --------------------------------------------------------------------------

TEST(Generator, WallsCoverEveryRoomSideOnceAndExteriorSidesTwice) {
  const std::regex id(R"(wall\|(\d+|exterior)\|\d+\.\d\d\|\d+\.\d\d\|\d+\.\d\d\|\d+\.\d\d)");
  for (const House& h : mix_houses()) {
    std::set<std::string> ids;
    std::map<std::string, double> room_wall_length;
    for (const Wall& w : h.walls) {
      EXPECT_TRUE(std::regex_match(w.id, id)) << w.id;
      EXPECT_TRUE(ids.insert(w.id).second) << "duplicate " << w.id;
      EXPECT_TRUE(w.is_exterior() || h.find_room(w.room_id)) << w.id;
      room_wall_length[w.room_id] += w.length_m();
    }
    double exterior = 0, perimeter = 0;
    for (const Room& r : h.rooms) {
      double p = 0;
      for (size_t i = 0; i < r.floor_polygon.size(); ++i)
        p += core::distance(r.floor_polygon[i].xz(),
                            r.floor_polygon[(i + 1) % r.floor_polygon.size()].xz());
      EXPECT_NEAR(room_wall_length[r.id], p, 1e-6) << h.source << " " << r.id;
      perimeter += p;
    }
    // An exterior face mirrors a room face: the same stretch with the room's id replaced.
    for (const Wall& w : h.walls) {
      if (!w.is_exterior()) continue;
      exterior += w.length_m();
      bool mirrored = false;
      for (const Wall& v : h.walls)
        mirrored |= !v.is_exterior() && v.start() == w.end() && v.end() == w.start();
      EXPECT_TRUE(mirrored) << w.id;
    }
    // Shared walls are inner walls: only a one-room house is all exterior.
    EXPECT_GT(exterior, 0);
    if (h.rooms.size() > 1)
      EXPECT_LT(exterior, perimeter) << h.source;
    else
      EXPECT_DOUBLE_EQ(exterior, perimeter) << h.source;
  }
}

TEST(Generator, DoorsAndWindowsSitInsideTheirWalls) {
  for (const House& h : mix_houses()) {
    int front_doors = 0;
    for (const auto* list : {&h.doors, &h.windows})
      for (const WallHole& d : *list) {
        const Wall* w0 = h.find_wall(d.wall0);
        const Wall* w1 = h.find_wall(d.wall1);
        ASSERT_TRUE(w0 && w1) << d.id;
        EXPECT_EQ(w0->room_id, d.room0) << d.id;
        EXPECT_GE(d.hole_min.x, 0) << d.id;
        EXPECT_LE(d.hole_max.x, w0->length_m() + 1e-9) << d.id;
        EXPECT_LE(d.hole_max.y, w0->height_m()) << d.id;
        // both faces lie on the same line, in opposite directions
        EXPECT_EQ(w0->start(), w1->end()) << d.id;
        EXPECT_EQ(w0->end(), w1->start()) << d.id;
        const bool outside = w1->is_exterior();
        EXPECT_EQ(outside, d.room0 == d.room1) << d.id;
        if (list == &h.windows) {
          EXPECT_TRUE(outside) << d.id;
          EXPECT_EQ(d.asset_id.rfind("Window_cg", 0), 0u) << d.asset_id;
          EXPECT_GT(d.hole_min.y, 0.4) << d.id;
        } else {
          EXPECT_DOUBLE_EQ(d.hole_min.y, 0.0) << d.id;
          EXPECT_GT(d.hole_max.x - d.hole_min.x, 0.9) << d.id;
          EXPECT_NEAR(d.hole_max.y, 2.1, 0.05) << d.id;
          EXPECT_TRUE(d.asset_id.rfind("Doorway_cg", 0) == 0 ||
                      d.asset_id.rfind("Doorframe_cg", 0) == 0)
              << d.asset_id;
          front_doors += outside;
        }
      }
    EXPECT_LE(front_doors, 1) << h.source;
  }
}

// ---- size and variety -------------------------------------------------------------------

TEST(Generator, FourRoomHousesMeetTheSizeTargets) {
  for (uint64_t s = 0; s < 100; ++s) {
    const House h = generate(s, 4);
    EXPECT_GE(h.floor_area_m2(), 60.0) << h.source;
    EXPECT_LE(h.floor_area_m2(), 160.0) << h.source;
    EXPECT_GE(h.objects.size(), 40u) << h.source;
    EXPECT_LE(h.objects.size(), 120u) << h.source;
    EXPECT_GE(category_count(h), 30u) << h.source;
  }
}

TEST(Generator, EveryTableCategoryOccursOverTwoHundredSeeds) {
  CategoryPresence presence;
  for (const House& h : mix_houses()) presence.add(h);
  for (const core::Category& c : core::CategoryTable::builtin().all())
    EXPECT_GT(presence.share(c.name), 0.0) << c.name << " never occurs in seeds 0.." << kSeeds - 1;
}

// ---- reachability -----------------------------------------------------------------------

TEST(Generator, EveryRoomReachesEveryOtherOverTwoHundredSeeds) {
  for (const House& h : mix_houses()) {
    const Occupancy occ = Occupancy::build(h);
    const auto reach = room_reachability(h, occ);
    EXPECT_TRUE(all_rooms_connected(reach)) << h.source;
    // Through every door: a point just before it on either side lies in the main region.
    for (const WallHole& d : h.doors) {
      if (d.room0 == d.room1) continue;  // the front door leads outside
      const Wall* w = h.find_wall(d.wall0);
      const Vec2 dir = (w->end() - w->start()) * (1.0 / w->length_m());
      const Vec2 mid = w->start() + dir * (0.5 * (d.hole_min.x + d.hole_max.x));
      const Vec2 normal{-dir.z, dir.x};
      for (double side : {-0.45, 0.45}) {
        const Vec2 p = mid + normal * side;
        EXPECT_EQ(occ.region_of(p), occ.largest_region()) << h.source << " " << d.id;
      }
    }
    const auto start = h.agent_start();
    ASSERT_TRUE(start.has_value());
    EXPECT_TRUE(occ.is_free(start->position)) << h.source;
    EXPECT_EQ(occ.region_of(start->position), occ.largest_region()) << h.source;
  }
}

// ---- placement rules --------------------------------------------------------------------

TEST(Generator, NothingStandsInAClosedReceptacle) {
  const std::set<std::string> closed = {"Fridge", "Box", "Safe", "Microwave"};
  int children = 0;
  for (const House& h : mix_houses())
    for (const Object& o : h.objects) {
      if (o.parent < 0) continue;
      const Object& parent = h.objects[size_t(o.parent)];
      if (o.enclosed) {  // shut inside (hidden_objects_test.cpp), never on top
        EXPECT_TRUE(closed.count(parent.category)) << o.id << " in " << parent.id;
        continue;
      }
      ++children;
      const core::Category& pc = category(parent);
      EXPECT_FALSE(closed.count(parent.category)) << o.id << " in " << parent.id;
      EXPECT_TRUE(pc.holds_objects) << o.id << " on " << parent.id;
      EXPECT_TRUE(!pc.openable || pc.name == "Toilet") << o.id << " in " << parent.id;
    }
  EXPECT_GT(children, 20 * kSeeds);
}

TEST(Generator, FloorFurnitureFootprintsDoNotOverlap) {
  for (const House& h : mix_houses()) {
    std::vector<std::pair<const Object*, Box>> floor;
    for (const Object& o : h.objects)
      if (o.parent < 0 && !is_wall_item(o)) floor.push_back({&o, bounds(o.footprint())});
    for (size_t i = 0; i < floor.size(); ++i) {
      const Room* room = h.room_at(floor[i].first->position.xz());
      ASSERT_TRUE(room) << floor[i].first->id;
      const Box r = room_box(*room);
      const Box& b = floor[i].second;
      EXPECT_TRUE(b.x0 >= r.x0 && b.z0 >= r.z0 && b.x1 <= r.x1 && b.z1 <= r.z1)
          << floor[i].first->id;
      EXPECT_NEAR(floor[i].first->position.y, 0.5 * floor[i].first->size_m.y, 1e-4)
          << floor[i].first->id;
      for (size_t j = i + 1; j < floor.size(); ++j)
        EXPECT_LT(overlap_area(b, floor[j].second), 1e-9)
            << h.source << ": " << floor[i].first->id << " and " << floor[j].first->id;
    }
  }
}

TEST(Generator, SmallObjectsStandOnTheirReceptaclesTop) {
  for (const House& h : mix_houses())
    for (const Object& o : h.objects) {
      if (o.parent < 0 || o.enclosed) continue;  // enclosed: inside (hidden_objects_test.cpp)
      const Object& p = h.objects[size_t(o.parent)];
      const Box c = bounds(o.footprint()), pb = bounds(p.footprint());
      EXPECT_TRUE(c.x0 >= pb.x0 - 1e-4 && c.z0 >= pb.z0 - 1e-4 && c.x1 <= pb.x1 + 1e-4 &&
                  c.z1 <= pb.z1 + 1e-4)
          << o.id << " hangs off " << p.id;
      const double parent_top = p.position.y + 0.5 * p.size_m.y;
      EXPECT_NEAR(o.position.y - 0.5 * o.size_m.y, parent_top, 2e-4) << o.id << " on " << p.id;
    }
}

TEST(Generator, WallItemsHangOnAWallOfTheirRoom) {
  int items = 0;
  for (const House& h : mix_houses())
    for (const Object& o : h.objects) {
      if (!is_wall_item(o)) continue;
      ++items;
      const Room* room = h.room_at(o.position.xz());
      ASSERT_TRUE(room) << o.id;
      const Box r = room_box(*room), b = bounds(o.footprint());
      EXPECT_TRUE(b.x0 >= r.x0 && b.z0 >= r.z0 && b.x1 <= r.x1 && b.z1 <= r.z1) << o.id;
      const double to_wall = std::min({b.x0 - r.x0, r.x1 - b.x1, b.z0 - r.z0, r.z1 - b.z1});
      EXPECT_LT(to_wall, 0.01) << h.source << " " << o.id;
      EXPECT_GT(o.position.y - 0.5 * o.size_m.y, 0.0) << o.id;
    }
  EXPECT_GT(items, 3 * kSeeds);
}

TEST(Generator, AssetIdsNameTheirCategoryVariant) {
  const std::regex form(R"(([A-Za-z]+)_cg(\d+))");
  for (const House& h : mix_houses())
    for (const Object& o : h.objects) {
      std::smatch m;
      ASSERT_TRUE(std::regex_match(o.asset_id, m, form)) << o.asset_id;
      EXPECT_EQ(m[1].str(), o.category);
      EXPECT_EQ(o.size_m, category(o).variants_m.at(std::stoul(m[2].str())));
    }
}

// ---- realism ----------------------------------------------------------------------------

TEST(Generator, CategoryFrequenciesCorrelateWithProcthorHouses) {
  COGDDN_NEEDS_SHARED_DATA();
  auto ref = load_reference_presence(test::shared_data("ddn/env/house_idx_obj_val.json"));
  ASSERT_TRUE(ref.ok()) << ref.error().message();
  CategoryPresence gen;
  for (const House& h : mix_houses()) gen.add(h);
  std::vector<double> a, b;
  for (const auto& [name, count] : ref->counts())
    a.push_back(gen.share(name)), b.push_back(ref->share(name));
  const auto r = pearson(a, b);
  ASSERT_TRUE(r.has_value());
  EXPECT_GT(*r, 0.9);
}

// ---- statistics helpers -----------------------------------------------------------------

TEST(CategoryStats, PearsonOfKnownColumns) {
  const std::vector<double> x = {1, 2, 3, 4}, twice = {2, 4, 6, 8}, reversed = {4, 3, 2, 1};
  EXPECT_NEAR(*pearson(x, twice), 1.0, 1e-12);
  EXPECT_NEAR(*pearson(x, reversed), -1.0, 1e-12);
  EXPECT_NEAR(*pearson(x, std::vector<double>{1, 3, 2, 4}), 0.8, 1e-12);
  EXPECT_FALSE(pearson(x, std::vector<double>{5, 5, 5, 5}).has_value());
  EXPECT_FALSE(pearson(x, std::vector<double>{1, 2}).has_value());
}

TEST(CategoryStats, PresenceCountsHousesNotObjects) {
  CategoryPresence p;
  p.add(std::set<std::string>{"Mug", "Bed"});
  p.add(std::set<std::string>{"Mug"});
  EXPECT_EQ(p.houses(), 2u);
  EXPECT_DOUBLE_EQ(p.share("Mug"), 1.0);
  EXPECT_DOUBLE_EQ(p.share("Bed"), 0.5);
  EXPECT_DOUBLE_EQ(p.share("Sofa"), 0.0);
  // A generated house counts its objects' categories plus those of its doors and windows.
  const House h = generate(2, 4);
  std::set<std::string> expected;
  for (const Object& o : h.objects) expected.insert(o.category);
  for (const auto* list : {&h.doors, &h.windows})
    for (const WallHole& d : *list) expected.insert(d.asset_id.substr(0, d.asset_id.find('_')));
  CategoryPresence q;
  q.add(h);
  EXPECT_EQ(q.counts().size(), expected.size());
  EXPECT_DOUBLE_EQ(q.share("Doorway"), 1.0);
}

TEST(CategoryStats, ReferenceFileErrorsNameTheFileAndKey) {
  const fs::path dir = fs::temp_directory_path() / "cogddn_generator_test";
  fs::create_directories(dir);
  const std::string bad = (dir / "bad_reference.json").string();
  std::ofstream(bad) << R"({"0": ["Mug"], "1": [3]})";
  auto r = load_reference_presence(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find(bad), std::string::npos) << r.error().message();
  EXPECT_NE(r.error().message().find("1[0]"), std::string::npos) << r.error().message();
  EXPECT_FALSE(load_reference_presence((dir / "missing.json").string()).ok());
  COGDDN_NEEDS_SHARED_DATA();
  auto real = load_reference_presence(test::shared_data("ddn/env/house_idx_obj_val.json"));
  ASSERT_TRUE(real.ok());
  EXPECT_EQ(real->houses(), 1000u);
}

// ---- house references -------------------------------------------------------------------

TEST(HouseRef, GenReferencesGenerate) {
  const AssetResolver resolver;
  auto a = load_house_ref("gen:17", resolver);
  ASSERT_TRUE(a.ok()) << a.error().message();
  EXPECT_EQ(house_to_text(*a), house_to_text(generate(17)));
  EXPECT_EQ(a->source, "gen:17");
  auto b = load_house_ref("gen:17:4", resolver);
  ASSERT_TRUE(b.ok()) << b.error().message();
  EXPECT_EQ(b->rooms.size(), 4u);
  EXPECT_EQ(b->source, "gen:17:4");
  auto big = load_house_ref("gen:18446744073709551615:1", resolver);
  ASSERT_TRUE(big.ok()) << big.error().message();
  EXPECT_EQ(big->rooms.size(), 1u);
}

TEST(HouseRef, MalformedGenReferencesSayWhatIsExpected) {
  const AssetResolver resolver;
  for (const std::string ref : {"gen:abc", "gen:", "gen:-1", "gen:12:9", "gen:12:0", "gen:12:x",
                                "gen:12:4:1", "gen: 12", "gen:18446744073709551616"}) {
    auto h = load_house_ref(ref, resolver);
    ASSERT_FALSE(h.ok()) << ref;
    EXPECT_NE(h.error().message().find(ref), std::string::npos) << h.error().message();
    EXPECT_NE(h.error().message().find("gen:<seed>"), std::string::npos) << h.error().message();
  }
}

TEST(HouseRef, FilesAndCollectionEntriesLoad) {
  const AssetResolver resolver;
  const fs::path dir = fs::temp_directory_path() / "cogddn_generator_test";
  fs::create_directories(dir);
  const std::string file = (dir / "gen5.json").string();
  ASSERT_TRUE(save_house(generate(5, 3), file).ok());
  auto from_file = load_house_ref(file, resolver);
  ASSERT_TRUE(from_file.ok()) << from_file.error().message();
  EXPECT_EQ(house_to_text(*from_file), house_to_text(generate(5, 3)));

  const std::string collection = (dir / "two.jsonl.gz").string();
  gzFile gz = gzopen(collection.c_str(), "wb");
  ASSERT_TRUE(gz);
  for (uint64_t s : {6, 7}) {
    const std::string line = house_to_json(generate(s, 2)).dump() + "\n";
    gzwrite(gz, line.data(), unsigned(line.size()));
  }
  gzclose(gz);
  auto second = load_house_ref(collection + "#1", resolver);
  ASSERT_TRUE(second.ok()) << second.error().message();
  EXPECT_EQ(house_to_text(*second), house_to_text(generate(7, 2)));

  auto missing = load_house_ref((dir / "nope.json").string(), resolver);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message().find("nope.json"), std::string::npos);
}

}  // namespace
}  // namespace cogddn::sim
