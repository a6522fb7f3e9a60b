#include "sim/house/procthor_io.h"

#include <zlib.h>

#include <fstream>
#include <set>

namespace cogddn::sim {

using core::Error;
using core::JsonError;
using core::JsonView;

namespace {

// Metres for positions, degrees for rotations. ProcTHOR houses span tens of metres; beyond
// this a file is broken, and its numbers would overflow the navigation raster's cell indices.
constexpr double kMaxCoordinate = 1e4;

Vec3 read_vec3(const JsonView& v) {
  const auto coordinate = [](const JsonView& c) {
    return c.number_in(-kMaxCoordinate, kMaxCoordinate);
  };
  return {coordinate(v["x"]), v.get("y") ? coordinate(v["y"]) : 0.0, coordinate(v["z"])};
}

Json write_vec3(const Vec3& p) {
  return Json{{"x", p.x}, {"y", p.y}, {"z", p.z}};
}

// Everything of `obj` except the keys the model types itself.
Json extras(const Json& obj, std::initializer_list<const char*> typed) {
  Json out = Json::object();
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* k : typed) known = known || it.key() == k;
    if (!known) out[it.key()] = it.value();
  }
  return out;
}

std::vector<Vec3> read_polygon(const JsonView& v, size_t min_points, const char* what) {
  const size_t n = v.size();
  if (n < min_points)
    v.fail("needs at least " + std::to_string(min_points) + " points (" + what + "), has " +
           std::to_string(n));
  std::vector<Vec3> pts;
  for (size_t i = 0; i < n; ++i) pts.push_back(read_vec3(v.at(i)));
  return pts;
}

void read_objects(const JsonView& list, int parent, const AssetResolver& assets, House& house,
                  std::set<std::string>& ids) {
  for (size_t i = 0; i < list.size(); ++i) {
    JsonView o = list.at(i);
    Object obj;
    obj.id = o["id"].str();
    if (!ids.insert(obj.id).second) o["id"].fail("duplicate object id \"" + obj.id + "\"");
    obj.asset_id = o["assetId"].str();
    obj.position = read_vec3(o["position"]);
    obj.rotation_deg = o.get("rotation") ? read_vec3(o["rotation"]) : Vec3{};
    obj.parent = parent;
    obj.lists_children = o.has("children");
    obj.extra = extras(o.raw(), {"id", "assetId", "position", "rotation", "children"});
    auto info = assets.resolve(obj.asset_id);
    if (!info) o["assetId"].fail(info.error().what);
    obj.category = info->category;
    obj.size_m = info->size_m;
    const int self = int(house.objects.size());
    house.objects.push_back(std::move(obj));
    if (auto children = o.get("children")) read_objects(*children, self, assets, house, ids);
  }
}

WallHole read_hole(const JsonView& h, const House& house) {
  WallHole hole;
  hole.id = h["id"].str();
  hole.asset_id = h["assetId"].str();
  hole.room0 = h["room0"].str();
  hole.room1 = h["room1"].str();
  hole.wall0 = h["wall0"].str();
  hole.wall1 = h["wall1"].str();
  // ProcTHOR writes doors before their exterior walls exist (its partial stages do), so
  // only an interior face must be present.
  for (const auto& [key, value] : {std::pair{"wall0", &hole.wall0}, {"wall1", &hole.wall1}})
    if (!house.find_wall(*value) && value->rfind("wall|exterior", 0) != 0)
      h[key].fail("no wall \"" + *value + "\" in this house");
  for (const auto& [key, value] : {std::pair{"room0", &hole.room0}, {"room1", &hole.room1}})
    if (!house.find_room(*value)) h[key].fail("no room \"" + *value + "\" in this house");
  JsonView poly = h["holePolygon"];
  if (poly.size() != 2) poly.fail("needs exactly 2 points (min and max corner)");
  hole.hole_min = read_vec3(poly.at(0));
  hole.hole_max = read_vec3(poly.at(1));
  if (hole.hole_max.x <= hole.hole_min.x || hole.hole_max.y <= hole.hole_min.y)
    poly.fail("max corner must lie right of and above the min corner");
  hole.asset_position = h.get("assetPosition") ? read_vec3(h["assetPosition"]) : Vec3{};
  hole.extra = extras(h.raw(), {"id", "assetId", "room0", "room1", "wall0", "wall1", "holePolygon",
                                "assetPosition"});
  return hole;
}

Json write_objects(const House& house, int parent, size_t& next) {
  Json list = Json::array();
  while (next < house.objects.size() && house.objects[next].parent == parent) {
    const size_t self = next++;
    const Object& o = house.objects[self];
    Json j = o.extra;
    j["id"] = o.id;
    j["assetId"] = o.asset_id;
    j["position"] = write_vec3(o.position);
    j["rotation"] = write_vec3(o.rotation_deg);
    Json children = write_objects(house, int(self), next);
    if (!children.empty() || o.lists_children) j["children"] = std::move(children);
    list.push_back(std::move(j));
  }
  return list;
}

}  // namespace

core::Result<House> parse_house(const Json& json, const std::string& source,
                                const AssetResolver& assets) {
  House house;
  house.source = source;
  try {
    JsonView root(json, "");
    if (!root.is_object()) root.fail("a house must be a JSON object");
    if (auto meta = root.get("metadata")) {
      if (!meta->is_object()) meta->fail("expected an object");
      if (auto schema = meta->get("schema")) {
        const std::string s = schema->str();
        if (s.rfind("1.", 0) != 0) schema->fail("unsupported schema \"" + s + "\" (reads 1.x)");
      }
      // House::agent_start reads these; check them here so a bad start pose is a load error.
      if (auto agent = meta->get("agent")) {
        if (!agent->is_object()) agent->fail("expected an object");
        if (auto position = agent->get("position")) (void)read_vec3(*position);
        if (auto rotation = agent->get("rotation")) (void)read_vec3(*rotation);
        if (auto horizon = agent->get("horizon")) (void)horizon->number_in(-90, 90);
      }
      house.metadata = meta->raw();
    }
    if (auto pp = root.get("proceduralParameters")) house.procedural_parameters = pp->raw();

    JsonView rooms = root["rooms"];
    std::set<std::string> room_ids;
    for (size_t i = 0; i < rooms.size(); ++i) {
      JsonView r = rooms.at(i);
      Room room;
      room.id = r["id"].str();
      if (!room_ids.insert(room.id).second) r["id"].fail("duplicate room id \"" + room.id + "\"");
      room.room_type = r["roomType"].str();
      room.floor_polygon = read_polygon(r["floorPolygon"], 3, "a floor");
      if (room.area_m2() < 1e-6) r["floorPolygon"].fail("has no area");
      room.extra = extras(r.raw(), {"id", "roomType", "floorPolygon"});
      house.rooms.push_back(std::move(room));
    }

    JsonView walls = root["walls"];
    for (size_t i = 0; i < walls.size(); ++i) {
      JsonView w = walls.at(i);
      Wall wall;
      wall.id = w["id"].str();
      wall.room_id = w["roomId"].str();
      wall.polygon = read_polygon(w["polygon"], 4, "two at the floor, two at the ceiling");
      if (core::distance(wall.start(), wall.end()) < 1e-6) w["polygon"].fail("has zero length");
      wall.extra = extras(w.raw(), {"id", "roomId", "polygon"});
      house.walls.push_back(std::move(wall));
    }

    for (auto [key, list, was_null] : {std::tuple{"doors", &house.doors, &house.doors_null},
                                       {"windows", &house.windows, &house.windows_null}}) {
      if (!root.has(key)) continue;
      JsonView holes = root[key];
      if (holes.is_null()) {
        *was_null = true;
        continue;
      }
      for (size_t i = 0; i < holes.size(); ++i) list->push_back(read_hole(holes.at(i), house));
    }

    std::set<std::string> ids;
    if (auto objects = root.get("objects")) read_objects(*objects, -1, assets, house, ids);
    mark_enclosed_objects(house, assets.table());
    house.extra = extras(json, {"rooms", "walls", "doors", "windows", "objects",
                                "proceduralParameters", "metadata"});
  } catch (const JsonError& e) {
    return e.error().within(source);
  }
  return house;
}

core::Result<House> load_house(const std::string& ref, const AssetResolver& assets) {
  if (auto hash = ref.rfind('#'); hash != std::string::npos) {
    const std::string index = ref.substr(hash + 1);
    if (!index.empty() && index.find_first_not_of("0123456789") == std::string::npos)
      return load_house_from_collection(ref.substr(0, hash), std::stoul(index), assets);
  }
  const bool lines = ref.ends_with(".jsonl") || ref.ends_with(".jsonl.gz");
  if (lines) return load_house_from_collection(ref, 0, assets);
  auto json = core::read_json_file(ref);
  if (!json) return json.error();
  return parse_house(*json, ref, assets);
}

namespace {
// Calls `visit(index, line)` for each non-empty line until it returns false.
template <class Visit>
core::Status for_each_line(const std::string& path, Visit visit) {
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files too
  if (!f) return Error{path, "cannot open file"};
  std::string line;
  char buf[1 << 16];
  size_t index = 0;
  bool go = true;
  while (go) {
    const char* got = gzgets(f, buf, sizeof buf);
    if (got) line += got;
    const bool at_end = !got;
    if (at_end || (!line.empty() && line.back() == '\n')) {
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      if (!line.empty()) go = visit(index++, line);
      line.clear();
    }
    if (at_end) break;
  }
  int err = 0;
  const char* msg = gzerror(f, &err);
  gzclose(f);
  if (err < 0) return Error{path, std::string("read error: ") + msg};
  return core::Ok{};
}
}  // namespace

core::Result<House> load_house_from_collection(const std::string& path, size_t index,
                                               const AssetResolver& assets) {
  std::optional<core::Result<House>> found;
  auto status = for_each_line(path, [&](size_t i, const std::string& line) {
    if (i != index) return true;
    const std::string source = path + "#" + std::to_string(index);
    auto json = core::parse_json_text(line, source);
    found = json ? parse_house(*json, source, assets) : core::Result<House>(json.error());
    return false;
  });
  if (!status) return status.error();
  if (!found) return Error{path, "has no house #" + std::to_string(index)};
  return std::move(*found);
}

core::Result<size_t> count_collection(const std::string& path) {
  size_t n = 0;
  auto status = for_each_line(path, [&](size_t, const std::string&) { return ++n, true; });
  if (!status) return status.error();
  return n;
}

Json house_to_json(const House& house) {
  Json j = house.extra;
  Json rooms = Json::array();
  for (const Room& r : house.rooms) {
    Json o = r.extra;
    o["id"] = r.id;
    o["roomType"] = r.room_type;
    Json poly = Json::array();
    for (const Vec3& p : r.floor_polygon) poly.push_back(write_vec3(p));
    o["floorPolygon"] = poly;
    rooms.push_back(std::move(o));
  }
  j["rooms"] = rooms;
  Json walls = Json::array();
  for (const Wall& w : house.walls) {
    Json o = w.extra;
    o["id"] = w.id;
    o["roomId"] = w.room_id;
    Json poly = Json::array();
    for (const Vec3& p : w.polygon) poly.push_back(write_vec3(p));
    o["polygon"] = poly;
    walls.push_back(std::move(o));
  }
  j["walls"] = walls;
  auto holes = [](const std::vector<WallHole>& list) {
    Json out = Json::array();
    for (const WallHole& h : list) {
      Json o = h.extra;
      o["id"] = h.id;
      o["assetId"] = h.asset_id;
      o["room0"] = h.room0;
      o["room1"] = h.room1;
      o["wall0"] = h.wall0;
      o["wall1"] = h.wall1;
      o["holePolygon"] = Json::array({write_vec3(h.hole_min), write_vec3(h.hole_max)});
      o["assetPosition"] = write_vec3(h.asset_position);
      out.push_back(std::move(o));
    }
    return out;
  };
  j["doors"] = house.doors_null ? Json(nullptr) : holes(house.doors);
  j["windows"] = house.windows_null ? Json(nullptr) : holes(house.windows);
  size_t next = 0;
  j["objects"] = write_objects(house, -1, next);
  j["proceduralParameters"] = house.procedural_parameters;
  j["metadata"] = house.metadata;
  return j;
}

std::string house_to_text(const House& house) {
  return house_to_json(house).dump(2) + "\n";
}

core::Status save_house(const House& house, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error{path, "cannot write file"};
  out << house_to_text(house);
  out.close();
  if (!out) return Error{path, "write failed"};
  return core::Ok{};
}

}  // namespace cogddn::sim
