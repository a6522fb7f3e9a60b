// The project's table of the 109 object categories (assets/categories.json): sizes, where
// each is placed and in which rooms, which receptacles hold it, and the plain affordance
// attributes that demand matching explains itself with. Immutable once loaded.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/catalog/room_type.h"
#include "core/common/geometry.h"
#include "core/common/result.h"

namespace cogddn::core {

// How the generator places a category.
enum class Placement {
  FloorWall,    // on the floor, back against a wall (beds, dressers, fridges)
  FloorMiddle,  // on the floor, free-standing (dining tables, coffee tables)
  FloorCorner,  // on the floor, in a corner (floor lamps, plants)
  Wall,         // hung on a wall (paintings, towel holders)
  Receptacle,   // on top of a receptacle (small objects)
  Structure,    // part of the building (doors, windows); never placed as furniture
};

std::string_view placement_name(Placement p);
std::optional<Placement> parse_placement(std::string_view name);

// A parent category that can hold this one, and how likely a given parent spawns it.
struct ReceptacleRule {
  std::string parent;
  double probability = 0;
};

struct Category {
  int index = -1;    // position in the table, 0..108, stable for a table version
  std::string name;  // ProcTHOR's objectType ("Mug", "CounterTop")
  // bounding-box extents in the asset's own frame: x width, y height, z depth (m)
  Vec3 typical_size_m, min_size_m, max_size_m;
  // sizes of the project's own assets, addressed as "<name>_cg<k>" in generated houses
  std::vector<Vec3> variants_m;
  // 0 never, 1 sometimes, 2 often; indexed by RoomType
  std::array<int, 4> room_weights{};
  Placement placement = Placement::Receptacle;
  std::vector<ReceptacleRule> receptacles;  // where a small object may be put
  bool pickupable = false;
  bool holds_objects = false;  // a receptacle that small objects are placed on
  bool openable = false;
  bool multiple_per_room = false;
  // what it affords, in plain words ("holds a drink", "heat-resistant")
  std::vector<std::string> affordances;
  // how ProcTHOR asset ids name it: letter-only, lower-case prefixes ("alarmclock") and
  // substrings that win over any prefix ("statue" in "Towel_Statue_1")
  std::vector<std::string> asset_prefixes;
  std::vector<std::string> asset_substrings;
};

class CategoryTable {
 public:
  // Parses the table; errors name the file and the entry ("categories[12].rooms").
  static Result<CategoryTable> load(const std::string& path);
  static Result<CategoryTable> parse(std::string_view json_text, const std::string& source);
  // The table shipped in assets/ (see assets_dir()); throws if the install is broken.
  static const CategoryTable& builtin();

  const std::vector<Category>& all() const { return categories_; }
  size_t size() const { return categories_.size(); }
  const Category* find(std::string_view name) const;
  const Category& at(int index) const { return categories_.at(size_t(index)); }
  // The category a ProcTHOR asset id names ("Alarm_Clock_3" -> AlarmClock), by the
  // table's prefixes and substrings; nullptr when none fits.
  const Category* category_of_asset(std::string_view asset_id) const;

 private:
  std::vector<Category> categories_;
  std::map<std::string, int, std::less<>> by_name_;
};

// Directory holding the embedded defaults: $COGDDN_ASSETS, else the source tree's assets/
// (compiled in), else ../share/cogddn/assets next to the executable.
const std::string& assets_dir();

}  // namespace cogddn::core
