// Oracle perception on frames from the GL renderer (OSMesa, llvmpipe): in a real ProcTHOR
// house with every object drawn as its own bounding box, the boxes perception fits to fully
// visible objects match the house's object boxes in the level camera frame. This checks that
// the renderer and perception agree on depth, rows, handedness and yaw.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "core/perception/box_fit.h"
#include "core/perception/camera_frame.h"
#include "core/perception/perception.h"
#include "sim/house/instance_ids.h"
#include "sim/render/osmesa_context.h"
#include "sim/render/renderer.h"
#include "tests/core/synthetic_frames.h"
#include "tests/sim/box_meshes.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

constexpr double kCameraHeight_m = 1.576;

test::SceneBox as_scene_box(const Object& o) {
  return {0, core::InstanceKind::Object, o.category, o.position, o.size_m, o.yaw_deg()};
}

// Whether one point per pixel can pin the object's box within the tolerances: it is big and
// near enough, its top is below the camera, and that top is seen steeply enough that one
// pixel row spans under a tenth of its depth at its far edge (a row there covers about
// reach^2 / (drop * focal) metres of floor-parallel surface).
bool well_sampled(const Object& o, const core::Pose& pose, double focal_px) {
  const double top_m = o.position.y + o.size_m.y / 2;
  const double drop_m = kCameraHeight_m - top_m;
  const double distance_m = core::distance(o.position.xz(), pose.position);
  const double reach_m = distance_m + 0.5 * std::hypot(o.size_m.x, o.size_m.z);
  const double smallest_m = std::min(o.size_m.x, o.size_m.z);
  return smallest_m >= 0.3 && o.size_m.y >= 0.25 && distance_m <= 3.5 && drop_m >= 0.2 &&
         reach_m * reach_m / (drop_m * focal_px) <= 0.1 * smallest_m;
}

// Every pixel whose ray meets the object's box (cast analytically) shows the object, and that
// region stays off the image border: nothing hides any of it and it is all in view.
bool fully_visible(const core::Frame& frame, const Object& o, const core::Pose& pose, uint32_t id) {
  test::SyntheticCamera cam;
  cam.pose = pose;
  cam.height_m = kCameraHeight_m;
  cam.width = frame.width;
  cam.height = frame.height;
  cam.fov_deg = frame.fov_deg;
  const auto axes = test::synthetic_detail::camera_axes(cam);
  const core::Vec3 origin{pose.position.x, kCameraHeight_m, pose.position.z};
  const double focal_px = frame.focal_px();
  const test::SceneBox box = as_scene_box(o);
  long covered = 0, shown = 0;
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const core::Vec3 dir = axes.right * ((u + 0.5 - 0.5 * frame.width) / focal_px) +
                             axes.up * (-(v + 0.5 - 0.5 * frame.height) / focal_px) + axes.forward;
      if (!std::isfinite(test::synthetic_detail::hit_box(box, origin, dir))) continue;
      if (u == 0 || v == 0 || u == frame.width - 1 || v == frame.height - 1) return false;
      ++covered;
      shown += frame.ids[size_t(v) * size_t(frame.width) + size_t(u)] == id;
    }
  // a pixel or two along the silhouette may round the other way in the rasteriser
  return covered > 0 && double(shown) >= 0.99 * double(covered) - 2;
}

// Standing spots on a grid over the rooms, clear of every object's footprint.
std::vector<core::Vec2> standing_spots(const House& house) {
  std::vector<core::Vec2> spots;
  const auto [lo, hi] = house.bounds();
  for (double x = lo.x + 0.6; x < hi.x - 0.5; x += 1.5)
    for (double z = lo.z + 0.6; z < hi.z - 0.5; z += 1.5) {
      const core::Vec2 p{x, z};
      if (!house.room_at(p)) continue;
      bool clear = true;
      for (const Object& o : house.objects) {
        const double reach = 0.5 * std::hypot(o.size_m.x, o.size_m.z) + 0.4;
        if (core::distance(o.position.xz(), p) < reach) clear = false;
      }
      if (clear) spots.push_back(p);
    }
  return spots;
}

TEST(PerceptionRender, OracleBoxesOfFullyVisibleObjectsMatchTheHousesBoxes) {
  COGDDN_NEEDS_SHARED_DATA();
  const test::BoxMeshes box_meshes;
  const MeshLookup boxes = box_meshes.lookup();
  auto context = OsMesaContext::create();
  ASSERT_TRUE(context.ok()) << context.error().message();
  CameraSpec camera;
  camera.camera_height_m = kCameraHeight_m;

  int checked = 0;
  double worst_center_m = 0, worst_size_fraction = 0;
  std::set<std::string> objects_checked;
  for (const char* file :
       {"houses_20/house_0.json", "houses_20/house_2.json", "houses_20/house_6.json"}) {
    const House house = test::load_shared_house(std::string("zhiyuan-gao_procthor/") + file);
    auto renderer = Renderer::create(house, boxes, *context, camera);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message();
    const std::vector<core::Vec2> spots = standing_spots(house);
    ASSERT_GE(spots.size(), 3u) << file;
    for (const core::Vec2& spot : spots)
      for (int horizon : {0, 30})
        for (int yaw = 0; yaw < 360; yaw += 30) {
          const core::Pose pose{spot, yaw, horizon};
          auto frame = (*renderer)->render(pose);
          ASSERT_TRUE(frame.ok()) << frame.error().message();
          core::Observation obs;
          obs.pose = pose;
          obs.camera_height_m = kCameraHeight_m;
          obs.frame = std::make_shared<core::Frame>(std::move(frame).value());
          obs.labels = (*renderer)->labels(*obs.frame);
          for (const core::Detection& d : core::oracle_detections(obs)) {
            const auto ref = decode_instance_id(d.instance_id);
            if (!ref || ref->kind != core::InstanceKind::Object) continue;
            const Object& o = house.objects[ref->index];
            if (!well_sampled(o, pose, obs.frame->focal_px()) ||
                !fully_visible(*obs.frame, o, pose, d.instance_id))
              continue;
            const core::Box3 truth = core::world_box_to_level({o.position, o.size_m, o.yaw_deg()},
                                                              pose, kCameraHeight_m);
            const std::string where =
                std::string(file) + ": " + o.id + " from " + core::to_string(pose);
            const double center_m = (d.box3d.center - truth.center).norm();
            EXPECT_LT(center_m, 0.05) << where;
            const double sizes[3][2] = {{d.box3d.size.x, truth.size.x},
                                        {d.box3d.size.y, truth.size.y},
                                        {d.box3d.size.z, truth.size.z}};
            for (const auto& s : sizes) {
              EXPECT_NEAR(s[0], s[1], 0.1 * s[1]) << where;
              worst_size_fraction = std::max(worst_size_fraction, std::abs(s[0] - s[1]) / s[1]);
            }
            EXPECT_EQ(d.category, o.category) << where;
            worst_center_m = std::max(worst_center_m, center_m);
            objects_checked.insert(std::string(file) + ":" + o.id);
            ++checked;
          }
        }
  }
  std::printf(
      "  %d fully visible views of %zu objects; worst centre error %.3f m, worst size "
      "error %.1f %%\n",
      checked, objects_checked.size(), worst_center_m, 100 * worst_size_fraction);
  EXPECT_GE(checked, 10);
  EXPECT_GE(objects_checked.size(), 8u);
}

}  // namespace
}  // namespace cogddn::sim
