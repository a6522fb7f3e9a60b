#include "core/eval/protocol_stats.h"

#include <algorithm>
#include <cmath>

namespace cogddn::core {

namespace {

// The value below which a share q of the sorted values lies (nearest rank).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const size_t rank = size_t(std::ceil(q * double(sorted.size())));
  return sorted[std::clamp<size_t>(rank, 1, sorted.size()) - 1];
}

double share(long part, long whole) {
  return whole > 0 ? double(part) / double(whole) : 0.0;
}

}  // namespace

ProtocolStats protocol_stats(const std::vector<const EpisodeResult*>& results) {
  ProtocolStats s;
  std::vector<double> distances;
  std::map<std::string, std::vector<const EpisodeResult*>> categories;
  for (const EpisodeResult* r : results) {
    ++s.episodes;
    const EvalEpisode& e = r->episode;
    s.solvable += e.solvable;
    s.start_satisfied += e.solvable && e.expert_actions == 0;
    categories[e.category].push_back(r);
    if (!(r->shortest_length_m >= 0) || !std::isfinite(r->shortest_length_m)) {
      ++s.unreachable;
      continue;
    }
    distances.push_back(r->shortest_length_m);
    size_t bin = 0;
    while (bin + 1 < kDistanceBinStarts.size() &&
           r->shortest_length_m >= kDistanceBinStarts[bin + 1])
      ++bin;
    ++s.bins[bin].episodes;
    s.bins[bin].successes += r->navigation_success;
  }
  std::sort(distances.begin(), distances.end());
  s.median_geodesic_m = quantile(distances, 0.5);
  s.p90_geodesic_m = quantile(distances, 0.9);
  for (auto& [category, rs] : categories) s.by_category[category] = aggregate_block(rs);
  return s;
}

Json protocol_stats_to_json(const ProtocolStats& s) {
  Json histogram = Json::array();
  for (size_t b = 0; b < s.bins.size(); ++b) {
    const bool last = b + 1 == s.bins.size();
    histogram.push_back({{"from_m", kDistanceBinStarts[b]},
                         {"to_m", last ? Json(nullptr) : Json(kDistanceBinStarts[b + 1])},
                         {"episodes", s.bins[b].episodes},
                         {"nsr", share(s.bins[b].successes, s.bins[b].episodes)}});
  }
  Json categories = Json::object();
  for (const auto& [category, block] : s.by_category)
    categories[category] = metric_block_to_json(block);
  return {{"episodes", s.episodes},
          {"solvable_share", share(s.solvable, s.episodes)},
          {"start_satisfied_share", share(s.start_satisfied, s.episodes)},
          {"geodesic_m",
           {{"median", s.median_geodesic_m},
            {"p90", s.p90_geodesic_m},
            {"unreachable", s.unreachable},
            {"histogram", histogram}}},
          {"by_category", categories}};
}

Json protocol_summary(const std::vector<EpisodeResult>& results) {
  std::vector<const EpisodeResult*> all;
  std::map<std::string, std::vector<const EpisodeResult*>> cells;
  for (const EpisodeResult& r : results) {
    all.push_back(&r);
    cells[r.episode.cell].push_back(&r);
  }
  // Episode order, so the by-category sums do not depend on the order results came in.
  const auto by_index = [](const EpisodeResult* a, const EpisodeResult* b) {
    return a->episode.index < b->episode.index;
  };
  std::stable_sort(all.begin(), all.end(), by_index);
  Json out = {{"overall", protocol_stats_to_json(protocol_stats(all))}, {"cells", Json::object()}};
  for (auto& [cell, rs] : cells) {
    std::stable_sort(rs.begin(), rs.end(), by_index);
    out["cells"][cell] = protocol_stats_to_json(protocol_stats(rs));
  }
  return out;
}

}  // namespace cogddn::core
