// The learned detector's training data (sim/perception_data): labels of hand-built scenes (a
// box in full view, one half out of the frame, an apple shut in a fridge), and the dataset
// writer: deterministic, split by house, seen houses only, exported to COCO.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/perception/camera_frame.h"
#include "sim/house/instance_ids.h"
#include "sim/perception_data/dataset.h"
#include "sim/perception_data/frame_labels.h"
#include "sim/perception_data/perception_eval.h"
#include "sim/render/osmesa_context.h"
#include "sim/render/renderer.h"
#include "tests/child_process.h"
#include "tests/sim/box_meshes.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

namespace fs = std::filesystem;

core::Observation look(Renderer& r, const core::Pose& pose) {
  auto frame = r.render(pose);
  EXPECT_TRUE(frame.ok()) << frame.error().message();
  core::Observation obs;
  obs.pose = pose;
  obs.frame = std::make_shared<core::Frame>(std::move(frame).value());
  obs.labels = r.labels(*obs.frame);
  return obs;
}

const core::Detection* label_of(const FrameLabels& l, size_t object_index) {
  for (const core::Detection& d : l.objects)
    if (d.instance_id == object_instance_id(object_index)) return &d;
  return nullptr;
}

TEST(PerceptionLabels, ABoxInViewAHalfHiddenOneAndAShutInApple) {
  House h = test::one_room(6, 6);
  h.objects.push_back(test::make_object("Box|1|0", "Box", {3.0, 0.25, 4.5}, {0.5, 0.5, 0.5}));
  // Far to the right: only its left part is in the frame.
  h.objects.push_back(
      test::make_object("Dresser|1|1", "Dresser", {5.4, 0.5, 3.2}, {0.6, 1.0, 1.2}, 0));
  h.objects.push_back(test::make_object("Fridge|1|2", "Fridge", {1.0, 0.9, 5.4}, {0.8, 1.8, 0.7}));
  h.objects.push_back(
      test::make_object("Apple|1|3", "Apple", {1.0, 1.0, 5.4}, {0.1, 0.1, 0.1}, 0, 2));
  mark_enclosed_objects(h, core::CategoryTable::builtin());
  ASSERT_TRUE(h.objects[3].enclosed);
  const test::BoxMeshes boxes;
  auto context = OsMesaContext::create();
  ASSERT_TRUE(context.ok()) << context.error().message();
  auto renderer = Renderer::create(h, boxes.lookup(), *context, CameraSpec{});
  ASSERT_TRUE(renderer.ok()) << renderer.error().message();
  const core::Pose pose{{3.0, 2.0}, 0, 30};
  const core::Observation obs = look(**renderer, pose);
  const FrameLabels l = label_frame(obs);

  const core::Detection* box = label_of(l, 0);
  ASSERT_NE(box, nullptr) << "the box in front is labelled";
  EXPECT_EQ(box->category, "Box");
  EXPECT_GT(box->pixels, 500);
  const core::Box3 truth =
      core::world_box_to_level({h.objects[0].position, h.objects[0].size_m, 0}, pose, 1.576);
  EXPECT_LT((box->box3d.center - truth.center).norm(), 0.05);
  EXPECT_NEAR(box->distance_m, 2.5, 0.1);
  // The tight 2D box holds exactly its pixels.
  long inside = 0;
  for (int y = box->box.y0; y < box->box.y1; ++y)
    for (int x = box->box.x0; x < box->box.x1; ++x)
      inside += obs.frame->ids[size_t(y) * obs.frame->width + x] == box->instance_id;
  EXPECT_EQ(inside, box->pixels);

  const core::Detection* cut = label_of(l, 1);
  ASSERT_NE(cut, nullptr) << "the dresser at the frame's edge is labelled";
  EXPECT_EQ(cut->box.x1, obs.frame->width) << "its box runs to the right edge";
  const FrameLabels full = label_frame(look(**renderer, core::Pose{{3.0, 2.0}, 45, 30}));
  ASSERT_NE(label_of(full, 1), nullptr);
  EXPECT_LT(cut->pixels, label_of(full, 1)->pixels) << "partly visible: fewer pixels";

  for (int yaw = 0; yaw < 360; yaw += 30) {
    const FrameLabels around = label_frame(look(**renderer, core::Pose{{2.0, 3.5}, yaw, 0}));
    EXPECT_EQ(label_of(around, 3), nullptr) << "the apple in the fridge, yaw " << yaw;
  }
  ASSERT_EQ(l.free_floor_m.size(), size_t(kFreeFloorBins));
  EXPECT_GT(l.free_floor_m[size_t(kFreeFloorBins / 2)], 1.5) << "the floor ahead up to the box";
  EXPECT_LT(l.free_floor_m[size_t(kFreeFloorBins / 2)], 2.5);
}

DatasetSpec small_spec(const std::string& dir) {
  DatasetSpec spec;
  spec.first_seed = 0;
  spec.last_seed = 9;
  spec.frames = 24;
  spec.frames_per_walk = 6;
  spec.image_px = 64;
  spec.seed = 3;
  spec.mesh_models = false;
  spec.out_dir = dir;
  return spec;
}

TEST(PerceptionDataset, TheSameSeedWritesTheSameFramesSplitByHouse) {
  const std::string a = (fs::temp_directory_path() / "cogddn_ds_a").string();
  const std::string b = (fs::temp_directory_path() / "cogddn_ds_b").string();
  fs::remove_all(a);
  fs::remove_all(b);
  auto one = write_perception_dataset(small_spec(a));
  ASSERT_TRUE(one.ok()) << one.error().message();
  auto two = write_perception_dataset(small_spec(b));
  ASSERT_TRUE(two.ok()) << two.error().message();
  EXPECT_EQ(one->frames, 24);
  EXPECT_EQ(test::read_file_text(a + "/labels.jsonl"), test::read_file_text(b + "/labels.jsonl"));
  EXPECT_FALSE(test::read_file_text(a + "/labels.jsonl").empty());

  // 70/10/20 by house: each house in one split, every frame's image in its split's folder.
  const auto splits = split_houses(small_spec(a));
  std::map<std::string, int> houses;
  for (const auto& [seed, split] : splits) ++houses[split];
  EXPECT_EQ(houses["train"], 7);
  EXPECT_EQ(houses["val"], 1);
  EXPECT_EQ(houses["test"], 2);
  std::istringstream lines(test::read_file_text(a + "/labels.jsonl"));
  long objects = 0;
  for (std::string line; std::getline(lines, line);) {
    const core::Json f = core::Json::parse(line);
    const uint64_t seed = std::stoull(f["house"].get<std::string>().substr(4));
    EXPECT_EQ(f["split"], splits.at(seed));
    EXPECT_EQ(f["image"].get<std::string>().rfind("images/" + f["split"].get<std::string>(), 0),
              0u);
    EXPECT_TRUE(fs::exists(a + "/" + f["image"].get<std::string>()));
    EXPECT_EQ(test::read_file_text(a + "/" + f["image"].get<std::string>()),
              test::read_file_text(b + "/" + f["image"].get<std::string>()));
    objects += long(f["objects"].size());
  }
  EXPECT_EQ(objects, one->objects);
  EXPECT_GT(objects, 0);

  // COCO: one annotation per label, the table's categories.
  ASSERT_TRUE(export_coco(a, "", a + "/coco.json"));
  const core::Json coco = core::Json::parse(test::read_file_text(a + "/coco.json"));
  EXPECT_EQ(coco["images"].size(), 24u);
  EXPECT_EQ(long(coco["annotations"].size()), objects);
  EXPECT_EQ(coco["categories"].size(), core::CategoryTable::builtin().all().size());
  for (const core::Json& ann : coco["annotations"]) {
    EXPECT_GT(ann["bbox"][2].get<int>(), 0);
    EXPECT_GT(ann["bbox"][3].get<int>(), 0);
  }
  ASSERT_TRUE(export_coco(a, "val", a + "/coco_val.json"));
  EXPECT_EQ(core::Json::parse(test::read_file_text(a + "/coco_val.json"))["images"].size(),
            size_t(one->frames_per_split["val"]));

  // A folder that holds a dataset is not overwritten.
  auto again = write_perception_dataset(small_spec(a));
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message().find("already holds a dataset"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(PerceptionDataset, UnseenHousesAreRefused) {
  DatasetSpec spec = small_spec((fs::temp_directory_path() / "cogddn_ds_unseen").string());
  spec.first_seed = 100150;
  spec.last_seed = 100400;
  auto r = write_perception_dataset(spec);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("overlaps the unseen scene split"), std::string::npos)
      << r.error().message();
  EXPECT_FALSE(fs::exists(spec.out_dir));
}

TEST(PerceptionEval, OracleScoresPerfectlyAndNoisyLosesWhatItsErrorModelDrops) {
  PerceptionEvalSpec spec;
  spec.frames = small_spec("");
  spec.frames.first_seed = 100000;
  spec.frames.last_seed = 100009;
  spec.frames.frames = 60;
  spec.frames.image_px = 128;
  core::PerceptionSpec oracle, noisy;
  oracle.mode = core::PerceptionSpec::Mode::Oracle;
  noisy.far_miss_probability = 0.5;  // more misses than the default, so they show in 60 frames
  noisy.confusion_probability = 0.2;
  spec.modes = {{"oracle", oracle, nullptr}, {"noisy", noisy, nullptr}};
  auto figures = evaluate_perception(spec);
  ASSERT_TRUE(figures.ok()) << figures.error().message();
  const core::Json& f = *figures;
  EXPECT_EQ(f["frames"], 60);
  const core::Json& o = f["modes"]["oracle"];
  EXPECT_GT(o["categories"].get<long>(), 3);
  EXPECT_DOUBLE_EQ(o["mean_ap50"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(f["mean_ap50"].get<double>(), 1.0) << "the first mode's figure on top";
  EXPECT_DOUBLE_EQ(o["false_positives_per_frame"].get<double>(), 0);
  for (const core::Json& b : o["recall_by_distance_m"])
    if (b["objects"].get<long>() > 0) {
      EXPECT_DOUBLE_EQ(b["recall"].get<double>(), 1.0);
    }
  for (const core::Json& b : o["center_error_by_distance_m"])
    EXPECT_DOUBLE_EQ(b["median_m"].get<double>(), 0);
  const core::Json& n = f["modes"]["noisy"];
  EXPECT_LT(n["mean_ap50"].get<double>(), 0.98);
  EXPECT_GT(n["false_positives_per_frame"].get<double>(), 0) << "confusions are false positives";
  const core::Json& far = n["recall_by_distance_m"][3];  // 4 m and more
  ASSERT_GT(far["objects"].get<long>(), 0);
  EXPECT_LT(far["recall"].get<double>(), 0.8);
  EXPECT_GT(n["center_error_by_distance_m"][1]["median_m"].get<double>(), 0);
  const std::string md = perception_eval_markdown(f);
  EXPECT_NE(md.find("| oracle | 100.0 |"), std::string::npos) << md;
  auto again = evaluate_perception(spec);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->dump(), f.dump()) << "deterministic";
}

}  // namespace
}  // namespace cogddn::sim
