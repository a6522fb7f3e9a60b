#include "sim/house/house.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cogddn::sim {

double Room::area_m2() const {
  double twice = 0;
  for (size_t i = 0, n = floor_polygon.size(); i < n; ++i) {
    const Vec2 a = floor_polygon[i].xz(), b = floor_polygon[(i + 1) % n].xz();
    twice += a.cross(b);
  }
  return std::abs(twice) * 0.5;
}

bool Room::contains(Vec2 p) const {
  bool inside = false;
  for (size_t i = 0, n = floor_polygon.size(), j = n - 1; i < n; j = i++) {
    const Vec2 a = floor_polygon[i].xz(), b = floor_polygon[j].xz();
    if ((a.z > p.z) != (b.z > p.z) && p.x < (b.x - a.x) * (p.z - a.z) / (b.z - a.z) + a.x)
      inside = !inside;
  }
  return inside;
}

Vec2 Room::centroid() const {
  double twice = 0, cx = 0, cz = 0;
  for (size_t i = 0, n = floor_polygon.size(); i < n; ++i) {
    const Vec2 a = floor_polygon[i].xz(), b = floor_polygon[(i + 1) % n].xz();
    const double c = a.cross(b);
    twice += c;
    cx += (a.x + b.x) * c;
    cz += (a.z + b.z) * c;
  }
  if (std::abs(twice) < 1e-12) return floor_polygon.empty() ? Vec2{} : floor_polygon[0].xz();
  return {cx / (3 * twice), cz / (3 * twice)};
}

double Wall::height_m() const {
  double h = 0;
  for (const Vec3& p : polygon) h = std::max(h, p.y);
  return h;
}

std::vector<Vec2> Object::footprint() const {
  const double c = std::cos(core::deg_to_rad(yaw_deg())), s = std::sin(core::deg_to_rad(yaw_deg()));
  const double hx = size_m.x * 0.5, hz = size_m.z * 0.5;
  std::vector<Vec2> out;
  for (auto [lx, lz] : {std::pair{-hx, -hz}, {hx, -hz}, {hx, hz}, {-hx, hz}}) {
    // Unity's yaw turns +z towards +x: local (lx, lz) maps to (lx c + lz s, -lx s + lz c).
    out.push_back({position.x + lx * c + lz * s, position.z - lx * s + lz * c});
  }
  return out;
}

std::optional<core::Pose> House::agent_start() const {
  if (!metadata.is_object() || !metadata.contains("agent")) return std::nullopt;
  const Json& a = metadata["agent"];
  if (!a.is_object() || !a.contains("position")) return std::nullopt;
  core::Pose p;
  p.position = {a["position"].value("x", 0.0), a["position"].value("z", 0.0)};
  if (a.contains("rotation"))
    p.yaw_deg = core::wrap_yaw(int(std::lround(a["rotation"].value("y", 0.0))));
  p.horizon_deg = int(std::lround(a.value("horizon", 0.0)));
  return p;
}

const Room* House::room_at(Vec2 p) const {
  for (const Room& r : rooms)
    if (r.contains(p)) return &r;
  return nullptr;
}

const Room* House::find_room(const std::string& id) const {
  for (const Room& r : rooms)
    if (r.id == id) return &r;
  return nullptr;
}

const Wall* House::find_wall(const std::string& id) const {
  for (const Wall& w : walls)
    if (w.id == id) return &w;
  return nullptr;
}

std::pair<Vec2, Vec2> House::bounds() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec2 lo{inf, inf}, hi{-inf, -inf};
  for (const Room& r : rooms)
    for (const Vec3& p : r.floor_polygon) {
      lo = {std::min(lo.x, p.x), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.z, p.z)};
    }
  if (rooms.empty()) return {{0, 0}, {0, 0}};
  return {lo, hi};
}

double House::floor_area_m2() const {
  double a = 0;
  for (const Room& r : rooms) a += r.area_m2();
  return a;
}

std::vector<size_t> House::objects_of(const std::vector<std::string>& categories) const {
  std::vector<size_t> out;
  for (size_t i = 0; i < objects.size(); ++i)
    if (!objects[i].enclosed &&
        std::find(categories.begin(), categories.end(), objects[i].category) != categories.end())
      out.push_back(i);
  return out;
}

void mark_enclosed_objects(House& house, const core::CategoryTable& table) {
  constexpr double kBelowTopM = 0.05;
  for (Object& o : house.objects) {
    o.enclosed = false;
    if (o.parent < 0 || size_t(o.parent) >= house.objects.size()) continue;
    const Object& parent = house.objects[size_t(o.parent)];
    const core::Category* cat = table.find(parent.category);
    if (!cat || !cat->openable || cat->name == "Toilet") continue;
    o.enclosed = o.position.y < parent.position.y + parent.size_m.y / 2 - kBelowTopM;
  }
}

}  // namespace cogddn::sim
