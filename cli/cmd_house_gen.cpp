// cogddn house gen | stats: generate a house; category frequencies of many generated houses
// beside those of a reference set, and their correlation.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/common/clock.h"
#include "sim/house/category_stats.h"
#include "sim/house/generator.h"
#include "sim/house/procthor_io.h"

namespace cogddn::cli {

namespace {

struct GenOptions {
  uint64_t seed = 0;
  int rooms = 0;
  bool hidden_objects = true;
  std::string output = "-";
};

struct StatsOptions {
  std::string seeds = "0-199";
  int rooms = 0;
  std::string reference;
};

size_t category_count(const sim::House& h) {
  std::set<std::string> cats;
  for (const sim::Object& o : h.objects) cats.insert(o.category);
  return cats.size();
}

// "0-199", "7", "0-9,20-29": the seeds in order; throws a CommandError naming the bad part.
std::vector<uint64_t> parse_seed_list(const std::string& text) {
  std::vector<uint64_t> seeds;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t comma = std::min(text.find(',', pos), text.size());
    const std::string part = text.substr(pos, comma - pos);
    const size_t dash = part.find('-');
    auto number = [&](const std::string& s) {
      if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
        throw CommandError{"--seeds: \"" + part + "\" is not a seed or a range a-b (in \"" + text +
                           "\")"};
      return std::stoull(s);
    };
    const uint64_t lo = number(part.substr(0, dash));
    const uint64_t hi = dash == std::string::npos ? lo : number(part.substr(dash + 1));
    if (hi < lo) throw CommandError{"--seeds: range \"" + part + "\" runs backwards"};
    if (hi - lo >= 1000000)
      throw CommandError{"--seeds: range \"" + part + "\" is over a million houses"};
    for (uint64_t s = lo; s <= hi; ++s) seeds.push_back(s);
    pos = comma + 1;
  }
  return seeds;
}

void run_gen(const GenOptions& o) {
  auto house = sim::generate_house({o.seed, o.rooms, o.hidden_objects});
  if (!house) throw CommandError{house.error().message()};
  if (o.output == "-") {
    std::fputs(sim::house_to_text(*house).c_str(), stdout);
    return;
  }
  auto saved = sim::save_house(*house, o.output);
  if (!saved) throw CommandError{saved.error().message()};
  std::printf(
      "%s: %s, %s, %zu rooms, %.1f m2, %zu doors, %zu windows, %zu objects, %zu categories\n",
      o.output.c_str(), house->source.c_str(),
      house->metadata.value("roomSpecId", std::string()).c_str(), house->rooms.size(),
      house->floor_area_m2(), house->doors.size(), house->windows.size(), house->objects.size(),
      category_count(*house));
}

void run_stats(const StatsOptions& o) {
  const std::vector<uint64_t> seeds = parse_seed_list(o.seeds);
  std::optional<sim::CategoryPresence> reference;
  if (!o.reference.empty()) {
    auto ref = sim::load_reference_presence(o.reference);
    if (!ref) throw CommandError{ref.error().message()};
    reference = std::move(ref).value();
  }
  sim::CategoryPresence generated;
  double rooms = 0, area = 0, objects = 0, categories = 0;
  const auto t0 = core::SteadyClock::now();
  for (uint64_t seed : seeds) {
    auto house = sim::generate_house({seed, o.rooms});
    if (!house) throw CommandError{house.error().message()};
    generated.add(*house);
    rooms += double(house->rooms.size());
    area += house->floor_area_m2();
    objects += double(house->objects.size());
    categories += double(category_count(*house));
  }
  const double ms = core::ms_since(t0);
  const double n = double(seeds.size());
  std::printf(
      "%zu houses (seeds %s, %s), %.1f ms each: mean %.2f rooms, %.1f m2, %.1f objects, "
      "%.1f categories\n",
      seeds.size(), o.seeds.c_str(),
      o.rooms ? (std::to_string(o.rooms) + " rooms").c_str() : "room-spec mix", ms / n, rooms / n,
      area / n, objects / n, categories / n);

  struct Row {
    std::string name;
    double gen, ref;
  };
  std::vector<Row> rows;
  for (const core::Category& c : core::CategoryTable::builtin().all())
    rows.push_back({c.name, generated.share(c.name), reference ? reference->share(c.name) : 0.0});
  std::sort(rows.begin(), rows.end(), [&](const Row& a, const Row& b) {
    if (reference && a.ref != b.ref) return a.ref > b.ref;
    return a.gen != b.gen ? a.gen > b.gen : a.name < b.name;
  });
  std::printf("%-18s %9s%s\n", "category", "generated", reference ? "  reference" : "");
  for (const Row& r : rows) {
    if (reference)
      std::printf("%-18s %9.3f  %9.3f\n", r.name.c_str(), r.gen, r.ref);
    else
      std::printf("%-18s %9.3f\n", r.name.c_str(), r.gen);
  }
  if (!reference) return;
  // Categories the reference never lists (its record leaves out doors, windows, switches,
  // towels and a few more) are compared separately, as they would only measure that omission.
  std::vector<double> listed_gen, listed_ref, all_gen, all_ref;
  for (const Row& r : rows) {
    all_gen.push_back(r.gen), all_ref.push_back(r.ref);
    if (reference->counts().count(r.name)) listed_gen.push_back(r.gen), listed_ref.push_back(r.ref);
  }
  auto show = [](const char* what, size_t count, std::optional<double> r) {
    if (r)
      std::printf("Pearson r over %zu %s: %.3f\n", count, what, *r);
    else
      std::printf("Pearson r over %zu %s: undefined (a column without variance)\n", count, what);
  };
  show("categories the reference lists", listed_gen.size(), sim::pearson(listed_gen, listed_ref));
  show("table categories", all_gen.size(), sim::pearson(all_gen, all_ref));
}

}  // namespace

void add_house_gen_commands(CLI::App& house) {
  auto gen = std::make_shared<GenOptions>();
  CLI::App* g = house.add_subcommand("gen", "Generate a seeded procedural house (ProcTHOR JSON)");
  g->add_option("--seed", gen->seed, "Generator seed")->required();
  g->add_option("--rooms", gen->rooms, "Number of rooms, 1 to 8 (0: drawn from the room-spec mix)")
      ->check(CLI::Range(0, 8));
  g->add_option("-o,--output", gen->output, "Output file (- for standard output)");
  add_hidden_objects_option(g, gen->hidden_objects);
  g->callback([gen] { run_gen(*gen); });

  auto stats = std::make_shared<StatsOptions>();
  CLI::App* s = house.add_subcommand(
      "stats", "Category frequencies of generated houses, beside a reference set's");
  s->add_option("--seeds", stats->seeds, "Seeds: a-b ranges and single seeds, comma-separated")
      ->capture_default_str();
  s->add_option("--rooms", stats->rooms, "Number of rooms, 1 to 8 (0: the room-spec mix)")
      ->check(CLI::Range(0, 8));
  s->add_option("--reference", stats->reference,
                "DDN's house_idx_obj_*.json ({\"house_idx\": [Category, ...]}) to compare with");
  s->callback([stats] { run_stats(*stats); });
}

}  // namespace cogddn::cli
