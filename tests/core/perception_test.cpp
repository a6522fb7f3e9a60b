// 3D robot perception on synthetic frames (synthetic_frames.h): oracle boxes against the
// boxes that made the frame, occlusion, what counts as a detection, and the noisy mode's
// determinism and measured rates against the configured ones.
#include "core/perception/perception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/perception/box_fit.h"
#include "core/perception/camera_frame.h"
#include "tests/core/synthetic_frames.h"

namespace cogddn::core {
namespace {

using test::box_in_level_frame;
using test::render_observation;
using test::SceneBox;
using test::SyntheticCamera;
using test::SyntheticScene;

PerceptionSpec oracle_spec() {
  PerceptionSpec spec;
  spec.mode = PerceptionSpec::Mode::Oracle;
  return spec;
}

// DESIGN.md's first error model: size threshold, far misses, centre noise and confusions only
// (noisy's fitted defaults add misses by size, persistence, box noise and invented objects).
PerceptionSpec design_spec() {
  PerceptionSpec spec;
  spec.miss_probability_small = spec.miss_probability_medium = spec.miss_probability_large = 0;
  spec.miss_persistence = 0;
  spec.far_m = 4.0;
  spec.far_miss_probability = 0.2;
  spec.center_noise_fraction = 0.05;
  spec.box_noise_fraction = 0;
  spec.false_positives_per_frame = 0;
  spec.confusion_probability = 0.03;
  return spec;
}

const Detection* find_detection(const std::vector<Detection>& detections, uint32_t id) {
  for (const Detection& d : detections)
    if (d.instance_id == id) return &d;
  return nullptr;
}

// Tight box of the pixels carrying `id`, read straight off the frame.
PixelBox pixels_box(const Frame& frame, uint32_t id) {
  PixelBox box{frame.width, frame.height, 0, 0};
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u)
      if (frame.ids[size_t(v) * size_t(frame.width) + size_t(u)] == id) {
        box.x0 = std::min(box.x0, u), box.x1 = std::max(box.x1, u + 1);
        box.y0 = std::min(box.y0, v), box.y1 = std::max(box.y1, v + 1);
      }
  return box;
}

// ---------------------------------------------------------------------------------------
// Camera frame and box fitting
// ---------------------------------------------------------------------------------------

TEST(CameraFrame, WorldToLevelFollowsTheAgentsYaw) {
  const Pose pose{{1.0, 2.0}, 90, 30};  // facing +x; the horizon must not matter
  const Vec3 ahead = world_to_level({3.0, 1.576, 2.0}, pose, 1.576);
  EXPECT_NEAR(ahead.x, 0.0, 1e-12);
  EXPECT_NEAR(ahead.y, 0.0, 1e-12);
  EXPECT_NEAR(ahead.z, 2.0, 1e-12);
  // facing +x, the agent's right is -z
  const Vec3 right = world_to_level({1.0, 0.0, 1.0}, pose, 1.576);
  EXPECT_NEAR(right.x, 1.0, 1e-12);
  EXPECT_NEAR(right.y, -1.576, 1e-12);
  EXPECT_NEAR(right.z, 0.0, 1e-12);
  const Vec3 back = level_to_world(right, pose, 1.576);
  EXPECT_NEAR(back.x, 1.0, 1e-12);
  EXPECT_NEAR(back.y, 0.0, 1e-12);
  EXPECT_NEAR(back.z, 1.0, 1e-12);
}

TEST(CameraFrame, WorldBoxToLevelMakesYawRelativeAndCanonical) {
  const Pose pose{{0.0, 0.0}, 90, 0};
  const Box3 level = world_box_to_level({{2.0, 0.5, 0.0}, {1.0, 1.0, 0.4}, 200.0}, pose, 1.5);
  // 200 - 90 = 110, one quarter turn past 20: x and z swap
  EXPECT_NEAR(level.yaw_deg, 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(level.size.x, 0.4);
  EXPECT_DOUBLE_EQ(level.size.z, 1.0);
  EXPECT_NEAR(level.center.z, 2.0, 1e-12);
  EXPECT_NEAR(level.center.y, -1.0, 1e-12);
}

TEST(BoxFit, CanonicalBoxKeepsYawInRangeAndTheSameFootprint) {
  for (double yaw : {-170.0, -90.0, -46.0, -45.0, 0.0, 44.9, 45.0, 91.0, 135.0, 180.0, 359.0}) {
    const Box3 box{{0.3, 0.2, 2.0}, {1.2, 0.5, 0.4}, yaw};
    const Box3 c = canonical_box(box);
    EXPECT_GE(c.yaw_deg, -45.0) << yaw;
    EXPECT_LT(c.yaw_deg, 45.0) << yaw;
    // the same set of corners, whichever order
    const auto a = box_corners(box), b = box_corners(c);
    for (const Vec3& p : a) {
      double best = 1e9;
      for (const Vec3& q : b) best = std::min(best, (p - q).norm());
      EXPECT_LT(best, 1e-9) << yaw;
    }
  }
}

TEST(BoxFit, MinimalBoxRecoversARotatedFootprint) {
  const Box3 truth = canonical_box({{0.4, -1.0, 3.0}, {0.9, 0.6, 0.5}, 30.0});
  std::vector<Vec3> points;
  const double yaw = deg_to_rad(truth.yaw_deg);
  const Vec2 ax{std::cos(yaw), -std::sin(yaw)}, az{std::sin(yaw), std::cos(yaw)};
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      for (int k = 0; k <= 4; ++k) {
        const Vec2 xz = truth.center.xz() + ax * (truth.size.x * (i / 20.0 - 0.5)) +
                        az * (truth.size.z * (j / 20.0 - 0.5));
        points.push_back({xz.x, truth.center.y + truth.size.y * (k / 4.0 - 0.5), xz.z});
      }
  const Box3 fit = minimal_box(points);
  EXPECT_NEAR(fit.yaw_deg, truth.yaw_deg, 0.1);
  EXPECT_NEAR(fit.size.x, truth.size.x, 1e-3);
  EXPECT_NEAR(fit.size.y, truth.size.y, 1e-9);
  EXPECT_NEAR(fit.size.z, truth.size.z, 1e-3);
  EXPECT_NEAR((fit.center - truth.center).norm(), 0.0, 1e-3);
}

TEST(BoxFit, DropsStrayDepthsButKeepsAContinuousSurface) {
  std::vector<Vec3> points;
  for (int i = 0; i < 400; ++i) points.push_back({0.001 * i, 0.0, 2.0 + 0.001 * i});
  EXPECT_EQ(drop_range_outliers(points).size(), points.size());
  points.push_back({0.1, 0.0, 6.0});  // a pixel that saw through to the wall behind
  points.push_back({0.1, 0.0, 0.3});  // and one in front
  const std::vector<Vec3> kept = drop_range_outliers(points);
  EXPECT_EQ(kept.size(), 400u);
  const Box3 box = fit_instance_box(points);
  EXPECT_LT(box.size.z + box.size.x, 1.0);
}

// ---------------------------------------------------------------------------------------
// Oracle mode
// ---------------------------------------------------------------------------------------

struct OracleCase {
  int pitch_deg;
  double distance_m;
};

TEST(OraclePerception, BoxesOfFullyVisibleBoxesMatchTheTrueBoxes) {
  const Perception perception(oracle_spec());
  const std::vector<OracleCase> views = {{0, 2.5},  {0, 2.8},  {30, 1.2}, {30, 2.0},
                                         {30, 2.6}, {60, 1.0}, {60, 1.6}};
  const std::vector<Pose> poses = {{{1.0, -2.0}, 0, 0}, {{-0.5, 3.0}, 90, 0}, {{2.0, 2.0}, 210, 0}};
  const std::vector<double> yaws = {0.0, 20.0, -30.0, 65.0, 110.0, 160.0};
  const std::vector<double> lateral = {0.0, -0.4, 0.5};
  const Vec3 size{1.0, 0.75, 0.8};
  int checked = 0;
  double worst_center_m = 0, worst_size_fraction = 0;
  for (size_t vi = 0; vi < views.size(); ++vi)
    for (size_t yi = 0; yi < yaws.size(); ++yi) {
      SyntheticCamera cam;
      cam.pose = poses[(vi + yi) % poses.size()];
      cam.pose.horizon_deg = views[vi].pitch_deg;
      const Vec3 center{lateral[(vi * 2 + yi) % lateral.size()], size.y / 2 - cam.height_m,
                        views[vi].distance_m};
      SyntheticScene scene;
      scene.boxes.push_back(box_in_level_frame(cam, 7, "Dresser", center, size, yaws[yi]));
      const Observation obs = render_observation(scene, cam);
      const std::string where = "pitch " + std::to_string(views[vi].pitch_deg) + " distance " +
                                std::to_string(views[vi].distance_m) + " yaw " +
                                std::to_string(yaws[yi]);
      const std::vector<Detection> detections = perception.detect(obs, 0);
      ASSERT_EQ(detections.size(), 1u) << where;
      const Detection& d = detections[0];
      // fully visible: it touches no image border
      ASSERT_GT(d.box.x0, 0) << where;
      ASSERT_GT(d.box.y0, 0) << where;
      ASSERT_LT(d.box.x1, cam.width) << where;
      ASSERT_LT(d.box.y1, cam.height) << where;

      const Box3 truth = canonical_box({center, size, yaws[yi]});
      EXPECT_LT((d.box3d.center - truth.center).norm(), 0.05) << where;
      EXPECT_NEAR(d.box3d.size.x, truth.size.x, 0.1 * truth.size.x) << where;
      EXPECT_NEAR(d.box3d.size.y, truth.size.y, 0.1 * truth.size.y) << where;
      EXPECT_NEAR(d.box3d.size.z, truth.size.z, 0.1 * truth.size.z) << where;
      EXPECT_NEAR(d.box3d.yaw_deg, truth.yaw_deg, 3.0) << where;
      EXPECT_NEAR(d.distance_m, std::hypot(truth.center.x, truth.center.z), 0.05) << where;
      EXPECT_NEAR(d.bearing_deg, rad_to_deg(std::atan2(truth.center.x, truth.center.z)), 1.5)
          << where;
      EXPECT_EQ(d.category, "Dresser");
      EXPECT_EQ(d.box, pixels_box(*obs.frame, 7)) << where;
      EXPECT_FALSE(d.category_confused);
      worst_center_m = std::max(worst_center_m, (d.box3d.center - truth.center).norm());
      for (double fraction : {d.box3d.size.x / truth.size.x, d.box3d.size.y / truth.size.y,
                              d.box3d.size.z / truth.size.z})
        worst_size_fraction = std::max(worst_size_fraction, std::abs(fraction - 1));
      ++checked;
    }
  EXPECT_EQ(checked, 42);
  std::printf("  %d views: worst centre error %.3f m, worst size error %.1f %%\n", checked,
              worst_center_m, 100 * worst_size_fraction);
}

TEST(OraclePerception, PartlyOccludedObjectGetsTheTightBoxOfItsVisiblePixels) {
  const Perception perception(oracle_spec());
  SyntheticCamera cam;
  cam.pose = {{0.0, 0.0}, 0, 30};
  SyntheticScene scene;
  scene.boxes.push_back(
      box_in_level_frame(cam, 3, "Sofa", {0.0, 0.4 - cam.height_m, 3.0}, {1.6, 0.8, 0.8}));
  const Observation alone = render_observation(scene, cam);
  scene.boxes.push_back(
      box_in_level_frame(cam, 4, "Fridge", {-0.45, 0.7 - cam.height_m, 1.8}, {0.5, 1.4, 0.5}));
  const Observation occluded = render_observation(scene, cam);

  const auto full = perception.detect(alone, 0);
  const auto part = perception.detect(occluded, 0);
  ASSERT_EQ(full.size(), 1u);
  ASSERT_EQ(part.size(), 2u);
  const Detection* sofa = find_detection(part, 3);
  ASSERT_NE(sofa, nullptr);
  EXPECT_EQ(sofa->box, pixels_box(*occluded.frame, 3));
  // the fridge hides the sofa's left end, so its box starts well right of the full box
  EXPECT_GT(sofa->box.x0, full[0].box.x0 + 10);
  EXPECT_EQ(sofa->box.x1, full[0].box.x1);
  EXPECT_LT(sofa->pixels, full[0].pixels);
  // and every pixel counted is inside its box
  EXPECT_LE(sofa->pixels, sofa->box.area());
  ASSERT_NE(find_detection(part, 4), nullptr);
  EXPECT_EQ(find_detection(part, 4)->category, "Fridge");
}

TEST(OraclePerception, DetectsObjectsDoorsAndWindowsButNotWallsOrFloors) {
  const Perception perception(oracle_spec());
  SyntheticCamera cam;
  cam.pose = {{0.0, 0.0}, 0, 0};
  SyntheticScene scene;
  const double floor_y = -cam.height_m;
  scene.boxes.push_back(box_in_level_frame(cam, 0x300001, "", {0.0, floor_y + 1.25, 4.0},
                                           {8.0, 2.5, 0.1}, 0, InstanceKind::Wall));
  scene.boxes.push_back(box_in_level_frame(cam, 0x100000, "Doorway", {-1.2, floor_y + 1.0, 3.94},
                                           {0.9, 2.0, 0.04}, 0, InstanceKind::Door));
  scene.boxes.push_back(box_in_level_frame(cam, 0x200000, "Window", {1.2, floor_y + 1.5, 3.94},
                                           {0.8, 0.8, 0.04}, 0, InstanceKind::Window));
  scene.boxes.push_back(
      box_in_level_frame(cam, 12, "Television", {0.0, floor_y + 0.3, 3.0}, {0.6, 0.6, 0.5}));
  const Observation obs = render_observation(scene, cam);
  const auto detections = perception.detect(obs, 0);
  std::map<uint32_t, std::string> got;
  for (const Detection& d : detections) got[d.instance_id] = d.category;
  const std::map<uint32_t, std::string> want = {
      {12, "Television"}, {0x100000, "Doorway"}, {0x200000, "Window"}};
  EXPECT_EQ(got, want);
  // ascending id order
  for (size_t i = 1; i < detections.size(); ++i)
    EXPECT_LT(detections[i - 1].instance_id, detections[i].instance_id);
}

TEST(OraclePerception, UnlabelledIdsAndAMissingFrameGiveNothing) {
  const Perception perception(oracle_spec());
  SyntheticCamera cam;
  SyntheticScene scene;
  scene.boxes.push_back(
      box_in_level_frame(cam, 5, "Box", {0.0, 0.3 - cam.height_m, 2.5}, {0.5, 0.6, 0.5}));
  Observation obs = render_observation(scene, cam);
  ASSERT_EQ(perception.detect(obs, 0).size(), 1u);
  obs.labels.erase(std::remove_if(obs.labels.begin(), obs.labels.end(),
                                  [](const InstanceLabel& l) { return l.id == 5; }),
                   obs.labels.end());
  EXPECT_TRUE(perception.detect(obs, 0).empty());
  obs.frame = nullptr;
  EXPECT_TRUE(perception.detect(obs, 0).empty());
}

TEST(OraclePerception, MismatchedBuffersAreAProgrammerError) {
  const Perception perception(oracle_spec());
  auto frame = std::make_shared<Frame>();
  frame->width = 4;
  frame->height = 4;
  frame->depth_m.assign(10, 1.0f);
  frame->ids.assign(16, 1);
  Observation obs;
  obs.frame = frame;
  obs.labels.push_back({1, InstanceKind::Object, "Mug", "Mug|1"});
  EXPECT_THROW(perception.detect(obs, 0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// Spec and modes
// ---------------------------------------------------------------------------------------

TEST(PerceptionSpec, DefaultsAreNoisyAndValid) {
  const PerceptionSpec spec;  // the fitted rates themselves: tests/sim/noisy_fit_test.cpp
  EXPECT_EQ(spec.mode, PerceptionSpec::Mode::Noisy);
  EXPECT_EQ(spec.min_pixels, 50);
  EXPECT_TRUE(validate(spec));
}

TEST(PerceptionSpec, ValidationNamesTheBadField) {
  PerceptionSpec spec;
  spec.far_miss_probability = 1.5;
  Status s = validate(spec);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().where, "perception.far_miss_probability");
  spec = {};
  spec.center_noise_fraction = -0.1;
  EXPECT_EQ(validate(spec).error().where, "perception.center_noise_fraction");
  spec = {};
  spec.confusion_probability = std::nan("");
  EXPECT_EQ(validate(spec).error().where, "perception.confusion_probability");
  spec = {};
  spec.miss_probability_medium = -0.1;
  EXPECT_EQ(validate(spec).error().where, "perception.miss_probability_medium");
  spec = {};
  spec.miss_persistence = 1.0;
  EXPECT_EQ(validate(spec).error().where, "perception.miss_persistence");
  spec = {};
  spec.false_positives_per_frame = -1;
  EXPECT_EQ(validate(spec).error().where, "perception.false_positives_per_frame");
  spec = {};
  spec.box_noise_fraction = INFINITY;
  EXPECT_EQ(validate(spec).error().where, "perception.box_noise_fraction");
  spec = {};
  spec.min_pixels = -1;
  auto created = Perception::create(spec);
  ASSERT_FALSE(created);
  EXPECT_EQ(created.error().where, "perception.min_pixels");
  EXPECT_THROW(Perception{spec}, std::invalid_argument);
}

TEST(PerceptionSpec, ModesParseByName) {
  EXPECT_EQ(*parse_perception_mode("oracle"), PerceptionSpec::Mode::Oracle);
  EXPECT_EQ(*parse_perception_mode("noisy"), PerceptionSpec::Mode::Noisy);
  auto bad = parse_perception_mode("perfect");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().what.find("oracle, noisy or learned"), std::string::npos);
  EXPECT_EQ(perception_mode_name(PerceptionSpec::Mode::Oracle), "oracle");
}

// ---------------------------------------------------------------------------------------
// Noisy mode
// ---------------------------------------------------------------------------------------

TEST(NoiseModel, ConfusesOnlyWithOtherNonStructureCategoriesOfSimilarSize) {
  const CategoryTable& table = CategoryTable::builtin();
  const NoiseModel model(PerceptionSpec{}, table);
  for (const Category& c : table.all()) {
    const auto options = model.confusable_with(c.name, c.typical_size_m);
    ASSERT_EQ(options.size(), 3u) << c.name;
    for (const std::string& o : options) {
      EXPECT_NE(o, c.name);
      ASSERT_NE(table.find(o), nullptr) << o;
      EXPECT_NE(table.find(o)->placement, Placement::Structure) << c.name << " -> " << o;
    }
  }
  // sizes decide: a small thing is never taken for furniture, nor the other way round
  const auto volume = [&](const std::string& name) {
    const Vec3 s = table.find(name)->typical_size_m;
    return s.x * s.y * s.z;
  };
  for (const char* name : {"Mug", "Bed", "Television", "Sofa", "Vase"})
    for (const std::string& o : model.confusable_with(name, {}))
      EXPECT_LT(std::abs(std::log(volume(o) / volume(name))), std::log(5.0)) << name << " -> " << o;
  // shape counts, not only volume: a pencil is taken for a pen
  const auto pencil = model.confusable_with("Pencil", {});
  EXPECT_NE(std::find(pencil.begin(), pencil.end(), "Pen"), pencil.end());
  // a name the table does not know is compared by its box
  const auto unknown = model.confusable_with("Spaceship", table.find("Bed")->typical_size_m);
  EXPECT_NE(std::find(unknown.begin(), unknown.end(), "Bed"), unknown.end());
}

// A few views of a room of boxes: near ones, far ones (beyond 4 m) and tiny ones.
std::vector<Observation> statistics_views() {
  std::vector<Observation> views;
  for (int k = 0; k < 3; ++k) {
    SyntheticCamera cam;
    cam.width = cam.height = 160;
    cam.pose = {{0.3 * k, -0.2 * k}, 30 * k, k == 2 ? 30 : 0};
    SyntheticScene scene;
    const double floor_y = -cam.height_m;
    uint32_t id = 1;
    for (double x : {-1.2, 0.0, 1.2})  // near, big
      scene.boxes.push_back(box_in_level_frame(
          cam, id++, "Dresser", {x, floor_y + 0.4, 2.6 + 0.3 * k}, {0.8, 0.8, 0.5}, 15.0 * k));
    for (double x : {-3.0, -1.0, 1.0, 3.0})  // far, still big in the frame
      scene.boxes.push_back(
          box_in_level_frame(cam, id++, "Fridge", {x, floor_y + 0.9, 6.0}, {0.8, 1.8, 0.7}, 0));
    for (double x : {-0.6, 0.6})  // tiny, on the floor in front
      scene.boxes.push_back(
          box_in_level_frame(cam, id++, "Pencil", {x, floor_y + 0.02, 2.0}, {0.06, 0.04, 0.06}, 0));
    views.push_back(render_observation(scene, cam));
  }
  return views;
}

struct NoiseStats {
  long small_seen = 0, small_total = 0;  // oracle pixels < min_pixels
  long near_missed = 0, near_total = 0;  // >= min_pixels, within far_m
  long far_missed = 0, far_total = 0;    // >= min_pixels, beyond far_m
  long both_far_missed = 0, pairs = 0;   // two far objects of one frame missed together
  long confused = 0, kept = 0;
  long bad_confusions = 0;                           // confused into a category not allowed
  double sum[3] = {0, 0, 0}, sum_sq[3] = {0, 0, 0};  // centre error / distance per axis
  long distance_mismatches = 0;
};

NoiseStats measure(const PerceptionSpec& spec, int frames) {
  const Perception noisy(spec);
  PerceptionSpec exact_spec = spec;
  exact_spec.mode = PerceptionSpec::Mode::Oracle;
  const Perception oracle(exact_spec);
  const NoiseModel model(spec, CategoryTable::builtin());
  const std::vector<Observation> views = statistics_views();
  std::vector<std::vector<Detection>> exact;
  for (const Observation& v : views) exact.push_back(oracle.detect(v, 0));

  NoiseStats s;
  for (int key = 0; key < frames; ++key) {
    const size_t view = size_t(key) % views.size();
    const std::vector<Detection> got = noisy.detect(views[view], 0xABCDEF00ull ^ uint64_t(key));
    std::vector<bool> far_missed;
    for (const Detection& e : exact[view]) {
      const Detection* n = find_detection(got, e.instance_id);
      if (e.pixels < spec.min_pixels) {
        ++s.small_total;
        s.small_seen += n != nullptr;
        continue;
      }
      if (e.distance_m > spec.far_m) {
        ++s.far_total;
        s.far_missed += n == nullptr;
        far_missed.push_back(n == nullptr);
      } else {
        ++s.near_total;
        s.near_missed += n == nullptr;
      }
      if (!n) continue;
      ++s.kept;
      const Vec3 err = (n->box3d.center - e.box3d.center) * (1.0 / e.distance_m);
      const double axes[3] = {err.x, err.y, err.z};
      for (int a = 0; a < 3; ++a) s.sum[a] += axes[a], s.sum_sq[a] += axes[a] * axes[a];
      if (std::abs(n->distance_m - horizontal_distance_m(n->box3d.center)) > 1e-12 ||
          std::abs(n->bearing_deg - bearing_deg_of(n->box3d.center)) > 1e-9)
        ++s.distance_mismatches;
      if (n->category != e.category) {
        ++s.confused;
        const auto allowed = model.confusable_with(e.category, e.box3d.size);
        if (!n->category_confused ||
            std::find(allowed.begin(), allowed.end(), n->category) == allowed.end())
          ++s.bad_confusions;
      } else if (n->category_confused) {
        ++s.bad_confusions;
      }
    }
    for (size_t i = 0; i + 1 < far_missed.size(); i += 2) {
      ++s.pairs;
      s.both_far_missed += far_missed[i] && far_missed[i + 1];
    }
  }
  return s;
}

// |observed - expected| within `sigmas` binomial standard errors
void expect_rate(long hits, long total, double p, const char* what, double sigmas = 4.5) {
  ASSERT_GT(total, 0) << what;
  const double rate = double(hits) / double(total);
  const double se = std::sqrt(p * (1 - p) / double(total));
  EXPECT_NEAR(rate, p, sigmas * se + 1e-12) << what << ": " << hits << "/" << total;
  std::printf("  %-22s %.4f (configured %.4f, n=%ld)\n", what, rate, p, total);
}

void expect_matches(const PerceptionSpec& spec, const NoiseStats& s) {
  EXPECT_EQ(s.small_seen, 0) << "instances under min_pixels must always be missed";
  EXPECT_GT(s.small_total, 0);
  EXPECT_EQ(s.near_missed, 0) << "big, near instances are never missed";
  EXPECT_GT(s.near_total, 0);
  expect_rate(s.far_missed, s.far_total, spec.far_miss_probability, "far miss rate");
  const double p = spec.far_miss_probability;
  expect_rate(s.both_far_missed, s.pairs, p * p, "joint far miss rate");
  expect_rate(s.confused, s.kept, spec.confusion_probability, "confusion rate");
  EXPECT_EQ(s.bad_confusions, 0);
  EXPECT_EQ(s.distance_mismatches, 0);
  for (int a = 0; a < 3; ++a) {
    const double n = double(s.kept);
    const double mean = s.sum[a] / n;
    const double sd = std::sqrt(s.sum_sq[a] / n - mean * mean);
    const double sigma = spec.center_noise_fraction;
    EXPECT_NEAR(mean, 0.0, 4.5 * sigma / std::sqrt(n)) << "axis " << a;
    // the standard error of a sample standard deviation is sigma / sqrt(2n)
    EXPECT_NEAR(sd, sigma, 4.5 * sigma / std::sqrt(2 * n)) << "axis " << a;
    std::printf("  centre noise sd axis %c %.5f (configured %.5f, n=%ld)\n", "xyz"[a], sd, sigma,
                s.kept);
  }
}

TEST(NoisyPerception, SameSeedAndKeyGiveIdenticalDetections) {
  const std::vector<Observation> views = statistics_views();
  PerceptionSpec spec;  // the fitted defaults: every mechanism at work
  spec.seed = 42;
  spec.confusion_probability = 0.3;  // so categories take part in the comparison too
  const Perception a(spec), b(spec);
  const auto same = [](const std::vector<Detection>& x, const std::vector<Detection>& y) {
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i) {
      const Detection &p = x[i], &q = y[i];
      if (p.instance_id != q.instance_id || p.category != q.category || !(p.box == q.box) ||
          p.pixels != q.pixels || !(p.box3d.center == q.box3d.center) ||
          !(p.box3d.size == q.box3d.size) || p.box3d.yaw_deg != q.box3d.yaw_deg ||
          p.distance_m != q.distance_m || p.bearing_deg != q.bearing_deg ||
          p.category_confused != q.category_confused)
        return false;
    }
    return true;
  };
  int differing_keys = 0, differing_seeds = 0;
  PerceptionSpec other_seed = spec;
  other_seed.seed = 43;
  const Perception c(other_seed);
  for (uint64_t key = 0; key < 20; ++key) {
    const Observation& v = views[key % views.size()];
    EXPECT_TRUE(same(a.detect(v, key), b.detect(v, key))) << key;
    EXPECT_TRUE(same(a.detect(v, key), a.detect(v, key))) << key;
    differing_keys += !same(a.detect(v, key), a.detect(v, key + 3));
    differing_seeds += !same(a.detect(v, key), c.detect(v, key));
  }
  EXPECT_EQ(differing_keys, 20);
  EXPECT_EQ(differing_seeds, 20);
}

TEST(NoisyPerception, AnInstancesFateDoesNotDependOnWhatElseIsInView) {
  const std::vector<Observation> views = statistics_views();
  PerceptionSpec spec = design_spec();
  spec.box_noise_fraction = 0.05;
  spec.miss_probability_medium = 0.3;
  spec.miss_persistence = 0.5;
  const Perception perception(spec);
  Observation fewer = views[0];
  // drop one label: that instance disappears, the others must be untouched
  const uint32_t dropped = fewer.labels.front().id;
  fewer.labels.erase(fewer.labels.begin());
  for (uint64_t key = 0; key < 50; ++key) {
    const auto all = perception.detect(views[0], key);
    const auto rest = perception.detect(fewer, key);
    for (const Detection& d : all) {
      const Detection* r = find_detection(rest, d.instance_id);
      if (d.instance_id == dropped) {
        EXPECT_EQ(r, nullptr);
        continue;
      }
      ASSERT_NE(r, nullptr) << key;
      EXPECT_EQ(r->box3d.center, d.box3d.center);
      EXPECT_EQ(r->category, d.category);
    }
  }
}

TEST(NoisyPerception, DesignRatesMatchOverManyFrames) {
  const PerceptionSpec spec = design_spec();
  std::printf("DESIGN.md's rates, 3000 frames:\n");
  expect_matches(spec, measure(spec, 3000));
}

TEST(NoisyPerception, ConfiguredRatesAreTheOnesApplied) {
  PerceptionSpec spec = design_spec();
  spec.seed = 7;
  spec.min_pixels = 400;
  spec.far_m = 3.5;
  spec.far_miss_probability = 0.5;
  spec.center_noise_fraction = 0.1;
  spec.confusion_probability = 0.25;
  std::printf("configured, 2000 frames:\n");
  expect_matches(spec, measure(spec, 2000));
}

TEST(NoisyPerception, ZeroRatesGiveTheOracleAboveTheSizeThreshold) {
  PerceptionSpec spec = design_spec();
  spec.far_miss_probability = 0;
  spec.center_noise_fraction = 0;
  spec.confusion_probability = 0;
  const Perception noisy(spec);
  const std::vector<Observation> views = statistics_views();
  const auto exact = oracle_detections(views[1]);
  const auto got = noisy.detect(views[1], 99);
  size_t big = 0;
  for (const Detection& e : exact) {
    const Detection* n = find_detection(got, e.instance_id);
    if (e.pixels < spec.min_pixels) {
      EXPECT_EQ(n, nullptr);
      continue;
    }
    ++big;
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(n->box3d.center, e.box3d.center);
    EXPECT_EQ(n->category, e.category);
  }
  EXPECT_EQ(got.size(), big);
}

// Misses by visible size, each bin at its own rate, and nothing else.
TEST(NoisyPerception, MissesBySizeFollowTheirBins) {
  PerceptionSpec spec = design_spec();
  spec.far_miss_probability = 0;
  spec.confusion_probability = 0;
  spec.miss_probability_small = 0.6;
  spec.miss_probability_medium = 0.3;
  spec.miss_probability_large = 0.1;
  const Perception noisy(spec);
  // statistics_views() and, for the other bins, a view of a big near box and small ones
  std::vector<Observation> views = statistics_views();
  SyntheticCamera cam;
  cam.width = cam.height = 160;
  SyntheticScene scene;
  const double floor_y = -cam.height_m;
  scene.boxes.push_back(
      box_in_level_frame(cam, 1, "Bed", {0.0, floor_y + 0.3, 2.2}, {1.6, 0.6, 1.0}, 0));
  for (double x : {-1.0, 1.0})
    scene.boxes.push_back(box_in_level_frame(cam, x < 0 ? 2 : 3, "Box", {x, floor_y + 0.15, 2.4},
                                             {0.3, 0.3, 0.3}, 0));
  views.push_back(render_observation(scene, cam));
  long missed[3] = {0, 0, 0}, total[3] = {0, 0, 0};
  for (int key = 0; key < 1500; ++key) {
    const Observation& v = views[size_t(key) % views.size()];
    const auto got = noisy.detect(v, uint64_t(key) * 7919);
    for (const Detection& e : oracle_detections(v)) {
      if (e.pixels < spec.min_pixels) continue;
      const int bin = e.pixels < 200 ? 0 : e.pixels < 1000 ? 1 : 2;
      ++total[bin];
      missed[bin] += find_detection(got, e.instance_id) == nullptr;
    }
  }
  const double p[3] = {0.6, 0.3, 0.1};
  int bins = 0;
  for (int b = 0; b < 3; ++b)
    if (total[b] > 300) {
      ++bins;
      expect_rate(missed[b], total[b], p[b], "miss rate of a size bin");
    }
  EXPECT_EQ(bins, 3) << "the views must hold objects of every size bin: " << total[0] << ", "
                     << total[1] << ", " << total[2];
}

// Along one sequence an instance missed at a step is missed at the next more often than on
// average: with p = 0.5 and latent correlation r, P(miss | miss) = 1/2 + asin(r) / pi.
TEST(NoisyPerception, MissesPersistAlongASequenceAndNotAcrossThem) {
  const std::vector<Observation> views = statistics_views();
  for (double persistence : {0.0, 0.8}) {
    PerceptionSpec spec = design_spec();
    spec.far_miss_probability = 0;
    spec.miss_probability_small = spec.miss_probability_medium = spec.miss_probability_large = 0.5;
    spec.miss_persistence = persistence;
    const Perception noisy(spec);
    long missed_first = 0, missed_both = 0, across_first = 0, across_both = 0;
    for (uint64_t sequence = 0; sequence < 60; ++sequence) {
      Observation v = views[sequence % views.size()];
      std::map<uint32_t, bool> before, other_before;
      for (int step = 0; step < 30; ++step) {
        v.step = step;
        const auto got = noisy.perceive(v, sequence * 1000 + uint64_t(step), sequence).detections;
        // the same step of the next sequence: independent of this one
        const auto other =
            noisy.perceive(v, sequence * 1000 + uint64_t(step), sequence + 1000).detections;
        for (const Detection& e : oracle_detections(v)) {
          if (e.pixels < spec.min_pixels) continue;
          const bool miss = find_detection(got, e.instance_id) == nullptr;
          const bool other_miss = find_detection(other, e.instance_id) == nullptr;
          if (step > 0 && before[e.instance_id]) {
            ++missed_first;
            missed_both += miss;
          }
          if (miss) {
            ++across_first;
            across_both += other_miss;
          }
          before[e.instance_id] = miss;
        }
      }
    }
    const double a = persistence;
    const double lag_one =
        a == 0 ? 0 : a * (1 - std::pow(a, 46)) / (1 - std::pow(a, 48));  // 24 steps of memory
    const double expected = 0.5 + std::asin(lag_one) / M_PI;
    std::printf("persistence %.1f:\n", persistence);
    expect_rate(missed_both, missed_first, expected, "miss after a miss");
    expect_rate(across_both, across_first, 0.5, "miss in another sequence");
  }
}

// Invented objects: a Poisson count per frame with the configured mean, boxes inside the
// frame, categories that objects have, no instance id, and 3D where the box is.
TEST(NoisyPerception, InventedObjectsArePoissonWithTheConfiguredMean) {
  PerceptionSpec spec = design_spec();
  spec.far_miss_probability = 0;
  spec.false_positives_per_frame = 1.5;
  const Perception noisy(spec);
  const std::vector<Observation> views = statistics_views();
  const CategoryTable& table = CategoryTable::builtin();
  const int frames = 3000;
  double sum = 0, sum_sq = 0;
  for (int key = 0; key < frames; ++key) {
    const Observation& v = views[size_t(key) % views.size()];
    int invented = 0;
    for (const Detection& d : noisy.detect(v, uint64_t(key))) {
      if (d.instance_id != 0) continue;
      ++invented;
      EXPECT_GE(d.box.x0, 0);
      EXPECT_GE(d.box.y0, 0);
      EXPECT_LE(d.box.x1, v.frame->width);
      EXPECT_LE(d.box.y1, v.frame->height);
      EXPECT_FALSE(d.box.empty());
      const Category* c = table.find(d.category);
      ASSERT_NE(c, nullptr) << d.category;
      EXPECT_NE(c->placement, Placement::Structure) << d.category;
      EXPECT_GT(d.box3d.center.z, 0.0);  // in front of the camera
      EXPECT_NEAR(d.distance_m, horizontal_distance_m(d.box3d.center), 1e-12);
    }
    sum += invented;
    sum_sq += double(invented) * invented;
  }
  const double mean = sum / frames, variance = sum_sq / frames - mean * mean;
  std::printf("invented per frame: mean %.3f, variance %.3f (configured 1.5)\n", mean, variance);
  EXPECT_NEAR(mean, 1.5, 4.5 * std::sqrt(1.5 / frames));
  EXPECT_NEAR(variance, 1.5, 0.25);  // a Poisson count's variance is its mean
}

// Box noise: each edge moves by box_noise_fraction x the box's side (objects clear of the
// frame's border, where clamping does not act).
TEST(NoisyPerception, BoxEdgesMoveByTheConfiguredFraction) {
  PerceptionSpec spec = design_spec();
  spec.far_miss_probability = 0;
  spec.confusion_probability = 0;
  spec.box_noise_fraction = 0.08;
  const Perception noisy(spec);
  const std::vector<Observation> views = statistics_views();
  double sum_sq = 0;
  long n = 0;
  for (int key = 0; key < 800; ++key) {
    const Observation& v = views[size_t(key) % views.size()];
    const auto got = noisy.detect(v, uint64_t(key));
    for (const Detection& e : oracle_detections(v)) {
      const int w = e.box.x1 - e.box.x0, h = e.box.y1 - e.box.y0;
      if (e.pixels < spec.min_pixels || w < 20 || h < 20 || e.box.x0 < w / 2 || e.box.y0 < h / 2 ||
          e.box.x1 > v.frame->width - w / 2 || e.box.y1 > v.frame->height - h / 2)
        continue;
      const Detection* d = find_detection(got, e.instance_id);
      ASSERT_NE(d, nullptr);
      for (double moved : {double(d->box.x0 - e.box.x0) / w, double(d->box.x1 - e.box.x1) / w,
                           double(d->box.y0 - e.box.y0) / h, double(d->box.y1 - e.box.y1) / h})
        sum_sq += moved * moved, ++n;
    }
  }
  ASSERT_GT(n, 400) << "the views need objects clear of the border";
  const double sd = std::sqrt(sum_sq / double(n));
  std::printf("box edge noise sd %.4f (configured 0.08, n=%ld)\n", sd, n);
  EXPECT_NEAR(sd, 0.08, 0.01);  // rounding to whole pixels adds a little
}

}  // namespace
}  // namespace cogddn::core
