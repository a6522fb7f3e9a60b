#include "sim/eval/episode_sampler.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <map>
#include <set>
#include <thread>

#include "core/common/rng.h"

namespace cogddn::sim {

namespace {

// Instructions by the categories they list, and every category the split can ask for.
struct InstructionIndex {
  std::map<std::string, std::vector<size_t>> by_category;
  std::vector<std::string> categories;
};

InstructionIndex index_instructions(const core::InstructionSet& set) {
  InstructionIndex out;
  for (size_t i = 0; i < set.items().size(); ++i)
    for (const std::string& c : set.items()[i].categories) out.by_category[c].push_back(i);
  for (const auto& [c, _] : out.by_category) out.categories.push_back(c);
  return out;
}

struct Draw {
  bool accepted = false;
  core::EvalEpisode episode;
  core::RejectedDraws rejected;
  std::optional<core::Error> error;
};

Draw draw_episode(const CellSampling& spec, const InstructionIndex& index, WorldCache& worlds,
                  uint64_t cell_seed, int k) {
  Draw out;
  core::Rng rng(core::derive_seed(cell_seed, uint64_t(k)));
  const auto& houses = *spec.houses;
  const auto& items = spec.instructions->items();
  for (int attempt = 0; attempt < spec.max_draws_per_episode; ++attempt) {
    const std::string& house = houses[rng.below(houses.size())];
    auto world = worlds.get(house);
    if (!world) {
      out.error = world.error();
      return out;
    }
    const std::set<std::string> present = world->oracle->categories_present(index.categories);
    if (present.empty()) {
      out.rejected.no_category++;
      continue;
    }
    const std::vector<std::string> categories(present.begin(), present.end());
    const std::string& category = categories[rng.below(categories.size())];
    const std::vector<size_t>& candidates = index.by_category.at(category);
    const core::Instruction& instruction = items[candidates[rng.below(candidates.size())]];
    auto starts = sample_start_poses(*world->occupancy, rng.next_u64(), 1, spec.start);
    if (!starts || starts->empty()) {
      out.rejected.unsolvable++;
      continue;
    }
    const LatticePlan plan =
        world->oracle->expert_lattice_plan(starts->front(), instruction.categories);
    if (!plan.reached && spec.solvable_only) {
      out.rejected.unsolvable++;
      continue;
    }
    core::EvalEpisode& e = out.episode;
    e.index = spec.first_index + k;
    e.cell = spec.cell;
    e.round = spec.round;
    e.category = category;
    e.seed = rng.next_u64();
    e.rejected_draws = int(out.rejected.total());
    e.expert_actions = plan.reached ? int(plan.actions.size()) : 0;
    e.solvable = plan.reached;
    e.spec.id = episode_id(spec.cell, spec.round, k);
    e.spec.house = house;
    e.spec.demand = instruction.text;
    e.spec.goal_categories = instruction.categories;
    e.spec.start = starts->front();
    e.spec.max_steps = spec.max_steps;
    out.accepted = true;
    return out;
  }
  out.error = core::Error{
      episode_id(spec.cell, spec.round, k),
      "no solvable episode in " + std::to_string(spec.max_draws_per_episode) +
          " draws: do the split's houses hold the categories its instructions ask for?"};
  return out;
}

}  // namespace

uint64_t cell_stream_seed(uint64_t seed, const std::string& cell, int round) {
  return core::derive_seed(core::derive_seed(seed, core::hash_string("episodes:" + cell)),
                           uint64_t(round - 1));
}

std::string episode_id(const std::string& cell, int round, int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/%04d", k);
  return (round > 1 ? "r" + std::to_string(round) + "/" : std::string()) + cell + buf;
}

core::Result<CellDraws> sample_cell(const CellSampling& spec, WorldCache& worlds) {
  if (!spec.houses || spec.houses->empty())
    return core::Error{spec.cell, "the scene split has no houses"};
  if (!spec.instructions || spec.instructions->empty())
    return core::Error{spec.cell, "the instruction split has no instructions"};
  if (spec.count < 0) return core::Error{spec.cell, "negative episode count"};
  const InstructionIndex index = index_instructions(*spec.instructions);
  CellDraws out;
  out.cell_seed = cell_stream_seed(spec.seed, spec.cell, spec.round);
  std::vector<Draw> draws(size_t(spec.count));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (int k; !failed && (k = next++) < spec.count;) {
      draws[size_t(k)] = draw_episode(spec, index, worlds, out.cell_seed, k);
      if (draws[size_t(k)].error) failed = true;
    }
  };
  const int threads = std::clamp(spec.threads, 1, std::max(1, spec.count));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (Draw& d : draws) {
    if (d.error) return d.error->within(spec.cell);
    if (!d.accepted) continue;  // not reached: an earlier episode failed
    out.rejected.unsolvable += d.rejected.unsolvable;
    out.rejected.no_category += d.rejected.no_category;
    out.episodes.push_back(std::move(d.episode));
  }
  return out;
}

}  // namespace cogddn::sim
