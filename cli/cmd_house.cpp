// cogddn house info|gen|stats|render
#include <cstdio>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "sim/house/procthor_io.h"
#include "sim/nav/occupancy.h"
#include "sim/nav/reachability.h"

namespace cogddn::cli {

namespace {

struct HouseOptions {
  std::string ref;
  std::string asset_db;
};

sim::AssetResolver make_resolver(const std::string& asset_db) {
  if (asset_db.empty()) return sim::AssetResolver();
  auto db = sim::AssetDatabase::load(asset_db);
  if (!db) throw CommandError{db.error().message()};
  return sim::AssetResolver(core::CategoryTable::builtin(),
                            std::make_shared<sim::AssetDatabase>(std::move(db).value()));
}

void print_info(const sim::House& house) {
  std::printf("house %s\n", house.source.c_str());
  std::printf("  rooms %zu, floor %.1f m2, walls %zu, doors %zu, windows %zu, objects %zu\n",
              house.rooms.size(), house.floor_area_m2(), house.walls.size(), house.doors.size(),
              house.windows.size(), house.objects.size());
  const sim::Occupancy occ = sim::Occupancy::build(house);
  const std::vector<sim::RoomReach> reach = sim::room_reachability(house, occ);
  for (size_t i = 0; i < house.rooms.size(); ++i) {
    const sim::Room& r = house.rooms[i];
    std::printf("  %-10s %-11s %6.1f m2  free %6.1f m2  %s\n", r.id.c_str(), r.room_type.c_str(),
                r.area_m2(), reach[i].free_area_m2,
                reach[i].reachable ? "reachable" : "NOT reachable");
  }
  const int main_region = occ.largest_region();
  std::printf(
      "  free floor %.1f m2 in %d region(s), main region %.1f m2\n", occ.free_area_m2(),
      occ.region_count(),
      main_region < 0 ? 0.0 : occ.region_size_cells(main_region) * occ.cell_m() * occ.cell_m());
  std::printf("  every room reaches every other: %s\n",
              sim::all_rooms_connected(reach) ? "yes" : "no");
  std::map<std::string, int> counts;
  for (const sim::Object& o : house.objects) counts[o.category]++;
  std::printf("  %zu categories:\n", counts.size());
  for (auto& [cat, n] : counts) std::printf("    %-18s %d\n", cat.c_str(), n);
}

}  // namespace

void add_house_commands(CLI::App& app) {
  CLI::App* house = app.add_subcommand("house", "Generate, inspect and render houses");
  house->require_subcommand(1);
  add_house_gen_commands(*house);
  add_house_render_commands(*house);

  auto info_opts = std::make_shared<HouseOptions>();
  CLI::App* info = house->add_subcommand("info", "Rooms, areas, object counts by category");
  info->add_option("house", info_opts->ref, "House file (.json), or collection.jsonl[.gz]#index")
      ->required();
  info->add_option("--asset-db", info_opts->asset_db, "ProcTHOR asset-database.json for types");
  info->callback([info_opts] {
    auto house = sim::load_house(info_opts->ref, make_resolver(info_opts->asset_db));
    if (!house) throw CommandError{house.error().message()};
    print_info(*house);
  });
}

}  // namespace cogddn::cli
