#include "core/catalog/category_table.h"

#include <unistd.h>

#include <cctype>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/common/json_view.h"

#ifndef COGDDN_ASSETS_DIR
#define COGDDN_ASSETS_DIR ""
#endif

namespace cogddn::core {

namespace {

constexpr std::pair<Placement, std::string_view> kPlacementNames[] = {
    {Placement::FloorWall, "floor_wall"},     {Placement::FloorMiddle, "floor_middle"},
    {Placement::FloorCorner, "floor_corner"}, {Placement::Wall, "wall"},
    {Placement::Receptacle, "receptacle"},    {Placement::Structure, "structure"},
};

Vec3 read_size(const JsonView& v) {
  if (v.size() != 3) v.fail("expected [x, y, z] in metres");
  Vec3 s{v.at(0).number_in(0.001, 20), v.at(1).number_in(0.001, 20), v.at(2).number_in(0.001, 20)};
  return s;
}

std::string letters_lower(std::string_view text) {
  std::string out;
  for (char c : text)
    if (std::isalpha(static_cast<unsigned char>(c)))
      out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string> read_strings(const std::optional<JsonView>& v) {
  std::vector<std::string> out;
  if (!v) return out;
  for (size_t i = 0; i < v->size(); ++i) out.push_back(v->at(i).str());
  return out;
}

Category read_category(const JsonView& c, int index) {
  Category cat;
  cat.index = index;
  cat.name = c["name"].str();
  if (cat.name.empty()) c["name"].fail("must not be empty");
  auto size = c["size_m"];
  cat.typical_size_m = read_size(size["typical"]);
  cat.min_size_m = read_size(size["min"]);
  cat.max_size_m = read_size(size["max"]);
  if (auto variants = c.get("variants_m"))
    for (size_t i = 0; i < variants->size(); ++i)
      cat.variants_m.push_back(read_size(variants->at(i)));
  if (cat.variants_m.empty()) cat.variants_m.push_back(cat.typical_size_m);

  auto rooms = c["rooms"];
  for (RoomType t : kAllRoomTypes) {
    std::string key(room_type_name(t));
    auto w = rooms.get(key.c_str());
    cat.room_weights[size_t(t)] = w ? int(w->number_in(0, 2)) : 0;
  }
  const std::string placement = c["placement"].str();
  auto p = parse_placement(placement);
  if (!p) c["placement"].fail("unknown placement \"" + placement + "\"");
  cat.placement = *p;

  if (auto rec = c.get("receptacles")) {
    if (!rec->is_object()) rec->fail("expected an object {parent: probability}");
    for (auto it = rec->raw().begin(); it != rec->raw().end(); ++it) {
      JsonView pv(it.value(), rec->path() + "." + it.key());
      cat.receptacles.push_back({it.key(), pv.number_in(0, 1)});
    }
  }
  auto flag = [&](const char* key) {
    auto v = c.get(key);
    return v ? v->boolean() : false;
  };
  cat.pickupable = flag("pickupable");
  cat.holds_objects = flag("holds_objects");
  cat.openable = flag("openable");
  cat.multiple_per_room = flag("multiple_per_room");
  cat.affordances = read_strings(c.get("affordances"));
  for (auto& s : read_strings(c.get("asset_prefixes")))
    cat.asset_prefixes.push_back(letters_lower(s));
  for (auto& s : read_strings(c.get("asset_substrings")))
    cat.asset_substrings.push_back(letters_lower(s));
  if (cat.asset_prefixes.empty()) cat.asset_prefixes.push_back(letters_lower(cat.name));
  return cat;
}

}  // namespace

std::string_view placement_name(Placement p) {
  for (auto& [k, name] : kPlacementNames)
    if (k == p) return name;
  return "?";
}

std::optional<Placement> parse_placement(std::string_view name) {
  for (auto& [k, n] : kPlacementNames)
    if (n == name) return k;
  return std::nullopt;
}

Result<CategoryTable> CategoryTable::parse(std::string_view json_text, const std::string& source) {
  auto json = parse_json_text(json_text, source);
  if (!json) return json.error();
  CategoryTable table;
  try {
    JsonView root(*json, "");
    auto list = root["categories"];
    for (size_t i = 0; i < list.size(); ++i) {
      Category cat = read_category(list.at(i), int(i));
      if (table.by_name_.count(cat.name)) list.at(i)["name"].fail("duplicate category " + cat.name);
      table.by_name_[cat.name] = int(i);
      table.categories_.push_back(std::move(cat));
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const Category& cat = table.categories_[i];
      for (const ReceptacleRule& r : cat.receptacles)
        if (!table.find(r.parent))
          list.at(i)["receptacles"].fail("unknown parent category \"" + r.parent + "\"");
    }
  } catch (const JsonError& e) {
    return e.error().within(source);
  }
  return table;
}

Result<CategoryTable> CategoryTable::load(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) return text.error();
  return parse(*text, path);
}

const CategoryTable& CategoryTable::builtin() {
  static const CategoryTable table = [] {
    auto t = load(assets_dir() + "/categories.json");
    if (!t)
      throw std::runtime_error("the embedded category table is broken: " + t.error().message());
    return std::move(t).value();
  }();
  return table;
}

const Category* CategoryTable::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &categories_[size_t(it->second)];
}

const Category* CategoryTable::category_of_asset(std::string_view asset_id) const {
  std::string key = letters_lower(asset_id);
  if (key.rfind("robothor", 0) == 0) key = key.substr(8);
  // The project's own assets: "<Name>_cg<k>".
  if (auto pos = asset_id.find("_cg"); pos != std::string_view::npos)
    if (const Category* c = find(asset_id.substr(0, pos))) return c;
  const Category* best = nullptr;
  size_t best_len = 0;
  for (const Category& c : categories_)
    for (const std::string& s : c.asset_substrings)
      if (s.size() > best_len && key.find(s) != std::string::npos) best = &c, best_len = s.size();
  if (best) return best;
  for (const Category& c : categories_)
    for (const std::string& p : c.asset_prefixes)
      if (p.size() > best_len && key.rfind(p, 0) == 0) best = &c, best_len = p.size();
  return best;
}

const std::string& assets_dir() {
  static const std::string dir = [] {
    namespace fs = std::filesystem;
    if (const char* env = std::getenv("COGDDN_ASSETS"); env && *env) return std::string(env);
    if (fs::exists(fs::path(COGDDN_ASSETS_DIR) / "categories.json"))
      return std::string(COGDDN_ASSETS_DIR);
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (n > 0) {
      exe[n] = 0;
      fs::path installed = fs::path(exe).parent_path() / "../share/cogddn/assets";
      if (fs::exists(installed / "categories.json")) return installed.lexically_normal().string();
    }
    return std::string(COGDDN_ASSETS_DIR);
  }();
  return dir;
}

}  // namespace cogddn::core
