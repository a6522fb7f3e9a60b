// Sections: [colours] palettes and material colours, [builder] vertex/chunk bookkeeping,
// [walls] faces with holes cut, [openings] door and window frames, [objects] meshes placed
// in their boxes, [scene] build_scene's stages: labels, walls, openings, rooms (floors and
// ceilings), objects, portals (the room graph).
#include "sim/render/scene_builder.h"

#include <meshoptimizer.h>
#include <algorithm>
#include <cmath>
#include <map>

#include "sim/house/instance_ids.h"
#include "sim/render/camera.h"
#include "sim/render/triangulate.h"

namespace cogddn::sim {

using Rgb = std::array<float, 3>;

namespace {

// [colours] ---------------------------------------------------------------------------

std::optional<Rgb> json_color(const Json& holder, const char* key) {
  if (!holder.is_object() || !holder.contains(key)) return std::nullopt;
  const Json& material = holder[key];
  if (!material.is_object() || !material.contains("color")) return std::nullopt;
  const Json& c = material["color"];
  if (!c.is_object()) return std::nullopt;
  Rgb out{};
  const char* names[3] = {"r", "g", "b"};
  for (int i = 0; i < 3; ++i) {
    if (!c.contains(names[i]) || !c[names[i]].is_number()) return std::nullopt;
    out[i] = std::clamp(c[names[i]].get<float>(), 0.0f, 1.0f);
  }
  return out;
}

std::string material_name(const Json& holder, const char* key) {
  if (!holder.is_object() || !holder.contains(key) || !holder[key].is_object()) return {};
  const Json& m = holder[key];
  return m.contains("name") && m["name"].is_string() ? m["name"].get<std::string>() : "";
}

// FNV-1a: the same on every platform, unlike std::hash.
uint32_t stable_hash(const std::string& s) {
  uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

Rgb floor_palette(const std::string& room_type, const std::string& material) {
  static const std::map<std::string, std::vector<Rgb>> palettes = {
      {"Kitchen", {{0.78f, 0.76f, 0.72f}, {0.70f, 0.72f, 0.74f}, {0.82f, 0.78f, 0.70f}}},
      {"LivingRoom", {{0.62f, 0.45f, 0.30f}, {0.55f, 0.40f, 0.28f}, {0.70f, 0.55f, 0.38f}}},
      {"Bedroom", {{0.66f, 0.52f, 0.40f}, {0.72f, 0.62f, 0.50f}, {0.58f, 0.48f, 0.42f}}},
      {"Bathroom", {{0.80f, 0.84f, 0.86f}, {0.72f, 0.78f, 0.80f}, {0.86f, 0.86f, 0.82f}}},
  };
  auto it = palettes.find(room_type);
  if (it == palettes.end()) return {0.60f, 0.60f, 0.58f};
  return it->second[stable_hash(material) % it->second.size()];
}

Rgb wall_palette(const std::string& room_type) {
  static const std::map<std::string, Rgb> palette = {
      {"Kitchen", {0.90f, 0.88f, 0.80f}},
      {"LivingRoom", {0.88f, 0.84f, 0.76f}},
      {"Bedroom", {0.84f, 0.86f, 0.90f}},
      {"Bathroom", {0.82f, 0.90f, 0.90f}},
  };
  auto it = palette.find(room_type);
  return it == palette.end() ? Rgb{0.75f, 0.72f, 0.68f} : it->second;
}

constexpr Rgb kCeilingDefault{0.92f, 0.92f, 0.90f};
constexpr float kCeilingLight = 0.85f;
constexpr Rgb kDoorFrame{0.55f, 0.40f, 0.28f};
constexpr Rgb kDoorLeaf{0.64f, 0.48f, 0.33f};
constexpr Rgb kWindowFrame{0.93f, 0.93f, 0.91f};
// Drawn unlit: the pane stands for the sky outside rather than for a surface.
constexpr Rgb kWindowPane{0.70f, 0.83f, 0.95f};

constexpr double kFrameWidthM = 0.06;  // door and window frame strips
constexpr double kFrameDepthM = 0.06;  // how far a frame stands out of the wall on each side
constexpr double kLeafThicknessM = 0.04;
constexpr double kCornerGapM = 0.01;  // frames stop this short of a wall's ends

// [builder] ---------------------------------------------------------------------------

Vec3 normalized(Vec3 v, Vec3 fallback) {
  const double n = v.norm();
  return n > 1e-12 ? v * (1.0 / n) : fallback;
}
Vec3 on_floor(Vec2 p, double y) {
  return {p.x, y, p.z};
}

class Builder {
 public:
  SceneGeometry geometry;

  int batch(int texture, bool cull) {
    auto [it, added] = batch_of_.try_emplace({texture, cull}, int(geometry.batches.size()));
    if (added) geometry.batches.push_back({texture, cull});
    return it->second;
  }

  void begin_chunk(ChunkRooms mode, std::vector<int> rooms) {
    current_ = SceneChunk{};
    current_.room_mode = mode;
    current_.rooms = std::move(rooms);
    first_vertex_ = geometry.vertices.size();
  }

  void end_chunk() {
    if (current_.triangles == 0) return;
    if (current_.lod_triangles * 10 > current_.triangles * 7) {
      current_.lod_ranges.clear();
      current_.lod_triangles = 0;
    }
    Aabb box;
    for (int k = 0; k < 3; ++k) box.min[k] = INFINITY, box.max[k] = -INFINITY;
    for (size_t v = first_vertex_; v < geometry.vertices.size(); ++v)
      for (int k = 0; k < 3; ++k) {
        box.min[k] = std::min(box.min[k], geometry.vertices[v].position[k]);
        box.max[k] = std::max(box.max[k], geometry.vertices[v].position[k]);
      }
    current_.bounds = box;
    geometry.chunks.push_back(std::move(current_));
  }

  // `p` in the Unity frame; stored in the GL frame.
  uint32_t vertex(Vec3 p, Rgb rgb, float u, float v, uint32_t id) {
    SceneVertex out{};
    const Vec3 gl = unity_to_gl(p);
    out.position[0] = float(gl.x), out.position[1] = float(gl.y), out.position[2] = float(gl.z);
    for (int k = 0; k < 3; ++k)
      out.color[k] = uint8_t(std::lround(std::clamp(rgb[k], 0.f, 1.f) * 255));
    out.color[3] = 255;
    out.uv[0] = u, out.uv[1] = v;
    out.id = id;
    geometry.vertices.push_back(out);
    return uint32_t(geometry.vertices.size() - 1);
  }

  void triangle(int batch_index, uint32_t a, uint32_t b, uint32_t c) {
    std::vector<ChunkRange>& ranges = current_.ranges;
    const uint32_t end = uint32_t(geometry.indices.size());
    if (ranges.empty() || ranges.back().batch != batch_index ||
        ranges.back().first_index + ranges.back().index_count != end)
      ranges.push_back({end, 0, batch_index});
    geometry.indices.insert(geometry.indices.end(), {a, b, c});
    ranges.back().index_count += 3;
    current_.triangles++;
  }

  // Triangles of the current chunk's simplified version (indices into the vertex pool).
  void lod_triangles(int batch_index, const std::vector<uint32_t>& indices) {
    if (indices.empty()) return;
    current_.lod_ranges.push_back(
        {uint32_t(geometry.indices.size()), uint32_t(indices.size()), batch_index});
    geometry.indices.insert(geometry.indices.end(), indices.begin(), indices.end());
    current_.lod_triangles += uint32_t(indices.size() / 3);
  }

  // A planar quad (corners in order around it, Unity frame) facing `normal` (Unity frame).
  void quad(const std::array<Vec3, 4>& corners, Vec3 normal, Rgb albedo, uint32_t id,
            bool lit = true) {
    const Vec3 n_gl = unity_to_gl(normal);
    const Rgb rgb = lit ? shade(albedo, n_gl) : albedo;
    uint32_t v[4];
    for (int k = 0; k < 4; ++k) v[k] = vertex(corners[k], rgb, 0, 0, id);
    // Wind counter-clockwise about the normal in the GL frame, where culling happens.
    const Vec3 g0 = unity_to_gl(corners[0]), g1 = unity_to_gl(corners[1]),
               g2 = unity_to_gl(corners[2]);
    const bool ccw = (g1 - g0).cross(g2 - g0).dot(n_gl) > 0;
    const int b = batch(-1, true);
    if (ccw) {
      triangle(b, v[0], v[1], v[2]);
      triangle(b, v[0], v[2], v[3]);
    } else {
      triangle(b, v[0], v[2], v[1]);
      triangle(b, v[0], v[3], v[2]);
    }
  }

  // A closed box: centre, three orthonormal axes (Unity frame) and half extents along them.
  void box(Vec3 centre, const std::array<Vec3, 3>& axes, const std::array<double, 3>& half,
           Rgb albedo, uint32_t id) {
    for (int a = 0; a < 3; ++a)
      for (double sign : {-1.0, 1.0}) {
        const Vec3 n = axes[a] * sign;
        const Vec3 face = centre + n * half[a];
        const Vec3 e1 = axes[(a + 1) % 3] * half[(a + 1) % 3];
        const Vec3 e2 = axes[(a + 2) % 3] * half[(a + 2) % 3];
        quad({face - e1 - e2, face + e1 - e2, face + e1 + e2, face - e1 + e2}, n, albedo, id);
      }
  }

 private:
  std::map<std::pair<int, bool>, int> batch_of_;
  SceneChunk current_;
  size_t first_vertex_ = 0;
};

// [walls] -----------------------------------------------------------------------------

// A wall's line in the top-down plane and the side its visible face looks at.
struct WallFrame {
  Vec2 start, dir, normal;  // normal points into the wall's room (away from the house
                            // for exterior faces)
  double length = 0, bottom_y = 0, top_y = 0;
  Vec3 at(double u, double v) const { return on_floor(start + dir * u, v); }
};

// The outer face of the house. ProcTHOR gives these the room they bound as roomId and
// marks them by id ("wall|exterior|..."); the project's own houses may use roomId "exterior".
bool exterior_face(const Wall& wall) {
  return wall.room_id == "exterior" || wall.id.rfind("wall|exterior|", 0) == 0;
}

std::optional<WallFrame> wall_frame(const Wall& wall, const House& house, const Room* room) {
  if (wall.polygon.size() < 2) return std::nullopt;
  WallFrame f;
  f.start = wall.start();
  const Vec2 delta = wall.end() - wall.start();
  f.length = delta.norm();
  if (f.length < 1e-6) return std::nullopt;
  f.dir = delta * (1.0 / f.length);
  f.bottom_y = INFINITY;
  for (const Vec3& p : wall.polygon) f.bottom_y = std::min(f.bottom_y, p.y);
  f.top_y = wall.height_m();
  if (f.top_y - f.bottom_y < 1e-6) return std::nullopt;
  f.normal = {-f.dir.z, f.dir.x};
  const Vec2 mid = f.start + f.dir * (0.5 * f.length);
  const Vec2 plus = mid + f.normal * 0.05, minus = mid - f.normal * 0.05;
  if (exterior_face(wall)) {
    if (house.room_at(plus) && !house.room_at(minus)) f.normal = f.normal * -1.0;
  } else if (room) {
    if (!room->contains(plus) && room->contains(minus)) f.normal = f.normal * -1.0;
  }
  return f;
}

bool wall_is_empty(const Wall& wall) {
  return wall.extra.is_object() && wall.extra.contains("empty") &&
         wall.extra["empty"].is_boolean() && wall.extra["empty"].get<bool>();
}

// A door or window hole in the top-down plane plus its height range.
struct HoleWorld {
  Vec2 p0, p1;
  double v0 = 0, v1 = 0;
};

std::optional<HoleWorld> hole_world(const WallHole& hole, const House& house) {
  const Wall* wall0 = house.find_wall(hole.wall0);
  if (!wall0 || wall0->polygon.size() < 2) return std::nullopt;
  const Vec2 delta = wall0->end() - wall0->start();
  if (delta.norm() < 1e-6) return std::nullopt;
  const Vec2 dir = delta * (1.0 / delta.norm());
  HoleWorld h;
  h.p0 = wall0->start() + dir * std::min(hole.hole_min.x, hole.hole_max.x);
  h.p1 = wall0->start() + dir * std::max(hole.hole_min.x, hole.hole_max.x);
  h.v0 = std::min(hole.hole_min.y, hole.hole_max.y);
  h.v1 = std::max(hole.hole_min.y, hole.hole_max.y);
  if (h.v1 - h.v0 < 1e-6 || core::distance(h.p0, h.p1) < 1e-6) return std::nullopt;
  return h;
}

// The hole as a rectangle in `frame`'s coordinates; nullopt when it is not on that wall.
std::optional<WallRect> hole_on_wall(const HoleWorld& h, const WallFrame& frame) {
  const double off0 = std::abs((h.p0 - frame.start).dot(frame.normal));
  const double off1 = std::abs((h.p1 - frame.start).dot(frame.normal));
  if (off0 > 0.05 || off1 > 0.05) return std::nullopt;
  const double u0 = (h.p0 - frame.start).dot(frame.dir), u1 = (h.p1 - frame.start).dot(frame.dir);
  return WallRect{std::min(u0, u1), frame.bottom_y + h.v0, std::max(u0, u1), frame.bottom_y + h.v1};
}

// [openings] --------------------------------------------------------------------------

// Frame strips round a hole (jambs, head, and a sill when the hole starts above the floor),
// standing kFrameDepthM out of the wall on both sides; the hole itself stays clear.
void add_frame(Builder& b, const WallFrame& f, const WallRect& r, Rgb albedo, uint32_t id) {
  const Vec3 along = on_floor(f.dir, 0), up{0, 1, 0}, out = on_floor(f.normal, 0);
  const double w = kFrameWidthM;
  auto strip = [&](double u0, double v0, double u1, double v1) {
    // A hole near a corner must not push its frame through, or flush with, the next wall.
    u0 = std::max(u0, kCornerGapM), u1 = std::min(u1, f.length - kCornerGapM);
    v1 = std::min(v1, f.top_y);
    if (u1 - u0 < 1e-4 || v1 - v0 < 1e-4) return;
    const Vec3 centre = f.at(0.5 * (u0 + u1), 0.5 * (v0 + v1));
    b.box(centre, {along, up, out}, {0.5 * (u1 - u0), 0.5 * (v1 - v0), kFrameDepthM}, albedo, id);
  };
  strip(r.u0 - w, f.bottom_y, r.u0, r.v1 + w);
  strip(r.u1, f.bottom_y, r.u1 + w, r.v1 + w);
  strip(r.u0, r.v1, r.u1, r.v1 + w);
  if (r.v0 - f.bottom_y > 0.01) {
    strip(r.u0 - w, std::max(f.bottom_y, r.v0 - w), r.u0, r.v0);
    strip(r.u1, std::max(f.bottom_y, r.v0 - w), r.u1 + w, r.v0);
    strip(r.u0, std::max(f.bottom_y, r.v0 - w), r.u1, r.v0);
  }
}

double door_openness(const WallHole& door) {
  if (!door.extra.is_object() || !door.extra.contains("openness")) return 1.0;
  const Json& o = door.extra["openness"];
  return o.is_number() ? std::clamp(o.get<double>(), 0.0, 1.0) : 1.0;
}

// A door leaf hinged at the hole's start, swung by openness x 90 degrees towards the
// side `f.normal` faces; a fully open door shows no leaf across the hole.
void add_leaf(Builder& b, const WallFrame& f, const WallRect& r, double openness, uint32_t id) {
  const double angle = openness * core::kPi * 0.5;
  const Vec2 hinge = f.start + f.dir * r.u0;
  const Vec2 along = f.dir * std::cos(angle) + f.normal * std::sin(angle);
  const Vec2 across{-along.z, along.x};
  const double width = r.u1 - r.u0, height = r.v1 - r.v0;
  const Vec2 centre = hinge + along * (0.5 * width) + across * (0.5 * kLeafThicknessM);
  b.box(on_floor(centre, r.v0 + 0.5 * height),
        {on_floor(along, 0), Vec3{0, 1, 0}, on_floor(across, 0)},
        {0.5 * width, 0.5 * height, 0.5 * kLeafThicknessM}, kDoorLeaf, id);
}

void add_window_pane(Builder& b, const WallFrame& f, const WallRect& r, uint32_t id) {
  const std::array<Vec3, 4> corners = {f.at(r.u0, r.v0), f.at(r.u1, r.v0), f.at(r.u1, r.v1),
                                       f.at(r.u0, r.v1)};
  const Vec3 n = on_floor(f.normal, 0);
  b.quad(corners, n, kWindowPane, id, false);
  b.quad(corners, n * -1.0, kWindowPane, id, false);
}

// [objects] ---------------------------------------------------------------------------

// About a quarter of a part's triangles, keeping its own vertices (so the simplified mesh
// stays inside the object's box); parts too small to gain are kept whole.
std::vector<uint32_t> simplified(const SceneGeometry& g, uint32_t first_vertex,
                                 const std::vector<uint32_t>& local) {
  std::vector<uint32_t> out(local.size());
  const size_t vertex_count = g.vertices.size() - first_vertex;
  const float* positions = g.vertices.empty() ? nullptr : g.vertices[first_vertex].position;
  const size_t target = std::max<size_t>(3, local.size() / 4 / 3 * 3);
  size_t n = local.size();
  if (local.size() >= 3 * 24) {
    n = meshopt_simplify(out.data(), local.data(), local.size(), positions, vertex_count,
                         sizeof(SceneVertex), target, 0.05f, 0, nullptr);
    // UV and colour seams can pin the edge collapser; clustering ignores them.
    if (n > local.size() / 2)
      n = meshopt_simplifySloppy(out.data(), local.data(), local.size(), positions, vertex_count,
                                 sizeof(SceneVertex), target, 0.05f, nullptr);
  }
  if (n == 0 || n >= local.size()) out = local, n = local.size();
  out.resize(n);
  for (uint32_t& i : out) i += first_vertex;
  return out;
}

void add_object(Builder& b, const Object& o, const Mesh& mesh, uint32_t id,
                std::map<const Mesh*, int>& texture_base) {
  auto [it, added] = texture_base.try_emplace(&mesh, int(b.geometry.textures.size()));
  if (added)
    b.geometry.textures.insert(b.geometry.textures.end(), mesh.textures.begin(),
                               mesh.textures.end());
  const int first_texture = it->second;

  const Vec3 size{std::max(o.size_m.x, 0.01), std::max(o.size_m.y, 0.01),
                  std::max(o.size_m.z, 0.01)};
  const double c = std::cos(core::deg_to_rad(o.yaw_deg())),
               s = std::sin(core::deg_to_rad(o.yaw_deg()));
  // Unity's yaw, as Object::footprint turns a local (x, z).
  auto turn = [&](Vec3 l) { return Vec3{l.x * c + l.z * s, l.y, -l.x * s + l.z * c}; };

  std::vector<MeshPart> parts = mesh.parts;
  if (parts.empty()) parts.push_back(MeshPart{0, uint32_t(mesh.indices.size())});
  for (const MeshPart& part : parts) {
    const bool textured = part.texture >= 0 && size_t(part.texture) < mesh.textures.size();
    const int batch = b.batch(textured ? first_texture + part.texture : -1, false);
    // A textured part's diffuse colour is its texture's mean, for untextured drawing only.
    const Rgb albedo = textured
                           ? Rgb{1, 1, 1}
                           : Rgb{part.diffuse_rgb[0], part.diffuse_rgb[1], part.diffuse_rgb[2]};
    const size_t end =
        std::min<size_t>(size_t(part.first_index) + part.index_count, mesh.indices.size());
    // Vertices are emitted per part, so one mesh vertex shared by parts of two colours
    // keeps each part's colour.
    std::map<uint32_t, uint32_t> emitted;
    auto emit = [&](uint32_t source) {
      auto [slot, fresh] = emitted.try_emplace(source, 0);
      if (!fresh) return slot->second;
      const MeshVertex& mv = mesh.vertices[source];
      const Vec3 local{mv.position[0] * size.x, mv.position[1] * size.y, mv.position[2] * size.z};
      const Vec3 n_local = normalized(
          {mv.normal[0] / size.x, mv.normal[1] / size.y, mv.normal[2] / size.z}, {0, 1, 0});
      const Rgb rgb = shade(albedo, unity_to_gl(turn(n_local)));
      slot->second = b.vertex(o.position + turn(local), rgb, mv.uv[0], mv.uv[1], id);
      return slot->second;
    };
    const uint32_t first_vertex = uint32_t(b.geometry.vertices.size());
    std::vector<uint32_t> local;  // this part's triangles, counted from first_vertex
    for (size_t i = part.first_index; i + 3 <= end; i += 3) {
      const uint32_t a = mesh.indices[i], bb = mesh.indices[i + 1], cc = mesh.indices[i + 2];
      if (a >= mesh.vertices.size() || bb >= mesh.vertices.size() || cc >= mesh.vertices.size())
        continue;
      const uint32_t va = emit(a), vb = emit(bb), vc = emit(cc);
      b.triangle(batch, va, vb, vc);
      local.insert(local.end(), {va - first_vertex, vb - first_vertex, vc - first_vertex});
    }
    b.lod_triangles(batch, simplified(b.geometry, first_vertex, local));
  }
}

// [scene] -----------------------------------------------------------------------------

// What build_scene's stages share: the house, its rooms by id, its openings in the world.
struct SceneContext {
  const House& house;
  std::map<std::string, int> room_index;
  std::vector<std::optional<HoleWorld>> door_holes, window_holes;

  explicit SceneContext(const House& h) : house(h) {
    for (size_t r = 0; r < house.rooms.size(); ++r) room_index.emplace(house.rooms[r].id, int(r));
    for (const WallHole& d : house.doors) door_holes.push_back(hole_world(d, house));
    for (const WallHole& w : house.windows) window_holes.push_back(hole_world(w, house));
  }
  // -1 when `id` names no room
  int room_of(const std::string& id) const {
    auto it = room_index.find(id);
    return it == room_index.end() ? -1 : it->second;
  }
};

// [labels] in id order: objects, doors, windows, walls, floors, ceilings
void add_labels(std::vector<core::InstanceLabel>& labels, const House& house,
                const core::CategoryTable& categories) {
  for (size_t i = 0; i < house.objects.size(); ++i)
    labels.push_back({object_instance_id(i), core::InstanceKind::Object, house.objects[i].category,
                      house.objects[i].id});
  auto hole_category = [&](const WallHole& h, const char* fallback) {
    const core::Category* c = categories.category_of_asset(h.asset_id);
    return std::string(c ? c->name : fallback);
  };
  for (size_t j = 0; j < house.doors.size(); ++j)
    labels.push_back({door_instance_id(j), core::InstanceKind::Door,
                      hole_category(house.doors[j], "Doorway"), house.doors[j].id});
  for (size_t j = 0; j < house.windows.size(); ++j)
    labels.push_back({window_instance_id(j), core::InstanceKind::Window,
                      hole_category(house.windows[j], "Window"), house.windows[j].id});
  for (size_t w = 0; w < house.walls.size(); ++w)
    if (!wall_is_empty(house.walls[w]))
      labels.push_back({wall_instance_id(w), core::InstanceKind::Wall, "Wall", ""});
  for (size_t r = 0; r < house.rooms.size(); ++r)
    labels.push_back({floor_instance_id(r), core::InstanceKind::Floor, "Floor", ""});
  for (size_t r = 0; r < house.rooms.size(); ++r)
    labels.push_back({ceiling_instance_id(r), core::InstanceKind::Ceiling, "Ceiling", ""});
}

// How high the walls reach: a room's ceiling sits on its tallest wall, or on the house's.
struct WallHeights {
  std::vector<double> room_top_y;
  double tallest = 0;
};

// [walls] each wall's face with its door and window holes cut
WallHeights add_walls(Builder& b, const SceneContext& s) {
  const House& house = s.house;
  WallHeights heights;
  heights.room_top_y.assign(house.rooms.size(), 0.0);
  for (size_t w = 0; w < house.walls.size(); ++w) {
    const Wall& wall = house.walls[w];
    const int r = s.room_of(wall.room_id);
    const Room* room = r >= 0 ? &house.rooms[size_t(r)] : nullptr;
    auto frame = wall_frame(wall, house, room);
    if (!frame) continue;
    heights.tallest = std::max(heights.tallest, frame->top_y);
    if (r >= 0)
      heights.room_top_y[size_t(r)] = std::max(heights.room_top_y[size_t(r)], frame->top_y);
    if (wall_is_empty(wall)) continue;
    std::vector<WallRect> holes;
    auto collect = [&](const std::vector<WallHole>& list,
                       const std::vector<std::optional<HoleWorld>>& world) {
      for (size_t j = 0; j < list.size(); ++j)
        if ((list[j].wall0 == wall.id || list[j].wall1 == wall.id) && world[j])
          if (auto rect = hole_on_wall(*world[j], *frame)) holes.push_back(*rect);
    };
    collect(house.doors, s.door_holes);
    collect(house.windows, s.window_holes);
    const bool outside = exterior_face(wall);
    const ChunkRooms mode = outside  ? ChunkRooms::Exterior
                            : r >= 0 ? ChunkRooms::Listed
                                     : ChunkRooms::Anywhere;
    b.begin_chunk(mode, mode == ChunkRooms::Listed ? std::vector<int>{r} : std::vector<int>{});
    Rgb albedo = json_color(wall.extra, "material")
                     .value_or(wall_palette(room && !outside ? room->room_type : std::string()));
    const Vec3 n = on_floor(frame->normal, 0);
    for (const WallRect& piece : cut_wall({0, frame->bottom_y, frame->length, frame->top_y}, holes))
      b.quad({frame->at(piece.u0, piece.v0), frame->at(piece.u1, piece.v0),
              frame->at(piece.u1, piece.v1), frame->at(piece.u0, piece.v1)},
             n, albedo, wall_instance_id(w));
    b.end_chunk();
  }
  return heights;
}

// The rooms a door or window joins; empty when either side is not a known room.
std::vector<int> opening_rooms(const SceneContext& s, const WallHole& h) {
  std::vector<int> rooms;
  for (const std::string& id : {h.room0, h.room1}) {
    const int r = s.room_of(id);
    if (r < 0) return std::vector<int>{};
    if (std::find(rooms.begin(), rooms.end(), r) == rooms.end()) rooms.push_back(r);
  }
  return rooms;
}

// An opening's place on the face of its first wall.
std::optional<std::pair<WallFrame, WallRect>> opening_frame(const SceneContext& s,
                                                            const WallHole& h,
                                                            const HoleWorld& world) {
  const Wall* wall0 = s.house.find_wall(h.wall0);
  if (!wall0) return std::nullopt;
  const int r = s.room_of(wall0->room_id);
  auto frame = wall_frame(*wall0, s.house, r >= 0 ? &s.house.rooms[size_t(r)] : nullptr);
  if (!frame) return std::nullopt;
  auto rect = hole_on_wall(world, *frame);
  if (!rect) return std::nullopt;
  return std::pair{*frame, *rect};
}

// [openings] door frames and leaves, window frames and panes
void add_openings(Builder& b, const SceneContext& s) {
  const House& house = s.house;
  for (size_t j = 0; j < house.doors.size(); ++j) {
    if (!s.door_holes[j]) continue;
    auto placed = opening_frame(s, house.doors[j], *s.door_holes[j]);
    if (!placed) continue;
    const std::vector<int> rooms = opening_rooms(s, house.doors[j]);
    b.begin_chunk(rooms.empty() ? ChunkRooms::Anywhere : ChunkRooms::Listed, rooms);
    add_frame(b, placed->first, placed->second, kDoorFrame, door_instance_id(j));
    const double openness = door_openness(house.doors[j]);
    if (openness < 1.0) add_leaf(b, placed->first, placed->second, openness, door_instance_id(j));
    b.end_chunk();
  }
  for (size_t j = 0; j < house.windows.size(); ++j) {
    if (!s.window_holes[j]) continue;
    auto placed = opening_frame(s, house.windows[j], *s.window_holes[j]);
    if (!placed) continue;
    const std::vector<int> rooms = opening_rooms(s, house.windows[j]);
    b.begin_chunk(rooms.empty() ? ChunkRooms::Anywhere : ChunkRooms::Listed, rooms);
    add_frame(b, placed->first, placed->second, kWindowFrame, window_instance_id(j));
    add_window_pane(b, placed->first, placed->second, window_instance_id(j));
    b.end_chunk();
  }
}

// [rooms] each room's floor and ceiling
void add_rooms(Builder& b, const House& house, const WallHeights& heights) {
  const Rgb ceiling_albedo =
      json_color(house.procedural_parameters, "ceilingMaterial").value_or(kCeilingDefault);
  for (size_t r = 0; r < house.rooms.size(); ++r) {
    const Room& room = house.rooms[r];
    std::vector<Vec2> outline;
    for (const Vec3& p : room.floor_polygon) outline.push_back(p.xz());
    const auto triangles = triangulate_polygon(outline);
    const double top = heights.room_top_y[r] > 0 ? heights.room_top_y[r]
                       : heights.tallest > 0     ? heights.tallest
                                                 : 2.5;
    const Rgb floor_albedo =
        json_color(room.extra, "floorMaterial")
            .value_or(floor_palette(room.room_type, material_name(room.extra, "floorMaterial")));
    for (bool ceiling : {false, true}) {
      b.begin_chunk(ChunkRooms::Listed, {int(r)});
      const Vec3 n{0, ceiling ? -1.0 : 1.0, 0};
      // No key light reaches a ceiling; the rooms' own lights do, evenly.
      const Rgb rgb =
          ceiling ? Rgb{ceiling_albedo[0] * kCeilingLight, ceiling_albedo[1] * kCeilingLight,
                        ceiling_albedo[2] * kCeilingLight}
                  : shade(floor_albedo, unity_to_gl(n));
      const uint32_t id = ceiling ? ceiling_instance_id(r) : floor_instance_id(r);
      const int batch = b.batch(-1, true);
      for (const auto& t : triangles) {
        uint32_t v[3];
        for (int k = 0; k < 3; ++k)
          v[k] = b.vertex(on_floor(outline[size_t(t[k])], ceiling ? top : 0.0), rgb, 0, 0, id);
        // Counter-clockwise in Unity's (x, z) is counter-clockwise about +y in the GL frame.
        if (ceiling)
          b.triangle(batch, v[0], v[2], v[1]);
        else
          b.triangle(batch, v[0], v[1], v[2]);
      }
      b.end_chunk();
    }
  }
}

// [objects] each object's mesh, in a chunk of the room it stands in; what is shut inside a
// receptacle is not drawn (its door is closed: no pose could see it)
void add_objects(Builder& b, const SceneContext& s, const MeshLookup& meshes) {
  std::map<const Mesh*, int> texture_base;
  for (size_t i = 0; i < s.house.objects.size(); ++i) {
    const Object& o = s.house.objects[i];
    if (o.enclosed) continue;
    const Room* room = s.house.room_at(o.position.xz());
    const int r = room ? s.room_of(room->id) : -1;
    b.begin_chunk(r >= 0 ? ChunkRooms::Listed : ChunkRooms::Anywhere,
                  r >= 0 ? std::vector<int>{r} : std::vector<int>{});
    add_object(b, o, meshes(o.category, o.id), object_instance_id(i), texture_base);
    b.end_chunk();
  }
}

// [portals] the room graph: doors, and empty walls, between two rooms
void add_portals(RoomGraph& graph, const SceneContext& s) {
  const House& house = s.house;
  for (const Room& room : house.rooms) {
    std::vector<Vec2> outline;
    for (const Vec3& p : room.floor_polygon) outline.push_back(p.xz());
    graph.polygons.push_back(std::move(outline));
  }
  for (size_t j = 0; j < house.doors.size(); ++j) {
    const int r0 = s.room_of(house.doors[j].room0), r1 = s.room_of(house.doors[j].room1);
    if (s.door_holes[j] && r0 >= 0 && r1 >= 0 && r0 != r1)
      graph.portals.push_back({s.door_holes[j]->p0, s.door_holes[j]->p1, r0, r1});
  }
  for (const Wall& wall : house.walls) {
    if (!wall_is_empty(wall)) continue;
    const int r = s.room_of(wall.room_id);
    if (r < 0) continue;
    auto frame = wall_frame(wall, house, &house.rooms[size_t(r)]);
    if (!frame) continue;
    const Vec2 beyond = frame->start + frame->dir * (0.5 * frame->length) - frame->normal * 0.05;
    const Room* other = house.room_at(beyond);
    if (other && other->id != wall.room_id)
      graph.portals.push_back({wall.start(), wall.end(), r, s.room_of(other->id)});
  }
}

}  // namespace

std::array<float, 3> shade(std::array<float, 3> rgb, core::Vec3 normal_gl) {
  // A key light from above and to one side, half-Lambert so that no face goes black and the
  // four wall orientations all differ; a sky-over-ground hemisphere term; ambient.
  static const Vec3 key = normalized({0.5, 0.75, 0.25}, {0, 1, 0});
  const Vec3 n = normalized(normal_gl, {0, 1, 0});
  const double key_term = 0.5 + 0.5 * n.dot(key);
  const double sky_term = 0.5 + 0.5 * n.y;
  const double light = 0.38 + 0.5 * key_term + 0.17 * sky_term;
  return {float(std::min(1.0, rgb[0] * light)), float(std::min(1.0, rgb[1] * light)),
          float(std::min(1.0, rgb[2] * light))};
}

SceneGeometry build_scene(const House& house, const MeshLookup& meshes,
                          const core::CategoryTable& categories) {
  Builder b;
  const SceneContext scene(house);
  add_labels(b.geometry.labels, house, categories);
  const WallHeights heights = add_walls(b, scene);
  add_openings(b, scene);
  add_rooms(b, house, heights);
  add_objects(b, scene, meshes);
  add_portals(b.geometry.rooms, scene);
  return std::move(b.geometry);
}

}  // namespace cogddn::sim
