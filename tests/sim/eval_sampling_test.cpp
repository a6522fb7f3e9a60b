// Episode sampling (sim/eval/episode_sampler.h) and scene splits: determinism for any
// thread count, solvability of every drawn episode, rejected draws reported.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "core/catalog/category_table.h"
#include "sim/eval/episode_sampler.h"
#include "sim/eval/scene_split.h"
#include "sim/house/procthor_io.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

namespace fs = std::filesystem;

core::InstructionSet seen_demands() {
  auto set =
      core::InstructionSet::load(test::asset("demands.json:seen"), core::CategoryTable::builtin());
  EXPECT_TRUE(set.ok());
  return *set;
}

CellSampling small_cell(const std::vector<std::string>& houses, const core::InstructionSet& ins,
                        int count, int threads, uint64_t seed = 11) {
  CellSampling s;
  s.cell = "seen-seen";
  s.count = count;
  s.first_index = 100;
  s.seed = seed;
  s.houses = &houses;
  s.instructions = &ins;
  s.max_steps = 60;
  s.threads = threads;
  return s;
}

std::string dump(const CellDraws& d) {
  core::Json j = core::Json::array();
  for (const core::EvalEpisode& e : d.episodes) j.push_back(core::eval_episode_to_json(e));
  return j.dump();
}

TEST(EvalSampling, SameSeedSameEpisodesForAnyThreadCount) {
  const auto houses = *expand_scene_split("gen:0-5:2");
  const core::InstructionSet ins = seen_demands();
  WorldCache worlds_a{AssetResolver()}, worlds_b{AssetResolver()};
  auto one = sample_cell(small_cell(houses, ins, 8, 1), worlds_a);
  auto two = sample_cell(small_cell(houses, ins, 8, 2), worlds_b);
  ASSERT_TRUE(one.ok()) << one.error().message();
  ASSERT_TRUE(two.ok()) << two.error().message();
  ASSERT_EQ(one->episodes.size(), 8u);
  EXPECT_EQ(dump(*one), dump(*two));
  EXPECT_EQ(one->rejected.total(), two->rejected.total());
  auto other = sample_cell(small_cell(houses, ins, 8, 2, 12), worlds_b);
  ASSERT_TRUE(other.ok());
  EXPECT_NE(dump(*one), dump(*other));
  for (size_t k = 0; k < one->episodes.size(); ++k) {
    EXPECT_EQ(one->episodes[k].index, int64_t(100 + k));
    EXPECT_EQ(one->episodes[k].spec.id, episode_id("seen-seen", 1, int(k)));
  }
}

TEST(EvalSampling, EveryEpisodeFollowsDdnsProtocolAndCanBeSolvedWhenAsked) {
  const auto houses = *expand_scene_split("gen:0-5:2");
  const core::InstructionSet ins = seen_demands();
  WorldCache worlds{AssetResolver()};
  CellSampling spec = small_cell(houses, ins, 10, 2);
  spec.solvable_only = true;
  auto draws = sample_cell(spec, worlds);
  ASSERT_TRUE(draws.ok()) << draws.error().message();
  long rejected = 0;
  for (const core::EvalEpisode& e : draws->episodes) {
    SCOPED_TRACE(e.spec.id);
    EXPECT_NE(std::find(houses.begin(), houses.end(), e.spec.house), houses.end());
    // The demand is an instruction of the split that lists the drawn category.
    bool listed = false;
    for (const core::Instruction& i : ins.items())
      if (i.text == e.spec.demand) listed = i.categories == e.spec.goal_categories;
    EXPECT_TRUE(listed);
    EXPECT_NE(std::find(e.spec.goal_categories.begin(), e.spec.goal_categories.end(), e.category),
              e.spec.goal_categories.end());
    auto world = worlds.get(e.spec.house);
    ASSERT_TRUE(world.ok());
    EXPECT_FALSE(world->oracle->objects_of({e.category}).empty())
        << e.category << " is not in the house";
    EXPECT_TRUE(std::set<int>({0, 90, 180, 270}).count(e.spec.start.yaw_deg));
    EXPECT_TRUE(std::set<int>({0, 30, -30}).count(e.spec.start.horizon_deg));
    EXPECT_TRUE(world->occupancy->is_free(e.spec.start.position));
    const LatticePlan plan =
        world->oracle->expert_lattice_plan(e.spec.start, e.spec.goal_categories);
    EXPECT_TRUE(plan.reached);
    EXPECT_TRUE(e.solvable);
    EXPECT_EQ(int(plan.actions.size()), e.expert_actions);
    EXPECT_EQ(e.spec.max_steps, 60);
    rejected += e.rejected_draws;
  }
  EXPECT_EQ(rejected, draws->rejected.total());
}

TEST(EvalSampling, UnsolvableDrawsAreKeptAsDdnDoesOrRejectedWhenSolvableOnly) {
  // Two houses: in one the fridge stands behind a wall with no door (never solvable from
  // the main room), in the other it is reachable; a third has no fridge at all.
  const fs::path dir = fs::temp_directory_path() / "cogddn_eval_sampling_houses";
  fs::remove_all(dir);
  fs::create_directories(dir);
  House closed = test::two_rooms_no_door();
  closed.rooms[1].floor_polygon = {{4, 0, 0}, {4, 0, 4}, {6, 0, 4}, {6, 0, 0}};
  closed.walls.clear();
  {
    House tmp;
    test::add_room(tmp, "room|1", "LivingRoom", 0, 0, 4, 4);
    test::add_room(tmp, "room|2", "Kitchen", 4, 0, 6, 4);
    closed.walls = tmp.walls;
  }
  closed.objects.push_back(
      test::make_object("Fridge|2|0", "Fridge", {5.55, 0.92, 2.0}, {0.8, 1.84, 0.72}, 270));
  House open = test::two_rooms_with_door();
  open.objects.push_back(
      test::make_object("Fridge|2|0", "Fridge", {7.55, 0.92, 2.0}, {0.8, 1.84, 0.72}, 270));
  House empty = test::one_room();
  ASSERT_TRUE(save_house(closed, (dir / "a_closed.json").string()).ok());
  ASSERT_TRUE(save_house(open, (dir / "b_open.json").string()).ok());
  ASSERT_TRUE(save_house(empty, (dir / "c_empty.json").string()).ok());
  auto houses = expand_scene_split(dir.string());
  ASSERT_TRUE(houses.ok()) << houses.error().message();
  ASSERT_EQ(houses->size(), 3u);
  core::InstructionSet ins({{"My milk must stay cold.", {"Fridge"}}}, "test");
  WorldCache worlds{AssetResolver()};
  // DDN's protocol: the closed house's episodes stay, marked unsolvable; the house without a
  // fridge is still drawn again.
  auto kept = sample_cell(small_cell(*houses, ins, 12, 2), worlds);
  ASSERT_TRUE(kept.ok()) << kept.error().message();
  int unsolvable = 0;
  for (const core::EvalEpisode& e : kept->episodes) {
    EXPECT_NE(e.spec.house, (dir / "c_empty.json").string());
    EXPECT_EQ(e.solvable, e.spec.house == (dir / "b_open.json").string()) << e.spec.id;
    if (!e.solvable) {
      EXPECT_EQ(e.expert_actions, 0);
    }
    unsolvable += !e.solvable;
  }
  EXPECT_GT(unsolvable, 0);
  EXPECT_EQ(kept->rejected.unsolvable, 0);
  EXPECT_GT(kept->rejected.no_category, 0);
  // An unsolvable episode's mark survives the episodes file.
  for (const core::EvalEpisode& e : kept->episodes) {
    const core::Json j = core::eval_episode_to_json(e);
    auto back = core::eval_episode_from_json(core::JsonView(j, "episode"));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->solvable, e.solvable);
    EXPECT_EQ(j.contains("solvable"), !e.solvable) << "solvable episodes read as before";
  }

  CellSampling solvable_only = small_cell(*houses, ins, 6, 2);
  solvable_only.solvable_only = true;
  auto draws = sample_cell(solvable_only, worlds);
  ASSERT_TRUE(draws.ok()) << draws.error().message();
  for (const core::EvalEpisode& e : draws->episodes)
    EXPECT_EQ(e.spec.house, (dir / "b_open.json").string());
  EXPECT_GT(draws->rejected.unsolvable, 0);
  EXPECT_GT(draws->rejected.no_category, 0);

  // A split that can never serve the instructions is an error, not a hang.
  const std::vector<std::string> only_closed = {(dir / "a_closed.json").string()};
  CellSampling hopeless = small_cell(only_closed, ins, 1, 1);
  hopeless.solvable_only = true;
  hopeless.max_draws_per_episode = 20;
  auto none = sample_cell(hopeless, worlds);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message().find("no solvable episode"), std::string::npos)
      << none.error().message();
  fs::remove_all(dir);
}

TEST(EvalSampling, SceneSplitsExpandAndBadOnesSayWhy) {
  COGDDN_NEEDS_SHARED_DATA();
  auto range = expand_scene_split("gen:3-5");
  ASSERT_TRUE(range.ok());
  EXPECT_EQ(*range, (std::vector<std::string>{"gen:3", "gen:4", "gen:5"}));
  auto rooms = expand_scene_split("gen:0-1:2");
  ASSERT_TRUE(rooms.ok());
  EXPECT_EQ(*rooms, (std::vector<std::string>{"gen:0:2", "gen:1:2"}));
  EXPECT_EQ(*expand_scene_split("gen:7"), std::vector<std::string>{"gen:7"});
  auto folder =
      expand_scene_split(test::shared_data("procthor/houses/zhiyuan-gao_procthor/houses_20"));
  ASSERT_TRUE(folder.ok()) << folder.error().message();
  EXPECT_EQ(folder->size(), 4u);
  EXPECT_TRUE(std::is_sorted(folder->begin(), folder->end()));
  for (const char* bad :
       {"gen:5-3", "gen:a-b", "gen:0-1:9", "/no/such/folder/x.json", "houses.txt", ""}) {
    auto r = expand_scene_split(bad);
    EXPECT_FALSE(r.ok()) << bad;
    if (!r.ok() && *bad) {
      EXPECT_NE(r.error().message().find(bad), std::string::npos) << r.error().message();
    }
  }
  EXPECT_EQ(shared_houses(*range, *expand_scene_split("gen:5-9")), 1u);
}

}  // namespace
}  // namespace cogddn::sim
