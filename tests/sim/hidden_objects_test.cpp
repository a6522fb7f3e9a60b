// Objects shut inside closed receptacles (issue 17): the generator puts some small objects in
// fridges and boxes at ProcTHOR's share without moving anything else, version 1's houses stay
// byte for byte under ":nohidden", the loader finds the same thing in real ProcTHOR houses,
// the oracle never targets them, and no camera pose around their receptacle sees them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/reason/openai/request_hash.h"
#include "sim/house/generator.h"
#include "sim/house/house_ref.h"
#include "sim/house/instance_ids.h"
#include "sim/house/procthor_io.h"
#include "sim/nav/house_oracle.h"
#include "sim/nav/occupancy.h"
#include "sim/render/osmesa_context.h"
#include "sim/render/renderer.h"
#include "tests/sim/box_meshes.h"
#include "tests/sim/tiny_houses.h"
#include "tests/test_paths.h"

namespace cogddn::sim {
namespace {

House generated(const std::string& ref) {
  auto spec = parse_generator_ref(ref);
  EXPECT_TRUE(spec.ok() && spec->has_value()) << ref;
  auto house = generate_house(spec.ok() && *spec ? **spec : GeneratorSpec{});
  EXPECT_TRUE(house.ok()) << ref << ": " << house.error().message();
  return house.ok() ? std::move(house).value() : House{};
}

TEST(HiddenObjects, WithoutThemTheGeneratorWritesVersionOnesBytes) {
  std::ifstream in(std::string(COGDDN_SOURCE_DIR) + "/tests/golden/generator_v1_sha256.txt");
  ASSERT_TRUE(in) << "tests/golden/generator_v1_sha256.txt";
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string ref, digest;
    fields >> ref >> digest;
    const House house = generated(ref + ":nohidden");
    EXPECT_EQ(core::sha256_hex(house_to_text(house)), digest) << ref << ":nohidden";
    EXPECT_EQ(house.metadata["generator"]["version"], 1) << ref;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(HiddenObjects, TheyComeAtProcThorsShareWithoutMovingAnythingElse) {
  long small = 0, hidden = 0, houses_with = 0;
  std::map<std::string, long> parents;
  for (int seed = 0; seed < 120; ++seed) {
    const std::string ref = "gen:" + std::to_string(seed);
    const House with = generated(ref), without = generated(ref + ":nohidden");
    EXPECT_EQ(with.metadata["generator"]["version"], kGeneratorVersion) << ref;
    // Everything that is not enclosed is the house without hidden objects, in order.
    std::vector<const Object*> rest;
    long here = 0;
    for (const Object& o : with.objects) {
      if (o.parent >= 0) ++small;
      if (!o.enclosed) {
        rest.push_back(&o);
        continue;
      }
      ++here;
      const Object& parent = with.objects[size_t(o.parent)];
      ++parents[parent.category];
      // Wholly inside its receptacle's box (both are axis-aligned with the same yaw).
      for (double d : {o.position.y - o.size_m.y / 2 - (parent.position.y - parent.size_m.y / 2),
                       (parent.position.y + parent.size_m.y / 2) - (o.position.y + o.size_m.y / 2)})
        EXPECT_GT(d, 0) << ref << ": " << o.id << " in " << parent.id;
    }
    hidden += here;
    houses_with += here > 0;
    ASSERT_EQ(rest.size(), without.objects.size()) << ref;
    for (size_t i = 0; i < rest.size(); ++i) {
      EXPECT_EQ(rest[i]->category, without.objects[i].category) << ref << " object " << i;
      EXPECT_EQ(rest[i]->position, without.objects[i].position) << ref << " object " << i;
    }
    EXPECT_EQ(with.rooms.size(), without.rooms.size());
    EXPECT_EQ(with.metadata["agent"], without.metadata["agent"]) << ref;
  }
  const double share = double(hidden) / double(small);
  std::printf(
      "  %ld of %ld small objects enclosed (%.1f %%) in %ld of 120 houses; Fridge %ld, Box %ld\n",
      hidden, small, 100 * share, houses_with, parents["Fridge"], parents["Box"]);
  // ProcTHOR: 6 of 162 (3.7 %); 120 houses give a few thousand small objects.
  EXPECT_GT(share, 0.02);
  EXPECT_LT(share, 0.06);
  for (const auto& [category, n] : parents)
    EXPECT_TRUE(category == "Fridge" || category == "Box") << category;
}

TEST(HiddenObjects, RealProcThorFridgeContentsAreEnclosed) {
  COGDDN_NEEDS_SHARED_DATA();
  // Measured from the files (docs/generator.md): 2 each in these three, none in house_0.
  const std::map<std::string, int> expected = {{"houses_20/house_0.json", 0},
                                               {"houses_20/house_2.json", 2},
                                               {"houses_20/house_6.json", 2},
                                               {"houses_20/house_14.json", 2}};
  for (const auto& [file, count] : expected) {
    const House house = test::load_shared_house("zhiyuan-gao_procthor/" + file);
    int enclosed = 0;
    for (const Object& o : house.objects) enclosed += o.enclosed;
    EXPECT_EQ(enclosed, count) << file;
  }
}

TEST(HiddenObjects, TheOracleNeverTargetsThemButSamplingSeesTheCategory) {
  // A house whose only Apple is in the fridge.
  House house;
  for (int seed = 0; seed < 400 && house.objects.empty(); ++seed) {
    House h = generated("gen:" + std::to_string(seed));
    int visible = 0, inside = 0;
    for (const Object& o : h.objects)
      if (o.category == "Apple") (o.enclosed ? inside : visible)++;
    if (inside > 0 && visible == 0) house = std::move(h);
  }
  ASSERT_FALSE(house.objects.empty()) << "no generated house with only an enclosed apple";
  EXPECT_TRUE(house.objects_of({"Apple"}).empty());
  const HouseOracle oracle(house, Occupancy::build(house, {}));
  EXPECT_TRUE(oracle.objects_of({"Apple"}).empty());
  EXPECT_FALSE(oracle.expert_lattice_plan(*house.agent_start(), {"Apple"}).reached);
  EXPECT_FALSE(oracle.geodesic_to_goal(house.agent_start()->position, {"Apple"}, 1.5));
  EXPECT_EQ(oracle.categories_present({"Apple", "Spaceship"}), std::set<std::string>{"Apple"});
}

TEST(HiddenObjects, NoPoseAroundTheirReceptacleSeesThem) {
  const test::BoxMeshes box_meshes;
  const MeshLookup boxes = box_meshes.lookup();
  auto context = OsMesaContext::create();
  ASSERT_TRUE(context.ok()) << context.error().message();
  int receptacles = 0, views = 0, receptacle_seen = 0;
  for (int seed = 0; seed < 60 && receptacles < 4; ++seed) {
    const House house = generated("gen:" + std::to_string(seed));
    std::map<int, std::vector<uint32_t>> inside;  // receptacle -> enclosed instance ids
    for (size_t i = 0; i < house.objects.size(); ++i)
      if (house.objects[i].enclosed)
        inside[house.objects[i].parent].push_back(object_instance_id(i));
    if (inside.empty()) continue;
    auto renderer = Renderer::create(house, boxes, *context, CameraSpec{});
    ASSERT_TRUE(renderer.ok()) << renderer.error().message();
    for (const auto& [r, ids] : inside) {
      ++receptacles;
      const Object& receptacle = house.objects[size_t(r)];
      const uint32_t receptacle_id = object_instance_id(size_t(r));
      for (int k = 0; k < 12; ++k)
        for (double reach : {0.9, 1.6}) {
          const double a = k * M_PI / 6;
          const core::Vec2 at =
              receptacle.position.xz() + core::Vec2{std::cos(a), std::sin(a)} * reach;
          if (!house.room_at(at)) continue;
          for (int horizon : {0, 30}) {
            const core::Pose pose{
                at, int(std::lround(core::yaw_towards(at, receptacle.position.xz()))) % 360,
                horizon};
            auto frame = (*renderer)->render(pose);
            ASSERT_TRUE(frame.ok()) << frame.error().message();
            ++views;
            bool saw_receptacle = false;
            for (uint32_t id : frame->ids) {
              saw_receptacle |= id == receptacle_id;
              for (uint32_t hidden : ids)
                ASSERT_NE(id, hidden) << "gen:" << seed << ": an object inside " << receptacle.id
                                      << " has pixels from " << core::to_string(pose);
            }
            receptacle_seen += saw_receptacle;
          }
        }
    }
  }
  std::printf("  %d receptacles, %d views, the receptacle in %d of them\n", receptacles, views,
              receptacle_seen);
  EXPECT_GE(receptacles, 3);
  EXPECT_GE(views, 40);
  EXPECT_GE(receptacle_seen, views / 4) << "the poses look at the receptacles";
}

}  // namespace
}  // namespace cogddn::sim
