#include "sim/house/hidden_objects.h"

#include <cmath>
#include <string>
#include <vector>

namespace cogddn::sim::gen {

namespace {

constexpr Units kWallInset = from_mm(30);   // a receptacle's walls
constexpr Units kFloorInset = from_mm(50);  // its bottom
constexpr Units kTopInset = from_mm(100);   // its top: the centre stays well inside
constexpr int kTries = 8;

struct Content {
  const char* category;
  int count;  // how often ProcTHOR's houses hold it there
};

// What ProcTHOR puts inside its closed receptacles, with the counts of its receptacle table
// (databases/receptacles.json): the project's own category table lists only the open
// surfaces small objects stand on.
const std::vector<Content>* contents_of(const std::string& receptacle) {
  static const std::vector<Content> fridge = {{"Apple", 5},  {"Egg", 17},   {"Lettuce", 8},
                                              {"Potato", 2}, {"Tomato", 6}, {"WineBottle", 1}};
  static const std::vector<Content> box = {{"BasketBall", 2}, {"Cup", 1}, {"Pencil", 2}};
  if (receptacle == "Fridge") return &fridge;
  if (receptacle == "Box") return &box;
  return nullptr;
}

// One object of `child` inside receptacle `r`, clear of what is already inside; -1 if none fits.
int place_inside(Furnishing& f, int r, const core::Category& child, core::Rng& rng) {
  const PlacedObject parent = f.objects[size_t(r)];
  const RectU inside = parent.footprint.expanded(-kWallInset);
  const Units bottom = parent.y0 + kFloorInset, top = parent.y1 - kTopInset;
  for (int t = 0; t < kTries; ++t) {
    const int k = int(rng.below(child.variants_m.size()));
    const core::Vec3& size = child.variants_m[size_t(k)];
    const PointU ext = rotated_extent(2 * half_up(to_units(size.x)), 2 * half_up(to_units(size.z)),
                                      parent.yaw_deg);
    const Units height = 2 * half_up(to_units(size.y));
    if (ext.x > inside.width() || ext.z > inside.depth() || height > top - bottom) continue;
    const Units x0 = draw_on_lattice(rng, inside.x0, inside.x1 - ext.x, from_mm(1));
    const Units z0 = draw_on_lattice(rng, inside.z0, inside.z1 - ext.z, from_mm(1));
    const Units y0 = draw_on_lattice(rng, bottom, top - height, from_mm(1));
    const RectU fp{x0, z0, x0 + ext.x, z0 + ext.z};
    bool clear = true;
    for (const PlacedObject& o : f.objects)
      if (o.parent == r && fp.overlaps(o.footprint) && y0 < o.y1 && o.y0 < y0 + height)
        clear = false;
    if (!clear) continue;
    PlacedObject o;
    o.category = child.index;
    o.variant = k;
    o.room = parent.room;
    o.parent = r;
    o.center = fp.center();
    o.y0 = y0;
    o.y1 = y0 + height;
    o.y_center = (o.y0 + o.y1) / 2;
    o.yaw_deg = parent.yaw_deg;
    o.footprint = fp;
    f.objects.push_back(o);
    return int(f.objects.size()) - 1;
  }
  return -1;
}

}  // namespace

int enclose_small_objects(Furnishing& f, core::Rng& rng, const core::CategoryTable& table,
                          double share) {
  if (share <= 0 || share >= 1) return 0;
  std::vector<int> receptacles;
  long small = 0;
  for (int i = 0; i < int(f.objects.size()); ++i) {
    const PlacedObject& o = f.objects[size_t(i)];
    small += o.parent >= 0;
    if (o.parent < 0 && contents_of(table.at(o.category).name)) receptacles.push_back(i);
  }
  if (receptacles.empty()) return 0;
  // hidden / (visible + hidden) = share
  const double expected = double(small) * share / (1 - share);
  const int count =
      int(std::floor(expected)) + (rng.chance(expected - std::floor(expected)) ? 1 : 0);
  int placed = 0;
  // A draw that does not fit (a basketball in a small box) is drawn again elsewhere.
  constexpr int kDraws = 4;
  for (int n = 0; n < count; ++n)
    for (int d = 0; d < kDraws; ++d) {
      const int r = receptacles[rng.below(receptacles.size())];
      const std::vector<Content>& contents =
          *contents_of(table.at(f.objects[size_t(r)].category).name);
      std::vector<double> weights;
      for (const Content& c : contents) weights.push_back(c.count);
      const core::Category* child = table.find(contents[size_t(rng.weighted(weights))].category);
      if (child && place_inside(f, r, *child, rng) >= 0) {
        ++placed;
        break;
      }
    }
  return placed;
}

}  // namespace cogddn::sim::gen
