// The renderer: depth, ids, determinism, culling, every category, openings, and the GLFW
// context against OSMesa. Also its CPU helpers (triangulation, wall cutting, room culling).
#include "sim/render/renderer.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <set>

#include "sim/house/instance_ids.h"
#include "sim/render/mesh_library.h"
#include "sim/render/osmesa_context.h"
#include "sim/render/room_visibility.h"
#include "sim/render/triangulate.h"
#include "sim/render/view_poses.h"
#include "tests/sim/tiny_houses.h"
#ifdef COGDDN_HAVE_GLFW
#include "sim/render/glfw/glfw_context.h"
#endif

extern char** environ;

namespace cogddn::sim {
namespace {

using test::add_room;
using test::make_hole;
using test::make_object;

// [fixtures] ------------------------------------------------------------------------------

std::shared_ptr<GlContext> osmesa() {
  static std::shared_ptr<GlContext> context = [] {
    auto c = OsMesaContext::create({true});
    if (!c) throw std::runtime_error(c.error().message());
    return std::shared_ptr<GlContext>(*c);
  }();
  return context;
}

const MeshLibrary& meshes() {
  static auto library = MeshLibrary::load({}, core::CategoryTable::builtin());
  return *library;
}

// An exact unit box in one colour, so that depths can be predicted to the millimetre.
const Mesh& unit_box() {
  static const Mesh box = [] {
    Mesh m;
    const float corner[8][3] = {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, .5f, -.5f},
                                {-.5f, .5f, -.5f},  {-.5f, -.5f, .5f}, {.5f, -.5f, .5f},
                                {.5f, .5f, .5f},    {-.5f, .5f, .5f}};
    const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3},
                             {1, 2, 6, 5}, {3, 7, 6, 2}, {0, 1, 5, 4}};
    const float normals[6][3] = {{0, 0, -1}, {0, 0, 1}, {-1, 0, 0},
                                 {1, 0, 0},  {0, 1, 0}, {0, -1, 0}};
    for (int f = 0; f < 6; ++f) {
      const uint32_t base = uint32_t(m.vertices.size());
      for (int k = 0; k < 4; ++k) {
        MeshVertex v{};
        for (int j = 0; j < 3; ++j)
          v.position[j] = corner[faces[f][k]][j], v.normal[j] = normals[f][j];
        m.vertices.push_back(v);
      }
      for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
    m.parts.push_back({0, uint32_t(m.indices.size()), {0.8f, 0.3f, 0.2f}, -1});
    m.source = "test:unit_box";
    return m;
  }();
  return box;
}

const MeshLookup kBoxes = [](const std::string&, const std::string&) -> const Mesh& {
  return unit_box();
};

std::unique_ptr<Renderer> make_renderer(const House& house, const MeshLookup& lookup,
                                        std::shared_ptr<GlContext> context = osmesa(),
                                        CameraSpec camera = {}) {
  auto r = Renderer::create(house, lookup, std::move(context), camera);
  if (!r) throw std::runtime_error(r.error().message());
  return std::move(r).value();
}

std::unique_ptr<Renderer> make_renderer(const House& house) {
  auto r = Renderer::create(house, meshes(), osmesa());
  if (!r) throw std::runtime_error(r.error().message());
  return std::move(r).value();
}

core::Frame render(Renderer& r, core::Pose pose) {
  auto f = r.render(pose);
  if (!f) throw std::runtime_error(f.error().message());
  return std::move(f).value();
}

core::Pose pose_at(double x, double z, int yaw, int horizon = 0) {
  core::Pose p;
  p.position = {x, z};
  p.yaw_deg = yaw;
  p.horizon_deg = horizon;
  return p;
}

size_t at(const core::Frame& f, int col, int row) {
  return size_t(row) * size_t(f.width) + size_t(col);
}

bool same_frame(const core::Frame& a, const core::Frame& b) {
  return a.width == b.width && a.height == b.height && a.rgb == b.rgb && a.ids == b.ids &&
         a.depth_m.size() == b.depth_m.size() &&
         std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * sizeof(float)) == 0;
}

std::vector<std::string> four_room_houses() {
  return {"zhiyuan-gao_procthor/houses_20/house_0.json",
          "zhiyuan-gao_procthor/houses_20/house_2.json",
          "zhiyuan-gao_procthor/houses_20/house_6.json",
          "zhiyuan-gao_procthor/houses_20/house_14.json"};
}

// [geometry helpers] ------------------------------------------------------------------------

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += p[i].cross(p[(i + 1) % p.size()]);
  return std::abs(a) / 2;
}

TEST(Triangulate, LShapedRoomIsCoveredOnceByCounterClockwiseTriangles) {
  // Clockwise, with a collinear point on the long side, as ProcTHOR writes some rooms.
  const std::vector<Vec2> l = {{0, 0}, {0, 4}, {2, 4}, {2, 2}, {4, 2}, {4, 1}, {4, 0}};
  const auto tris = triangulate_polygon(l);
  ASSERT_FALSE(tris.empty());
  double sum = 0;
  for (const auto& t : tris) {
    const double twice = (l[t[1]] - l[t[0]]).cross(l[t[2]] - l[t[0]]);
    EXPECT_GT(twice, 0);
    sum += twice / 2;
  }
  EXPECT_NEAR(sum, polygon_area(l), 1e-9);
  EXPECT_NEAR(sum, 12.0, 1e-9);
}

TEST(Triangulate, FewerThanThreeDistinctPointsGiveNothing) {
  EXPECT_TRUE(triangulate_polygon({{0, 0}, {1, 1}, {1, 1}, {0, 0}}).empty());
  EXPECT_TRUE(triangulate_polygon({{0, 0}, {1, 0}, {2, 0}}).empty());
}

TEST(CutWall, DoorAndWindowLeaveExactlyTheRestOfTheWall) {
  const WallRect wall{0, 0, 5, 2.5};
  const std::vector<WallRect> holes = {{1, 0, 2, 2.1}, {3, 0.9, 4.2, 1.8}};
  const auto pieces = cut_wall(wall, holes);
  double area = 0;
  for (const WallRect& p : pieces) {
    area += (p.u1 - p.u0) * (p.v1 - p.v0);
    for (const WallRect& h : holes) {
      const double ou = std::min(p.u1, h.u1) - std::max(p.u0, h.u0);
      const double ov = std::min(p.v1, h.v1) - std::max(p.v0, h.v0);
      EXPECT_FALSE(ou > 1e-9 && ov > 1e-9) << "a piece covers a hole";
    }
  }
  EXPECT_NEAR(area, 5 * 2.5 - 1 * 2.1 - 1.2 * 0.9, 1e-9);
}

TEST(RoomVisibility, RoomBehindADoorIsSeenOnlyWhenTheDoorIsInView) {
  House h = test::two_rooms_with_door();
  const SceneGeometry scene = build_scene(h, kBoxes, core::CategoryTable::builtin());
  ASSERT_EQ(scene.rooms.portals.size(), 1u);
  const double half = core::deg_to_rad(45);
  // From room 1 facing the door (+x), room 2 shows; facing away (-x) it does not.
  EXPECT_TRUE(visible_rooms(scene.rooms, {2, 2}, 90, half).rooms[1]);
  EXPECT_FALSE(visible_rooms(scene.rooms, {2, 2}, 270, half).rooms[1]);
  // Looking along the wall, the door is outside the view cone.
  EXPECT_FALSE(visible_rooms(scene.rooms, {3, 0.5}, 180, half).rooms[1]);
  const House closed = test::two_rooms_no_door();
  const SceneGeometry walled = build_scene(closed, kBoxes, core::CategoryTable::builtin());
  EXPECT_FALSE(visible_rooms(walled.rooms, {2, 2}, 90, half).rooms[1]);
  // Standing in no room, everything counts.
  EXPECT_TRUE(visible_rooms(walled.rooms, {-3, 2}, 90, half).outside);
}

// [depth] ----------------------------------------------------------------------------------

TEST(Renderer, BoxAtAKnownDistanceReadsBackAtThatDistance) {
  House h = test::one_room(6, 6);
  // A 1 m cube whose near face is at z = 4, centred on the optical axis.
  h.objects.push_back(make_object("Box|1", "Box", {3, 1.576, 4.5}, {1, 1, 1}));
  auto r = make_renderer(h, kBoxes);
  const core::Frame f = render(*r, pose_at(3, 1.5, 0));
  for (auto [c, row] : {std::pair{150, 150}, {149, 149}, {135, 140}, {165, 160}}) {
    EXPECT_NEAR(f.depth_m[at(f, c, row)], 2.5, 0.01) << c << "," << row;
    EXPECT_EQ(f.ids[at(f, c, row)], object_instance_id(0));
  }
}

TEST(Renderer, FloorAtAKnownPixelReadsBackAtItsDistance) {
  House h = test::one_room(6, 6);
  auto r = make_renderer(h, kBoxes);
  // Looking 30 degrees down, the ray through the centre of pixel row 150 (half a pixel
  // below the optical axis) meets the floor at depth h / (sin 30 + cos 30 / 300).
  const core::Frame down = render(*r, pose_at(3, 0.5, 0, 30));
  const double s30 = std::sin(core::deg_to_rad(30)), c30 = std::cos(core::deg_to_rad(30));
  EXPECT_NEAR(down.depth_m[at(down, 150, 150)], 1.576 / (s30 + c30 / 300), 0.01);
  EXPECT_EQ(down.ids[at(down, 150, 150)], floor_instance_id(0));
  // Level, row 250 (its centre 100.5 px below the image centre) sees the floor at
  // depth h * f / dy along the axis; f = 150 px for 90 degrees at 300 px.
  const core::Frame level = render(*r, pose_at(3, 0.5, 0, 0));
  EXPECT_NEAR(level.depth_m[at(level, 150, 250)], 1.576 * 150 / 100.5, 0.01);
  EXPECT_EQ(level.ids[at(level, 150, 250)], floor_instance_id(0));
  // The same height above the centre is the ceiling, 2.5 - 1.576 m up.
  EXPECT_NEAR(level.depth_m[at(level, 150, 49)], (2.5 - 1.576) * 150 / 100.5, 0.01);
  EXPECT_EQ(level.ids[at(level, 150, 49)], ceiling_instance_id(0));
}

TEST(Renderer, ThingsToTheRightAndAboveAppearToTheRightAndAtTheTop) {
  House h = test::one_room(6, 6);
  // Facing +x (yaw 90), the camera's right is -z; put a box there, high up.
  h.objects.push_back(make_object("Box|1", "Box", {4.5, 2.2, 2.2}, {0.4, 0.4, 0.4}));
  auto r = make_renderer(h, kBoxes);
  const core::Frame f = render(*r, pose_at(3, 3, 90));
  size_t n = 0;
  double mean_col = 0, mean_row = 0;
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col)
      if (f.ids[at(f, col, row)] == object_instance_id(0)) ++n, mean_col += col, mean_row += row;
  ASSERT_GT(n, 50u);
  EXPECT_GT(mean_col / double(n), 150);
  EXPECT_LT(mean_row / double(n), 150);
}

// [ids] ------------------------------------------------------------------------------------

TEST(Renderer, EveryPixelOfAnObjectProjectsInsideThatObjectsBox) {
  COGDDN_NEEDS_SHARED_DATA();
  for (const std::string& path : four_room_houses()) {
    SCOPED_TRACE(path);
    const House h = test::load_shared_house(path);
    auto r = make_renderer(h);
    size_t checked = 0;
    for (const core::Pose& start : reachable_view_poses(h, {6, 7, {0, 30}, 30}))
      for (int yaw = 0; yaw < 360; yaw += 60) {
        core::Pose pose = start;
        pose.yaw_deg = yaw;
        const core::Frame f = render(*r, pose);
        for (int row = 0; row < f.height; ++row)
          for (int col = 0; col < f.width; ++col) {
            const uint32_t id = f.ids[at(f, col, row)];
            auto ref = decode_instance_id(id);
            if (!ref || ref->kind != core::InstanceKind::Object) continue;
            const Object& o = h.objects[ref->index];
            const core::Vec3 p =
                pixel_to_world(r->camera(), pose, col + 0.5, row + 0.5, f.depth_m[at(f, col, row)]);
            const double c = std::cos(core::deg_to_rad(o.yaw_deg())),
                         s = std::sin(core::deg_to_rad(o.yaw_deg()));
            const core::Vec3 d = p - o.position;
            const double lx = d.x * c - d.z * s, lz = d.x * s + d.z * c;
            constexpr double kTol = 0.01;
            const bool inside = std::abs(lx) <= std::max(o.size_m.x, 0.01) / 2 + kTol &&
                                std::abs(d.y) <= std::max(o.size_m.y, 0.01) / 2 + kTol &&
                                std::abs(lz) <= std::max(o.size_m.z, 0.01) / 2 + kTol;
            ASSERT_TRUE(inside) << o.id << " at pixel " << col << "," << row << " of "
                                << core::to_string(pose) << ": local " << lx << "," << d.y << ","
                                << lz;
            ++checked;
          }
      }
    EXPECT_GT(checked, 10000u);
  }
}

TEST(Renderer, LabelsNameTheIdsInTheFrame) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_0.json");
  auto r = make_renderer(h);
  const core::Pose pose = *h.agent_start();
  const core::Frame f = render(*r, pose);
  const auto labels = r->labels(f);
  std::set<uint32_t> present(f.ids.begin(), f.ids.end());
  present.erase(0);
  ASSERT_EQ(labels.size(), present.size());
  for (const core::InstanceLabel& l : labels) {
    ASSERT_TRUE(present.count(l.id));
    auto ref = decode_instance_id(l.id);
    ASSERT_TRUE(ref);
    EXPECT_EQ(l.kind, ref->kind);
    if (l.kind == core::InstanceKind::Object) {
      EXPECT_EQ(l.category, h.objects[ref->index].category);
      EXPECT_EQ(l.object_id, h.objects[ref->index].id);
    }
    if (l.kind == core::InstanceKind::Wall) {
      EXPECT_EQ(l.category, "Wall");
    }
    if (l.kind == core::InstanceKind::Floor) {
      EXPECT_EQ(l.category, "Floor");
    }
  }
  // Doors and windows carry their asset's category.
  for (size_t j = 0; j < h.doors.size(); ++j) {
    const core::InstanceLabel* l = r->label(door_instance_id(j));
    ASSERT_NE(l, nullptr);
    EXPECT_TRUE(l->category == "Doorway" || l->category == "Doorframe") << l->category;
  }
  for (size_t j = 0; j < h.windows.size(); ++j) {
    const core::InstanceLabel* l = r->label(window_instance_id(j));
    ASSERT_NE(l, nullptr);
    EXPECT_EQ(l->category, "Window");
  }
  EXPECT_EQ(r->label(0), nullptr);
  EXPECT_EQ(r->label(object_instance_id(h.objects.size())), nullptr);
}

// [determinism and culling] -----------------------------------------------------------------

TEST(Renderer, SameHouseAndPoseRenderByteIdenticalFrames) {
  COGDDN_NEEDS_SHARED_DATA();
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_2.json");
  auto first = make_renderer(h);
  auto second = make_renderer(h);
  for (const core::Pose& pose : reachable_view_poses(h, {8, 3, {0, 30}, 30})) {
    const core::Frame a = render(*first, pose);
    const core::Frame again = render(*first, pose);
    const core::Frame b = render(*second, pose);
    EXPECT_TRUE(same_frame(a, again)) << core::to_string(pose);
    EXPECT_TRUE(same_frame(a, b)) << core::to_string(pose);
  }
}

// Pixels where two renders differ, and how many of them show an object, door or window in
// either; structure seams (zero-thickness walls meeting at a corner) may differ by a pixel.
struct FrameDiff {
  size_t pixels = 0, things = 0;
};
FrameDiff diff(const core::Frame& a, const core::Frame& b) {
  FrameDiff d;
  auto thing = [](uint32_t id) {
    auto ref = decode_instance_id(id);
    return ref &&
           (ref->kind == core::InstanceKind::Object || ref->kind == core::InstanceKind::Door ||
            ref->kind == core::InstanceKind::Window);
  };
  for (size_t i = 0; i < a.pixel_count(); ++i) {
    const bool same = a.ids[i] == b.ids[i] &&
                      std::memcmp(&a.depth_m[i], &b.depth_m[i], sizeof(float)) == 0 &&
                      std::equal(&a.rgb[3 * i], &a.rgb[3 * i + 3], &b.rgb[3 * i]);
    if (same) continue;
    ++d.pixels;
    if (thing(a.ids[i]) || thing(b.ids[i])) ++d.things;
  }
  return d;
}

TEST(Renderer, CullingNeverHidesAnythingVisible) {
  COGDDN_NEEDS_SHARED_DATA();
  for (const std::string& path : four_room_houses()) {
    SCOPED_TRACE(path);
    const House h = test::load_shared_house(path);
    auto culled = make_renderer(h);
    auto full = make_renderer(h);
    full->set_culling(false);
    size_t drawn = 0, total = 0;
    for (const core::Pose& pose : reachable_view_poses(h, {24, 11, {-30, 0, 30, 60}, 30})) {
      const FrameDiff d = diff(render(*culled, pose), render(*full, pose));
      EXPECT_EQ(d.things, 0u) << core::to_string(pose);
      EXPECT_LE(d.pixels, 4u) << core::to_string(pose);
      drawn += culled->last_stats().triangles;
      total += full->last_stats().triangles;
    }
    // ...while drawing well under the whole house.
    EXPECT_LT(double(drawn), 0.6 * double(total));
  }
}

TEST(Renderer, FromInsideEachRoomSeesItsOwnFaceOfEveryWall) {
  COGDDN_NEEDS_SHARED_DATA();
  // Shared walls come once per side and exterior walls once more outside, all in one plane;
  // only the face turned to the camera may show.
  const House two = test::two_rooms_no_door();
  auto r = make_renderer(two, kBoxes);
  const core::Frame f = render(*r, pose_at(2, 2, 90));
  const auto centre = decode_instance_id(f.ids[at(f, 150, 150)]);
  ASSERT_TRUE(centre && centre->kind == core::InstanceKind::Wall);
  EXPECT_EQ(two.walls[centre->index].room_id, "room|1");
  for (const std::string& path : four_room_houses()) {
    SCOPED_TRACE(path);
    const House h = test::load_shared_house(path);
    auto renderer = make_renderer(h);
    for (const core::Pose& pose : reachable_view_poses(h, {12, 5, {0, 30}, 30})) {
      const core::Frame g = render(*renderer, pose);
      for (uint32_t id : std::set<uint32_t>(g.ids.begin(), g.ids.end())) {
        auto ref = decode_instance_id(id);
        if (!ref || ref->kind != core::InstanceKind::Wall) continue;
        EXPECT_NE(h.walls[ref->index].id.rfind("wall|exterior|", 0), 0u)
            << h.walls[ref->index].id << " seen from " << core::to_string(pose);
      }
    }
  }
}

TEST(Renderer, DistantObjectsDrawTheirSimplifiedMeshes) {
  House h = test::one_room(4, 24);
  const core::Category& sofa = *core::CategoryTable::builtin().find("Sofa");
  h.objects.push_back(make_object("Sofa|far", "Sofa", {2, sofa.typical_size_m.y / 2, 20},
                                  sofa.typical_size_m, 180));
  CameraSpec full_detail;
  full_detail.lod_below_px = 0;
  const MeshLookup library = [](const std::string& c, const std::string& id) -> const Mesh& {
    return meshes().mesh_for(c, id);
  };
  auto lod = make_renderer(h, library);
  auto full = make_renderer(h, library, osmesa(), full_detail);
  const core::Pose pose = pose_at(2, 1, 0, 0);
  const core::Frame a = render(*lod, pose), b = render(*full, pose);
  EXPECT_LT(lod->last_stats().triangles, full->last_stats().triangles);
  const auto pixels = [](const core::Frame& f) {
    return std::count(f.ids.begin(), f.ids.end(), object_instance_id(0));
  };
  EXPECT_GT(pixels(a), 20);
  EXPECT_NEAR(double(pixels(a)), double(pixels(b)), 0.2 * double(pixels(b)));
}

// [categories and openings] -----------------------------------------------------------------

TEST(Renderer, EveryCategoryRendersFromAPoseFacingIt) {
  const core::CategoryTable& table = core::CategoryTable::builtin();
  ASSERT_EQ(table.size(), 109u);
  for (const core::Category& c : table.all()) {
    SCOPED_TRACE(c.name);
    House h = test::one_room(6, 6);
    const core::Vec3 size = c.typical_size_m;
    // At eye height, straight ahead, its near side 0.25 m from the camera: a pen is a few
    // pixels thick, a bed fits in view.
    const double ahead_m = 0.25 + std::max({size.x, size.y, size.z});
    h.objects.push_back(make_object(c.name + "|1", c.name, {3, 1.576, 0.5 + ahead_m}, size));
    auto r = make_renderer(h);
    const core::Frame f = render(*r, pose_at(3, 0.5, 0, 0));
    const size_t pixels = size_t(std::count(f.ids.begin(), f.ids.end(), object_instance_id(0)));
    EXPECT_GT(pixels, 0u);
    const auto labels = r->labels(f);
    EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
                            [&](const core::InstanceLabel& l) { return l.category == c.name; }));
  }
}

TEST(Renderer, DoorHoleShowsWhatIsBehindIt) {
  House open = test::two_rooms_with_door();  // door in x = 4 at z in [1.5, 2.5], 2.1 m high
  open.objects.push_back(make_object("Box|1", "Box", {6, 1.2, 2}, {1, 2.4, 1}));
  House closed = test::two_rooms_no_door();
  closed.objects = open.objects;
  const core::Pose pose = pose_at(2, 2, 90);  // in room 1, facing the door
  auto through = make_renderer(open, kBoxes);
  const core::Frame f = render(*through, pose);
  EXPECT_EQ(f.ids[at(f, 150, 150)], object_instance_id(0));
  EXPECT_NEAR(f.depth_m[at(f, 150, 150)], 3.5, 0.01);
  // Beside the hole the wall stands 2 m away, and the frame round the hole shows the door.
  EXPECT_EQ(decode_instance_id(f.ids[at(f, 10, 150)])->kind, core::InstanceKind::Wall);
  EXPECT_NEAR(f.depth_m[at(f, 10, 150)], 2.0, 0.01);
  std::set<uint32_t> ids(f.ids.begin(), f.ids.end());
  EXPECT_TRUE(ids.count(door_instance_id(0)));
  auto walled = make_renderer(closed, kBoxes);
  const core::Frame g = render(*walled, pose);
  EXPECT_EQ(decode_instance_id(g.ids[at(g, 150, 150)])->kind, core::InstanceKind::Wall);
  EXPECT_NEAR(g.depth_m[at(g, 150, 150)], 2.0, 0.01);
}

TEST(Renderer, WindowShowsItsPaneUnderTheWindowsId) {
  House h = test::one_room(4, 4);
  // In the wall z = 4 (room|1's wall from (0,4) to (4,4)), 1 m wide, 0.9..2.0 m up.
  h.windows.push_back(make_hole(h, "window|1|0", "Window_Hung_36x32", {0, 4}, {4, 4}, "room|1",
                                "room|1", 1.5, 2.5, 0.9, 2.0));
  h.windows.back().wall1 = h.windows.back().wall0;
  auto r = make_renderer(h, kBoxes);
  const core::Frame f = render(*r, pose_at(2, 2, 0));
  EXPECT_EQ(f.ids[at(f, 150, 150)], window_instance_id(0));
  EXPECT_NEAR(f.depth_m[at(f, 150, 150)], 2.0, 0.01);
  EXPECT_EQ(r->label(window_instance_id(0))->category, "Window");
}

TEST(Renderer, RejectsACameraItCannotDraw) {
  const House h = test::one_room();
  CameraSpec bad;
  bad.width = 0;
  EXPECT_FALSE(Renderer::create(h, kBoxes, osmesa(), bad).ok());
  bad = {};
  bad.near_m = 0;
  EXPECT_FALSE(Renderer::create(h, kBoxes, osmesa(), bad).ok());
  EXPECT_FALSE(Renderer::create(h, kBoxes, nullptr).ok());
}

// [GLFW] -----------------------------------------------------------------------------------

#ifdef COGDDN_HAVE_GLFW
// A private X server for the test, found through -displayfd so it never collides.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) return;
    const std::string fd = std::to_string(fds[1]);
    const char* argv[] = {"Xvfb",       "-displayfd", fd.c_str(), "-screen", "0",
                          "640x480x24", "-nolisten",  "tcp",      nullptr};
    if (posix_spawnp(&pid_, "Xvfb", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
      pid_ = -1;
    close(fds[1]);
    if (pid_ > 0) {
      pollfd p{fds[0], POLLIN, 0};
      char buf[16] = {0};
      if (poll(&p, 1, 10000) == 1 && read(fds[0], buf, sizeof buf - 1) > 0)
        display_ = ":" + std::string(buf, strcspn(buf, "\n"));
    }
    close(fds[0]);
  }
  ~Xvfb() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

TEST(Renderer, GlfwWindowDrawsTheSameImageAsOsMesa) {
  COGDDN_NEEDS_SHARED_DATA();
  std::unique_ptr<Xvfb> server;
  if (!std::getenv("DISPLAY")) {
    server = std::make_unique<Xvfb>();
    if (server->display().empty()) GTEST_SKIP() << "no DISPLAY and Xvfb would not start";
    setenv("DISPLAY", server->display().c_str(), 1);
  }
  auto window = GlfwContext::create({320, 240, "renderer test", false});
  if (!window) {
    if (server) unsetenv("DISPLAY");
    GTEST_SKIP() << window.error().message();
  }
  const House h = test::load_shared_house("zhiyuan-gao_procthor/houses_20/house_0.json");
  {
    auto on_window = make_renderer(
        h,
        [](const std::string& c, const std::string& id) -> const Mesh& {
          return meshes().mesh_for(c, id);
        },
        *window);
    auto on_osmesa = make_renderer(h);
    for (const core::Pose& pose : reachable_view_poses(h, {6, 5, {0, 30}, 30})) {
      const core::Frame a = render(*on_window, pose);
      const core::Frame b = render(*on_osmesa, pose);  // switches contexts every frame
      ASSERT_EQ(a.ids, b.ids) << core::to_string(pose);
      size_t differing = 0;
      for (size_t i = 0; i < a.rgb.size(); ++i)
        differing += std::abs(int(a.rgb[i]) - int(b.rgb[i])) > 1;
      EXPECT_LE(differing, a.rgb.size() / 1000) << core::to_string(pose);
      for (size_t i = 0; i < a.depth_m.size(); ++i)
        if (std::isfinite(a.depth_m[i]) || std::isfinite(b.depth_m[i])) {
          ASSERT_NEAR(a.depth_m[i], b.depth_m[i], 1e-4);
        }
    }
  }
  window->reset();
  if (server) unsetenv("DISPLAY");
}
#endif

}  // namespace
}  // namespace cogddn::sim
