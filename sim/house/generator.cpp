// Sections: [materials] [rooms and walls] [doors and windows] [objects] [parameters]
// [generate_house]
#include "sim/house/generator.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "sim/house/floor_plan.h"
#include "sim/house/furnish.h"
#include "sim/house/hidden_objects.h"
#include "sim/house/room_spec.h"

namespace cogddn::sim {

namespace {

using gen::from_mm;
using gen::PlanHole;
using gen::PlanWall;
using gen::to_metres;
using gen::Units;

// ---- [materials] ------------------------------------------------------------------------

struct Material {
  const char* name;
  double r, g, b;
};

constexpr Material kTileFloors[] = {{"CeramicTileGrey", 0.72, 0.72, 0.70},
                                    {"CeramicTileBeige", 0.80, 0.74, 0.62},
                                    {"SlateTileDark", 0.35, 0.36, 0.38},
                                    {"TerracottaTile", 0.70, 0.42, 0.30}};
constexpr Material kBathFloors[] = {{"BathTileWhite", 0.90, 0.90, 0.90},
                                    {"BathTileBlue", 0.62, 0.72, 0.80},
                                    {"MosaicTileTeal", 0.45, 0.65, 0.65},
                                    {"MarbleTile", 0.86, 0.84, 0.80}};
constexpr Material kWoodFloors[] = {
    {"OakPlanks", 0.65, 0.48, 0.30},   {"WalnutPlanks", 0.42, 0.30, 0.20},
    {"PinePlanks", 0.78, 0.62, 0.42},  {"GreyCarpet", 0.55, 0.55, 0.55},
    {"BeigeCarpet", 0.76, 0.70, 0.60}, {"CherryParquet", 0.55, 0.30, 0.22}};
constexpr Material kWallPaints[] = {
    {"PaintWhite", 0.93, 0.93, 0.91}, {"PaintCream", 0.95, 0.91, 0.80},
    {"PaintSage", 0.74, 0.80, 0.70},  {"PaintSky", 0.72, 0.82, 0.90},
    {"PaintBlush", 0.92, 0.80, 0.78}, {"PaintGrey", 0.78, 0.78, 0.78},
    {"PaintSand", 0.88, 0.82, 0.70},  {"PaintLavender", 0.82, 0.78, 0.88},
    {"PaintMint", 0.78, 0.90, 0.82},  {"PaintTerracotta", 0.85, 0.62, 0.50}};
constexpr Material kExteriors[] = {{"BrickRed", 0.62, 0.40, 0.32},
                                   {"StuccoWhite", 0.90, 0.88, 0.84},
                                   {"SidingGrey", 0.60, 0.62, 0.64}};

// Colours are written with four decimals so the text is short and stable.
double round4(double v) {
  return double(std::llround(v * 10000.0)) / 10000.0;
}

Json colour(double r, double g, double b) {
  auto c = [](double v) { return round4(std::clamp(v, 0.0, 1.0)); };
  return Json{{"r", c(r)}, {"g", c(g)}, {"b", c(b)}};
}

// A palette entry with its colour nudged a little, so houses differ beyond the palette.
Json material(const Material& m, core::Rng& rng) {
  auto jitter = [&] { return gen::draw_thousandths(rng, -40, 40); };
  const double r = m.r + jitter(), g = m.g + jitter(), b = m.b + jitter();
  return Json{{"name", m.name}, {"color", colour(r, g, b)}};
}

// Hands out palette entries without repeats until the palette is used up, so neighbouring
// rooms rarely share a colour.
template <size_t N>
class PaletteDeck {
 public:
  explicit PaletteDeck(const Material (&palette)[N]) : palette_(palette) {}
  const Material& draw(core::Rng& rng) {
    if (next_ == 0) {
      for (size_t i = 0; i < N; ++i) order_[i] = i;
      rng.shuffle(std::span<size_t>(order_, N));
    }
    const Material& m = palette_[order_[next_]];
    next_ = (next_ + 1) % N;
    return m;
  }

 private:
  const Material (&palette_)[N];
  size_t order_[N] = {};
  size_t next_ = 0;
};

// ---- [rooms and walls] ------------------------------------------------------------------

Json point_json(double x, double y, double z) {
  return Json{{"x", x}, {"y", y}, {"z", z}};
}

// Wall ids carry their end points with two decimals, the smaller point first (ProcTHOR's
// form); rooms lie on a 0.25 m lattice, so the decimals are exact.
std::string hundredths(Units u) {
  const long long h = (long long)(u / (gen::kUnitsPerMetre / 100));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%lld.%02lld", h < 0 ? "-" : "", std::llabs(h) / 100,
                std::llabs(h) % 100);
  return buf;
}

std::string room_id(const gen::PlanRoom& r) {
  return "room|" + std::to_string(r.number);
}

std::string wall_id(const gen::FloorPlan& plan, const PlanWall& w) {
  gen::PointU a = w.start, b = w.end;
  if (b.x < a.x || (b.x == a.x && b.z < a.z)) std::swap(a, b);
  const std::string owner =
      w.room < 0 ? "exterior" : std::to_string(plan.rooms[size_t(w.room)].number);
  return "wall|" + owner + "|" + hundredths(a.x) + "|" + hundredths(a.z) + "|" + hundredths(b.x) +
         "|" + hundredths(b.z);
}

void add_rooms_and_walls(const gen::FloorPlan& plan, core::Rng& rng, House& house) {
  PaletteDeck tiles(kTileFloors), baths(kBathFloors);
  PaletteDeck woods(kWoodFloors);
  PaletteDeck paints(kWallPaints);
  std::vector<Json> wall_materials;
  for (const gen::PlanRoom& r : plan.rooms) {
    Room room;
    room.id = room_id(r);
    room.room_type = std::string(core::room_type_name(r.type));
    for (auto [x, z] : {std::pair{r.rect.x0, r.rect.z0},
                        {r.rect.x0, r.rect.z1},
                        {r.rect.x1, r.rect.z1},
                        {r.rect.x1, r.rect.z0}})
      room.floor_polygon.push_back({to_metres(x), 0.0, to_metres(z)});
    const Material& floor = r.type == core::RoomType::Kitchen    ? tiles.draw(rng)
                            : r.type == core::RoomType::Bathroom ? baths.draw(rng)
                                                                 : woods.draw(rng);
    room.extra = Json{{"floorMaterial", material(floor, rng)},
                      {"ceilings", Json::array()},
                      {"children", Json::array()}};
    house.rooms.push_back(std::move(room));
    wall_materials.push_back(material(paints.draw(rng), rng));
  }
  const Json exterior = material(kExteriors[rng.below(std::size(kExteriors))], rng);
  const double h = to_metres(plan.wall_height);
  for (const PlanWall& w : plan.walls) {
    Wall wall;
    wall.id = wall_id(plan, w);
    wall.room_id = w.room < 0 ? "exterior" : room_id(plan.rooms[size_t(w.room)]);
    const double x0 = to_metres(w.start.x), z0 = to_metres(w.start.z);
    const double x1 = to_metres(w.end.x), z1 = to_metres(w.end.z);
    wall.polygon = {{x0, 0.0, z0}, {x1, 0.0, z1}, {x0, h, z0}, {x1, h, z1}};
    wall.extra = Json{{"material", w.room < 0 ? exterior : wall_materials[size_t(w.room)]}};
    house.walls.push_back(std::move(wall));
  }
}

// ---- [doors and windows] ----------------------------------------------------------------

WallHole make_hole(const gen::FloorPlan& plan, const House& house, const PlanHole& h,
                   const std::string& id, const std::string& asset) {
  WallHole hole;
  hole.id = id;
  hole.asset_id = asset;
  hole.room0 = room_id(plan.rooms[size_t(h.room0)]);
  hole.room1 = room_id(plan.rooms[size_t(h.room1)]);
  hole.wall0 = house.walls[size_t(h.wall0)].id;
  hole.wall1 = house.walls[size_t(h.wall1)].id;
  const auto [t0, t1] = gen::hole_span_on_wall(plan.walls[size_t(h.wall0)], h.lo, h.hi);
  hole.hole_min = {to_metres(t0), to_metres(h.y0), 0.0};
  hole.hole_max = {to_metres(t1), to_metres(h.y1), 0.0};
  hole.asset_position = {to_metres((t0 + t1) / 2), to_metres((h.y0 + h.y1) / 2), 0.0};
  return hole;
}

void add_doors_and_windows(const gen::FloorPlan& plan, House& house) {
  for (const PlanHole& h : plan.doors) {
    const int a = plan.rooms[size_t(h.room0)].number, b = plan.rooms[size_t(h.room1)].number;
    const std::string id = h.exterior ? "door|1|" + std::to_string(a)
                                      : "door|" + std::to_string(std::min(a, b)) + "|" +
                                            std::to_string(std::max(a, b));
    const std::string asset =
        std::string(h.frame_only ? "Doorframe" : "Doorway") + "_cg" + std::to_string(h.variant);
    WallHole hole = make_hole(plan, house, h, id, asset);
    // A front door is shut (ProcTHOR's form); inner doors stand open; a frame has no leaf.
    if (!h.frame_only)
      hole.extra = Json{{"openable", !h.exterior}, {"openness", h.exterior ? 0 : 1}};
    house.doors.push_back(std::move(hole));
  }
  std::vector<int> per_room(plan.rooms.size(), 0);
  for (const PlanHole& h : plan.windows) {
    const std::string id = "window|" + std::to_string(plan.rooms[size_t(h.room0)].number) + "|" +
                           std::to_string(per_room[size_t(h.room0)]++);
    house.windows.push_back(make_hole(plan, house, h, id, "Window_cg" + std::to_string(h.variant)));
  }
}

// ---- [objects] --------------------------------------------------------------------------

void add_objects(const gen::FloorPlan& plan, const gen::Furnishing& f,
                 const core::CategoryTable& table, House& house) {
  std::vector<std::vector<int>> children(f.objects.size());
  std::vector<int> top;
  for (int i = 0; i < int(f.objects.size()); ++i) {
    const int p = f.objects[size_t(i)].parent;
    (p < 0 ? top : children[size_t(p)]).push_back(i);
  }
  std::vector<int> per_room(plan.rooms.size(), 0);
  auto emit = [&](auto& self, int i, int parent) -> void {
    const gen::PlacedObject& p = f.objects[size_t(i)];
    const core::Category& cat = table.at(p.category);
    Object o;
    o.id = cat.name + "|" + std::to_string(plan.rooms[size_t(p.room)].number) + "|" +
           std::to_string(per_room[size_t(p.room)]++);
    o.asset_id = cat.name + "_cg" + std::to_string(p.variant);
    o.position = {to_metres(p.center.x), to_metres(p.y_center), to_metres(p.center.z)};
    o.rotation_deg = {0.0, double(p.yaw_deg), 0.0};
    o.parent = parent;
    o.lists_children = !children[size_t(i)].empty();
    o.extra = Json{{"kinematic", !cat.pickupable}};
    o.category = cat.name;
    o.size_m = cat.variants_m[size_t(p.variant)];
    const int self_index = int(house.objects.size());
    house.objects.push_back(std::move(o));
    for (int c : children[size_t(i)]) self(self, c, self_index);
  };
  for (int i : top) emit(emit, i, -1);
}

// ---- [parameters] -----------------------------------------------------------------------

Json shadow(double bias, const char* type) {
  return Json{{"bias", bias},    {"nearPlane", 0.2},
              {"normalBias", 0}, {"resolution", "FromQualitySettings"},
              {"strength", 1},   {"type", type}};
}

Json procedural_parameters(const gen::FloorPlan& plan, core::Rng& rng) {
  Json lights = Json::array();
  lights.push_back(Json{{"id", "DirectionalLight"},
                        {"type", "directional"},
                        {"intensity", 1},
                        {"indirectMultiplier", 1.0},
                        {"position", point_json(0.84, 0.1855, -1.09)},
                        {"rotation", point_json(66, 75, 0)},
                        {"rgb", colour(1.0, 1.0, 1.0)},
                        {"shadow", shadow(0, "Soft")}});
  const double light_y = to_metres(plan.wall_height - from_mm(200));
  for (const gen::PlanRoom& r : plan.rooms) {
    const gen::PointU c = r.rect.center();
    const double warm = gen::draw_thousandths(rng, 0, 300);
    lights.push_back(Json{{"id", "light_" + std::to_string(r.number)},
                          {"type", "point"},
                          {"intensity", gen::draw_thousandths(rng, 400, 600)},
                          {"range", 15},
                          {"position", point_json(to_metres(c.x), light_y, to_metres(c.z))},
                          {"rgb", colour(1.0, 1.0 - 0.5 * warm, 1.0 - warm)},
                          {"shadow", shadow(0.05, "Soft")}});
  }
  const Material ceiling{"CeilingPaint", 0.95, 0.95, 0.93};
  return Json{{"ceilingMaterial", material(ceiling, rng)},
              {"floorColliderThickness", 1.0},
              {"lights", lights},
              {"receptacleHeight", 0.7},
              {"reflections", Json::array()},
              {"skyboxId", "SkyGarden"}};
}

Json metadata(const GeneratorSpec& spec, const gen::FloorPlan& plan, const gen::Furnishing& f) {
  Json agent{{"horizon", 30},
             {"position", point_json(to_metres(f.agent.x), 0.95, to_metres(f.agent.z))},
             {"rotation", point_json(0, f.agent_yaw_deg, 0)},
             {"standing", true}};
  return Json{{"schema", "1.0.0"},
              {"roomSpecId", plan.spec_id},
              {"agent", agent},
              {"warnings", Json::object()},
              {"generator", Json{{"name", "cogddn"},
                                 {"version", generator_version(spec)},
                                 {"seed", spec.seed},
                                 {"rooms", spec.rooms}}}};
}

}  // namespace

// ---- [generate_house] -------------------------------------------------------------------

int generator_version(const GeneratorSpec& spec) {
  return spec.hidden_objects ? kGeneratorVersion : 1;
}

std::string generator_ref(const GeneratorSpec& spec) {
  return "gen:" + std::to_string(spec.seed) + (spec.rooms ? ":" + std::to_string(spec.rooms) : "") +
         (spec.hidden_objects ? "" : ":nohidden");
}

core::Result<House> generate_house(const GeneratorSpec& spec, const core::CategoryTable& table) {
  const std::string source = generator_ref(spec);
  if (spec.rooms < 0 || spec.rooms > 8)
    return core::Error{source, "rooms must be 0 (drawn from the room-spec mix) or 1 to 8, not " +
                                   std::to_string(spec.rooms)};
  // Independent streams, so that a change to furnishing leaves floor plans as they were.
  core::Rng plan_rng(core::derive_seed(spec.seed, core::hash_string("floor plan")));
  core::Rng furniture_rng(core::derive_seed(spec.seed, core::hash_string("furniture")));
  core::Rng look_rng(core::derive_seed(spec.seed, core::hash_string("materials")));

  const gen::RoomSpec& room_spec = gen::choose_room_spec(plan_rng, spec.rooms);
  auto plan = gen::make_floor_plan(room_spec, plan_rng, table);
  if (!plan) return plan.error().within(source);
  gen::Furnishing furnishing = gen::furnish(*plan, furniture_rng, table);
  if (spec.hidden_objects) {
    core::Rng hidden_rng(core::derive_seed(spec.seed, core::hash_string("hidden objects")));
    gen::enclose_small_objects(furnishing, hidden_rng, table, gen::kProcThorEnclosedShare);
  }

  House house;
  house.source = source;
  add_rooms_and_walls(*plan, look_rng, house);
  add_doors_and_windows(*plan, house);
  add_objects(*plan, furnishing, table, house);
  mark_enclosed_objects(house, table);
  house.procedural_parameters = procedural_parameters(*plan, look_rng);
  house.metadata = metadata(spec, *plan, furnishing);
  return house;
}

}  // namespace cogddn::sim
