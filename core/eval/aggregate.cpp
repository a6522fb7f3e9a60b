#include "core/eval/aggregate.h"

#include <algorithm>
#include <cmath>

namespace cogddn::core {

namespace {

// Wilson's interval for a mean in [0, 1] over n trials (95 %).
Interval wilson_of_mean(double mean, long n) {
  if (n <= 0) return {0, 0};
  const double z = 1.959963984540054;
  const double nn = double(n);
  const double z2 = z * z;
  const double centre = (mean + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half =
      z * std::sqrt(std::max(0.0, mean * (1 - mean)) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  return {mean <= 0 ? 0.0 : std::max(0.0, centre - half),
          mean >= 1 ? 1.0 : std::min(1.0, centre + half)};
}

Json interval_json(const Interval& i) {
  return Json::array({i.lo, i.hi});
}

}  // namespace

MetricBlock aggregate_block(const std::vector<const EpisodeResult*>& results) {
  MetricBlock m;
  m.episodes = long(results.size());
  long nsr = 0, ssr = 0;
  double spl = 0, steps = 0, path = 0;
  for (const EpisodeResult* r : results) {
    nsr += r->navigation_success ? 1 : 0;
    ssr += r->selection_success ? 1 : 0;
    spl += r->spl;
    steps += r->steps;
    path += r->path_length_m;
    m.kb_written += r->kb_written;
    if (r->navigation_success) continue;
    m.failures[r->failure.empty() ? "unknown" : r->failure]++;
    if (!r->cause.empty()) m.causes[r->failure + ": " + r->cause]++;
  }
  if (m.episodes == 0) return m;
  const double n = double(m.episodes);
  m.nsr = {double(nsr) / n, wilson_interval(nsr, m.episodes)};
  m.ssr = {double(ssr) / n, wilson_interval(ssr, m.episodes)};
  m.spl.value = spl / n;
  m.spl.ci = wilson_of_mean(m.spl.value, m.episodes);
  m.mean_steps = steps / n;
  m.mean_path_length_m = path / n;
  return m;
}

EvalMetrics aggregate(const std::vector<EpisodeResult>& results) {
  // Summing in episode order keeps the floating-point sums, and so the summary bytes,
  // independent of the order results arrived in.
  std::vector<const EpisodeResult*> sorted;
  sorted.reserve(results.size());
  for (const EpisodeResult& r : results) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const EpisodeResult* a, const EpisodeResult* b) {
                     return a->episode.index < b->episode.index;
                   });

  EvalMetrics m;
  std::map<std::string, std::vector<const EpisodeResult*>> cells, categories;
  std::map<int, std::vector<const EpisodeResult*>> rounds;
  std::map<int, std::map<std::string, std::vector<const EpisodeResult*>>> round_cells;
  for (const EpisodeResult* r : sorted) {
    cells[r->episode.cell].push_back(r);
    categories[r->episode.category.empty() ? "(none)" : r->episode.category].push_back(r);
    rounds[r->episode.round].push_back(r);
    round_cells[r->episode.round][r->episode.cell].push_back(r);
  }
  m.overall = aggregate_block(sorted);
  for (auto& [cell, rs] : cells) m.cells[cell] = aggregate_block(rs);
  for (auto& [cat, rs] : categories) m.by_category[cat] = aggregate_block(rs);
  for (auto& [round, rs] : rounds) {
    RoundMetrics rm;
    rm.round = round;
    rm.overall = aggregate_block(rs);
    for (auto& [cell, crs] : round_cells[round]) rm.cells[cell] = aggregate_block(crs);
    m.rounds.push_back(std::move(rm));
  }
  return m;
}

Json metric_block_to_json(const MetricBlock& m) {
  Json failures = Json::object();
  for (const auto& [reason, n] : m.failures) failures[reason] = n;
  Json causes = Json::object();
  for (const auto& [cause, n] : m.causes) causes[cause] = n;
  return {{"episodes", m.episodes},
          {"nsr", m.nsr.value},
          {"nsr_ci", interval_json(m.nsr.ci)},
          {"spl", m.spl.value},
          {"spl_ci", interval_json(m.spl.ci)},
          {"ssr", m.ssr.value},
          {"ssr_ci", interval_json(m.ssr.ci)},
          {"mean_steps", m.mean_steps},
          {"mean_path_length_m", m.mean_path_length_m},
          {"kb_written", m.kb_written},
          {"failures", failures},
          {"causes", causes}};
}

Json eval_metrics_to_json(const EvalMetrics& m) {
  Json cells = Json::object(), categories = Json::object(), rounds = Json::array();
  for (const auto& [cell, b] : m.cells) cells[cell] = metric_block_to_json(b);
  for (const auto& [cat, b] : m.by_category) categories[cat] = metric_block_to_json(b);
  for (const RoundMetrics& r : m.rounds) {
    Json rc = Json::object();
    for (const auto& [cell, b] : r.cells) rc[cell] = metric_block_to_json(b);
    rounds.push_back(
        {{"round", r.round}, {"overall", metric_block_to_json(r.overall)}, {"cells", rc}});
  }
  return {{"overall", metric_block_to_json(m.overall)},
          {"cells", cells},
          {"by_category", categories},
          {"rounds", rounds}};
}

Result<std::vector<EpisodeResult>> merge_results(std::vector<EpisodeResult> results) {
  std::stable_sort(results.begin(), results.end(),
                   [](const EpisodeResult& a, const EpisodeResult& b) {
                     return a.episode.index < b.episode.index;
                   });
  std::vector<EpisodeResult> out;
  out.reserve(results.size());
  for (EpisodeResult& r : results) {
    if (!out.empty() && out.back().episode.index == r.episode.index) {
      // Model latency differs between two runs of one episode; the outcome must not.
      Json kept = episode_result_to_json(out.back()), again = episode_result_to_json(r);
      kept.erase("usage");
      again.erase("usage");
      if (kept != again)
        return Error{
            "episode " + std::to_string(r.episode.index) + " (" + r.episode.spec.id + ")",
            "appears twice with different results: were the shards run with different settings?"};
      continue;
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace cogddn::core
