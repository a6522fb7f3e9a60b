// A small ray-caster for perception tests: analytic boxes (yawed, gravity-aligned) over an
// infinite floor, rendered into a core::Frame (depth along the optical axis, instance ids)
// with the labels a simulator would give. Written independently of core/perception's
// camera model, so a mistake there cannot cancel against the same mistake here.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/agent/pose.h"
#include "core/common/geometry.h"
#include "core/env/frame.h"

namespace cogddn::test {

inline constexpr uint32_t kSyntheticFloorId = 0x400000;

// A box in the world frame (ProcTHOR's axes, floor at y = 0, yaw clockwise from above).
struct SceneBox {
  uint32_t id = 0;
  core::InstanceKind kind = core::InstanceKind::Object;
  std::string category;
  core::Vec3 center;
  core::Vec3 size;
  double yaw_deg = 0;
};

struct SyntheticScene {
  std::vector<SceneBox> boxes;
  bool floor = true;  // the plane y = 0, everywhere
};

struct SyntheticCamera {
  core::Pose pose;
  double height_m = 1.576;
  int width = 300, height = 300;
  double fov_deg = 90;  // vertical
};

namespace synthetic_detail {

struct Axes {
  core::Vec3 right, up, forward;
};

// The camera's axes in the world: first turn by the yaw, then pitch down by the horizon.
inline Axes camera_axes(const SyntheticCamera& cam) {
  const double yaw = core::deg_to_rad(cam.pose.yaw_deg);
  const double pitch = core::deg_to_rad(cam.pose.horizon_deg);
  const core::Vec3 level_right{std::cos(yaw), 0, -std::sin(yaw)};
  const core::Vec3 level_forward{std::sin(yaw), 0, std::cos(yaw)};
  const core::Vec3 world_up{0, 1, 0};
  return {level_right, world_up * std::cos(pitch) + level_forward * std::sin(pitch),
          level_forward * std::cos(pitch) - world_up * std::sin(pitch)};
}

// Ray parameter of the first hit with a box from outside it; +inf for a miss.
inline double hit_box(const SceneBox& box, core::Vec3 origin, core::Vec3 dir) {
  const double yaw = core::deg_to_rad(box.yaw_deg);
  const core::Vec3 axis_x{std::cos(yaw), 0, -std::sin(yaw)};
  const core::Vec3 axis_z{std::sin(yaw), 0, std::cos(yaw)};
  const core::Vec3 rel = origin - box.center;
  const double o[3] = {rel.dot(axis_x), rel.y, rel.dot(axis_z)};
  const double d[3] = {dir.dot(axis_x), dir.y, dir.dot(axis_z)};
  const double half[3] = {box.size.x / 2, box.size.y / 2, box.size.z / 2};
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > half[i]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t1 = (-half[i] - o[i]) / d[i], t2 = (half[i] - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_near <= 0) return std::numeric_limits<double>::infinity();
  return t_near;
}

inline const char* structure_name(core::InstanceKind kind) {
  switch (kind) {
    case core::InstanceKind::Wall:
      return "Wall";
    case core::InstanceKind::Floor:
      return "Floor";
    case core::InstanceKind::Ceiling:
      return "Ceiling";
    default:
      return "";
  }
}

}  // namespace synthetic_detail

// The camera's frame of the scene and the labels of the ids in it.
inline core::Observation render_observation(const SyntheticScene& scene,
                                            const SyntheticCamera& cam) {
  using synthetic_detail::Axes;
  auto frame = std::make_shared<core::Frame>();
  frame->width = cam.width;
  frame->height = cam.height;
  frame->fov_deg = cam.fov_deg;
  frame->rgb.assign(frame->pixel_count() * 3, 128);
  frame->depth_m.assign(frame->pixel_count(), std::numeric_limits<float>::infinity());
  frame->ids.assign(frame->pixel_count(), 0);

  const Axes axes = synthetic_detail::camera_axes(cam);
  const core::Vec3 origin{cam.pose.position.x, cam.height_m, cam.pose.position.z};
  const double focal_px = 0.5 * cam.height / std::tan(core::deg_to_rad(cam.fov_deg) / 2);
  std::vector<bool> seen(scene.boxes.size(), false);
  bool floor_seen = false;
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      // a ray whose component along the optical axis is 1: its parameter is the depth
      const double right = (u + 0.5 - 0.5 * cam.width) / focal_px;
      const double up = -(v + 0.5 - 0.5 * cam.height) / focal_px;
      const core::Vec3 dir = axes.right * right + axes.up * up + axes.forward;
      double best = std::numeric_limits<double>::infinity();
      int best_box = -1;
      for (size_t i = 0; i < scene.boxes.size(); ++i) {
        const double t = synthetic_detail::hit_box(scene.boxes[i], origin, dir);
        if (t < best) best = t, best_box = int(i);
      }
      bool floor_hit = false;
      if (scene.floor && dir.y < 0) {
        const double t = -origin.y / dir.y;
        if (t < best) best = t, best_box = -1, floor_hit = true;
      }
      if (!std::isfinite(best)) continue;
      const size_t px = size_t(v) * size_t(cam.width) + size_t(u);
      frame->depth_m[px] = float(best);
      if (floor_hit) {
        frame->ids[px] = kSyntheticFloorId;
        floor_seen = true;
      } else {
        frame->ids[px] = scene.boxes[size_t(best_box)].id;
        seen[size_t(best_box)] = true;
      }
    }
  }

  core::Observation obs;
  obs.pose = cam.pose;
  obs.camera_height_m = cam.height_m;
  obs.frame = frame;
  for (size_t i = 0; i < scene.boxes.size(); ++i) {
    if (!seen[i]) continue;
    const SceneBox& b = scene.boxes[i];
    const bool structure = b.kind == core::InstanceKind::Wall ||
                           b.kind == core::InstanceKind::Floor ||
                           b.kind == core::InstanceKind::Ceiling;
    obs.labels.push_back({b.id, b.kind,
                          structure ? synthetic_detail::structure_name(b.kind) : b.category,
                          structure ? "" : b.category + "|" + std::to_string(b.id)});
  }
  if (floor_seen) obs.labels.push_back({kSyntheticFloorId, core::InstanceKind::Floor, "Floor", ""});
  return obs;
}

// A world box placed by its centre, size and yaw in the camera's level frame (x right,
// y up from the camera, z forward; yaw relative to the agent's).
inline SceneBox box_in_level_frame(const SyntheticCamera& cam, uint32_t id, std::string category,
                                   core::Vec3 level_center, core::Vec3 size,
                                   double level_yaw_deg = 0,
                                   core::InstanceKind kind = core::InstanceKind::Object) {
  const double yaw = core::deg_to_rad(cam.pose.yaw_deg);
  const core::Vec2 right{std::cos(yaw), -std::sin(yaw)}, forward{std::sin(yaw), std::cos(yaw)};
  const core::Vec2 xz = cam.pose.position + right * level_center.x + forward * level_center.z;
  return {id,
          kind,
          std::move(category),
          {xz.x, level_center.y + cam.height_m, xz.z},
          size,
          level_yaw_deg + cam.pose.yaw_deg};
}

}  // namespace cogddn::test
