// Small value types for the top-down plane, 3D points and image boxes.
// World frame: ProcTHOR's (Unity) axes, y up, metres; the top-down plane is (x, z).
// Yaw is in degrees, 0 faces +z and 90 faces +x (clockwise seen from above).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace cogddn::core {

constexpr double kPi = std::numbers::pi;
constexpr double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

// A point or direction in the top-down plane.
struct Vec2 {
  double x = 0, z = 0;

  Vec2 operator+(Vec2 o) const { return {x + o.x, z + o.z}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, z - o.z}; }
  Vec2 operator*(double s) const { return {x * s, z * s}; }
  bool operator==(const Vec2&) const = default;
  double dot(Vec2 o) const { return x * o.x + z * o.z; }
  // z-component of the 3D cross product; > 0 when o is clockwise from this (seen from above)
  double cross(Vec2 o) const { return x * o.z - z * o.x; }
  double norm() const { return std::hypot(x, z); }
};

inline double distance(Vec2 a, Vec2 b) {
  return (a - b).norm();
}

// The unit direction an agent with this yaw faces.
inline Vec2 heading(double yaw_deg) {
  return {std::sin(deg_to_rad(yaw_deg)), std::cos(deg_to_rad(yaw_deg))};
}

// Yaw that faces from `from` towards `to`, in [0, 360).
inline double yaw_towards(Vec2 from, Vec2 to) {
  double deg = rad_to_deg(std::atan2(to.x - from.x, to.z - from.z));
  return deg < 0 ? deg + 360.0 : deg;
}

// Signed smallest difference b - a between two angles, in (-180, 180].
inline double angle_diff_deg(double a, double b) {
  double d = std::fmod(b - a, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}

struct Vec3 {
  double x = 0, y = 0, z = 0;

  Vec3 operator+(Vec3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(Vec3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  bool operator==(const Vec3&) const = default;
  double dot(Vec3 o) const { return x * o.x + y * o.y + z * o.z; }
  // the component formula: (1, 0, 0).cross((0, 1, 0)) == (0, 0, 1) in either handedness
  Vec3 cross(Vec3 o) const { return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x}; }
  double norm() const { return std::sqrt(x * x + y * y + z * z); }
  Vec2 xz() const { return {x, z}; }
};

// The same products on float triples, for mesh data, in float arithmetic.
inline float dot(const std::array<float, 3>& a, const std::array<float, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline std::array<float, 3> cross(const std::array<float, 3>& a, const std::array<float, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// An axis-aligned image box in pixels, half-open: [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool operator==(const PixelBox&) const = default;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long area() const { return empty() ? 0 : long(x1 - x0) * (y1 - y0); }
};

// Intersection over union of two boxes; 0 when either is empty.
inline double iou(const PixelBox& a, const PixelBox& b) {
  PixelBox in{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
              std::min(a.y1, b.y1)};
  long inter = in.area();
  long uni = a.area() + b.area() - inter;
  return uni > 0 ? double(inter) / double(uni) : 0.0;
}

}  // namespace cogddn::core
