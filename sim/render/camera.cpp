#include "sim/render/camera.h"

#include <cmath>

namespace cogddn::sim {

using core::Vec3;

CameraAxes camera_axes(const core::Pose& pose, double camera_height_m) {
  const double yaw = core::deg_to_rad(pose.yaw_deg), pitch = core::deg_to_rad(pose.horizon_deg);
  CameraAxes a;
  a.eye = {pose.position.x, camera_height_m, pose.position.z};
  a.forward = {std::sin(yaw) * std::cos(pitch), -std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
  // Unity's right-hand side of a yaw: local +x turned the way Object::footprint turns it.
  a.right = {std::cos(yaw), 0.0, -std::sin(yaw)};
  // Left-handed frame: up = forward x right.
  a.up = a.forward.cross(a.right);
  return a;
}

Mat4 view_matrix(const core::Pose& pose, double camera_height_m) {
  const CameraAxes u = camera_axes(pose, camera_height_m);
  const Vec3 eye = unity_to_gl(u.eye), f = unity_to_gl(u.forward), r = unity_to_gl(u.right),
             up = unity_to_gl(u.up);
  Mat4 m{};
  // rows: right, up, -forward
  const Vec3 rows[3] = {r, up, f * -1.0};
  for (int i = 0; i < 3; ++i) {
    m[0 * 4 + i] = float(rows[i].x);
    m[1 * 4 + i] = float(rows[i].y);
    m[2 * 4 + i] = float(rows[i].z);
    m[3 * 4 + i] = float(-rows[i].dot(eye));
  }
  m[15] = 1.0f;
  return m;
}

Mat4 projection_matrix(const CameraSpec& camera, bool rows_top_down) {
  const double t = 1.0 / std::tan(core::deg_to_rad(camera.fov_deg) * 0.5);
  const double aspect = double(camera.width) / double(camera.height);
  const double n = camera.near_m, f = camera.far_m;
  Mat4 m{};
  m[0] = float(t / aspect);
  m[5] = float(rows_top_down ? -t : t);
  m[10] = float(-(f + n) / (f - n));
  m[11] = -1.0f;
  m[14] = float(-2.0 * f * n / (f - n));
  return m;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += double(a[k * 4 + r]) * double(b[c * 4 + k]);
      m[c * 4 + r] = float(s);
    }
  return m;
}

core::Vec3 pixel_to_world(const CameraSpec& camera, const core::Pose& pose, double col, double row,
                          double depth_m) {
  const CameraAxes a = camera_axes(pose, camera.camera_height_m);
  const double focal_px = 0.5 * camera.height / std::tan(core::deg_to_rad(camera.fov_deg) * 0.5);
  const double dx = (col - 0.5 * camera.width) / focal_px;
  const double dy = (0.5 * camera.height - row) / focal_px;
  return a.eye + (a.forward + a.right * dx + a.up * dy) * depth_m;
}

double horizontal_half_angle_rad(const CameraSpec& camera, int horizon_deg) {
  const double ty = std::tan(core::deg_to_rad(camera.fov_deg) * 0.5);
  const double tx = ty * double(camera.width) / double(camera.height);
  const double pitch = core::deg_to_rad(horizon_deg);
  double widest = 0;
  for (double sy : {-1.0, 1.0}) {
    // A corner ray (tx, sy*ty, 1) in camera space, pitched: its horizontal forward part.
    const double ahead = std::cos(pitch) - sy * ty * std::sin(pitch);
    if (ahead <= 1e-6) return core::kPi;
    widest = std::max(widest, std::atan2(tx, ahead));
  }
  return widest;
}

}  // namespace cogddn::sim
