// A house in ProcTHOR's JSON format (schema 1.0.0), immutable once loaded. Coordinates are
// the file's own (Unity: y up, left-handed, metres); the renderer flips z, nothing else
// does. Fields the project does not interpret are kept verbatim in `extra` so that a saved
// house holds everything the loaded one did.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/agent/pose.h"
#include "core/catalog/category_table.h"
#include "core/common/geometry.h"
#include "core/common/json_view.h"

namespace cogddn::sim {

using core::Json;
using core::Vec2;
using core::Vec3;

struct Room {
  std::string id;         // "room|4"
  std::string room_type;  // Kitchen, LivingRoom, Bedroom, Bathroom
  std::vector<Vec3> floor_polygon;
  Json extra = Json::object();  // floorMaterial, ceilings, children, layer, ...

  double area_m2() const;
  bool contains(Vec2 p) const;
  Vec2 centroid() const;
};

struct Wall {
  std::string id;       // "wall|4|2.06|0.00|2.06|6.16"
  std::string room_id;  // "room|4" or "exterior"
  // four corners: bottom start, bottom end, top start, top end
  std::vector<Vec3> polygon;
  Json extra = Json::object();  // material, layer, empty, ...

  Vec2 start() const { return polygon[0].xz(); }
  Vec2 end() const { return polygon[1].xz(); }
  double height_m() const;
  double length_m() const { return core::distance(start(), end()); }
  bool is_exterior() const { return room_id == "exterior"; }
};

// A door or window: a hole through the wall pair wall0 / wall1.
struct WallHole {
  std::string id, asset_id;
  std::string room0, room1, wall0, wall1;
  // corners in wall0's frame: x along the wall from its start, y up from the floor
  Vec3 hole_min, hole_max;
  Vec3 asset_position;          // same frame
  Json extra = Json::object();  // openable, openness, ...
};

struct Object {
  std::string id;               // "Mug|2|3" (not always of that form; never parse it)
  std::string asset_id;         // "Mug_1", or the project's own "Mug_cg2"
  Vec3 position;                // world centre of the asset's bounding box
  Vec3 rotation_deg;            // Euler degrees; in practice only y is non-zero
  int parent = -1;              // index of the receptacle it stands on, -1 for top level
  bool lists_children = false;  // the file had a "children" key (kept even when empty)
  Json extra = Json::object();  // kinematic, layer, openness, isDirty, ...

  // Resolved at load time from the asset database or the category table; not saved.
  std::string category;  // "Mug"
  Vec3 size_m;           // bounding-box extents in the asset frame
  // Inside a closed receptacle (a fridge, a box): never drawn, never a target. DDN's action
  // space has no Open, so such an instance cannot be the object found (mark_enclosed_objects).
  bool enclosed = false;

  double yaw_deg() const { return rotation_deg.y; }
  // The four x-z corners of its rotated footprint.
  std::vector<Vec2> footprint() const;
};

struct House {
  std::string source;  // where it came from: a path, "file.jsonl.gz#12", "gen:17"
  std::vector<Room> rooms;
  std::vector<Wall> walls;
  std::vector<WallHole> doors, windows;
  bool doors_null = false, windows_null = false;  // the file had null, not []
  std::vector<Object> objects;  // pre-order: each object is followed by its children
  Json procedural_parameters = Json::object();
  Json metadata = Json::object();
  Json extra = Json::object();  // unknown top-level keys

  // metadata.agent as a pose on the agent's lattice (yaw and horizon as stored)
  std::optional<core::Pose> agent_start() const;
  const Room* room_at(Vec2 p) const;
  const Room* find_room(const std::string& id) const;
  const Wall* find_wall(const std::string& id) const;
  // x-z bounds of all floor polygons: {min, max}
  std::pair<Vec2, Vec2> bounds() const;
  double floor_area_m2() const;
  // Indices into `objects` of those whose category is one of `categories` and that can be
  // seen (not enclosed): a run's goals.
  std::vector<size_t> objects_of(const std::vector<std::string>& categories) const;
};

// Sets Object::enclosed: a child of a closed-openable receptacle (openable in the category
// table; a Toilet opens only its lid) whose centre lies more than 5 cm below the receptacle's
// top, i.e. inside it. ProcTHOR's houses store fridge contents this way; called by the loader
// and the generator, after categories and sizes are resolved.
void mark_enclosed_objects(House& house, const core::CategoryTable& table);

}  // namespace cogddn::sim
