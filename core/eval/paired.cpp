#include "core/eval/paired.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/rng.h"

namespace cogddn::core {

namespace {

// What must agree for two results to be the same episode.
bool same_episode(const EpisodeSpec& a, const EpisodeSpec& b) {
  return a.id == b.id && a.house == b.house && a.demand == b.demand &&
         a.goal_categories == b.goal_categories && a.start.position.x == b.start.position.x &&
         a.start.position.z == b.start.position.z && a.start.yaw_deg == b.start.yaw_deg &&
         a.start.horizon_deg == b.start.horizon_deg && a.max_steps == b.max_steps;
}

struct Pair {
  const EpisodeResult* before;
  const EpisodeResult* after;
};

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const size_t lo = size_t(std::floor(at));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - double(lo));
}

PairedBlock compare_block(const std::vector<Pair>& pairs, int samples, uint64_t seed) {
  PairedBlock out;
  out.pairs = long(pairs.size());
  if (pairs.empty()) return out;
  const size_t n = pairs.size();
  std::vector<double> d_nsr(n), d_spl(n), d_ssr(n);
  auto binary = [](PairedRate& r, bool before, bool after) {
    r.before += before;
    r.after += after;
    r.before_only += before && !after;
    r.after_only += after && !before;
  };
  for (size_t i = 0; i < n; ++i) {
    const EpisodeResult& b = *pairs[i].before;
    const EpisodeResult& a = *pairs[i].after;
    binary(out.nsr, b.navigation_success, a.navigation_success);
    binary(out.ssr, b.selection_success, a.selection_success);
    out.spl.before += b.spl;
    out.spl.after += a.spl;
    d_nsr[i] = double(a.navigation_success) - double(b.navigation_success);
    d_ssr[i] = double(a.selection_success) - double(b.selection_success);
    d_spl[i] = a.spl - b.spl;
  }
  for (PairedRate* r : {&out.nsr, &out.spl, &out.ssr}) {
    r->before /= double(n);
    r->after /= double(n);
  }
  out.nsr.p_value = mcnemar_exact_p(out.nsr.before_only, out.nsr.after_only);
  out.ssr.p_value = mcnemar_exact_p(out.ssr.before_only, out.ssr.after_only);
  // The paired bootstrap: resample episodes (pairs) with replacement, one draw per sample
  // shared by the three metrics.
  std::vector<double> m_nsr, m_spl, m_ssr;
  Rng rng(seed);
  for (int s = 0; s < samples; ++s) {
    double sn = 0, sp = 0, ss = 0;
    for (size_t i = 0; i < n; ++i) {
      const size_t k = size_t(rng.below(n));
      sn += d_nsr[k];
      sp += d_spl[k];
      ss += d_ssr[k];
    }
    m_nsr.push_back(sn / double(n));
    m_spl.push_back(sp / double(n));
    m_ssr.push_back(ss / double(n));
  }
  if (samples > 0) {
    auto interval = [](PairedRate& r, const std::vector<double>& means) {
      r.ci_lo = quantile(means, 0.025);
      r.ci_hi = quantile(means, 0.975);
    };
    interval(out.nsr, m_nsr);
    interval(out.spl, m_spl);
    interval(out.ssr, m_ssr);
  }
  return out;
}

Json rate_json(const PairedRate& r, bool binary) {
  Json j = {{"before", r.before},
            {"after", r.after},
            {"diff", r.diff()},
            {"ci", Json::array({r.ci_lo, r.ci_hi})}};
  if (binary) {
    j["before_only"] = r.before_only;
    j["after_only"] = r.after_only;
    j["mcnemar_p"] = r.p_value;
  }
  return j;
}

Json block_json(const PairedBlock& b) {
  return {{"pairs", b.pairs},
          {"nsr", rate_json(b.nsr, true)},
          {"spl", rate_json(b.spl, false)},
          {"ssr", rate_json(b.ssr, true)}};
}

std::string pct(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", 100 * v);
  return text;
}

std::string signed_pct(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f", 100 * v);
  return text;
}

std::string p_text(double p) {
  char text[32];
  std::snprintf(text, sizeof text, p < 0.001 ? "%.1e" : "%.3f", p);
  return text;
}

}  // namespace

double mcnemar_exact_p(long b, long c) {
  const long n = b + c;
  if (n == 0) return 1.0;
  const long k = std::min(b, c);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space so large n stays exact enough.
  double tail = 0;
  for (long i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(double(n) + 1) - std::lgamma(double(i) + 1) -
                     std::lgamma(double(n - i) + 1) - double(n) * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

Result<PairedComparison> compare_paired(const std::vector<EpisodeResult>& before,
                                        const std::vector<EpisodeResult>& after,
                                        int bootstrap_samples, uint64_t seed) {
  std::map<int64_t, const EpisodeResult*> by_index;
  for (const EpisodeResult& r : after) by_index[r.episode.index] = &r;
  if (before.size() != after.size())
    return Error{"compare", "the evaluations hold " + std::to_string(before.size()) + " and " +
                                std::to_string(after.size()) +
                                " episodes: run both on one --episodes-file"};
  std::vector<Pair> all;
  std::map<std::string, std::vector<Pair>> by_cell;
  for (const EpisodeResult& b : before) {
    auto it = by_index.find(b.episode.index);
    if (it == by_index.end())
      return Error{"compare", "episode " + b.episode.spec.id + " (index " +
                                  std::to_string(b.episode.index) + ") is missing after"};
    if (!same_episode(b.episode.spec, it->second->episode.spec))
      return Error{"compare", "episode " + b.episode.spec.id +
                                  " differs between the evaluations (house, demand, goals or "
                                  "start): run both on one --episodes-file"};
    all.push_back({&b, it->second});
    by_cell[b.episode.cell].push_back(all.back());
  }
  PairedComparison out;
  out.bootstrap_samples = bootstrap_samples;
  out.seed = seed;
  out.overall = compare_block(all, bootstrap_samples, seed);
  for (const auto& [cell, pairs] : by_cell)
    out.cells[cell] =
        compare_block(pairs, bootstrap_samples, derive_seed(seed, cell_position(cell) + 1));
  return out;
}

Json paired_comparison_to_json(const PairedComparison& c) {
  Json cells = Json::object();
  for (const auto& [cell, b] : c.cells) cells[cell] = block_json(b);
  return {{"overall", block_json(c.overall)},
          {"cells", cells},
          {"bootstrap_samples", c.bootstrap_samples},
          {"seed", c.seed}};
}

std::string paired_comparison_markdown(const PairedComparison& c, const std::string& before_label,
                                       const std::string& after_label) {
  std::string out = "| Cell | Pairs | Metric | " + before_label + " | " + after_label +
                    " | Difference [95 % CI] | McNemar p |\n|---|---:|---|---:|---:|---|---:|\n";
  auto rows = [&](const std::string& name, const PairedBlock& b) {
    const std::pair<const char*, const PairedRate*> metrics[] = {
        {"SPL", &b.spl}, {"NSR", &b.nsr}, {"SSR", &b.ssr}};
    for (const auto& [metric, r] : metrics) {
      const bool binary = r != &b.spl;
      out += "| " + name + " | " + std::to_string(b.pairs) + " | " + metric + " | " +
             pct(r->before) + " | " + pct(r->after) + " | " + signed_pct(r->diff()) + " [" +
             signed_pct(r->ci_lo) + ", " + signed_pct(r->ci_hi) + "] | " +
             (binary ? p_text(r->p_value) + " (" + std::to_string(r->before_only) + " vs " +
                           std::to_string(r->after_only) + ")"
                     : "-") +
             " |\n";
    }
  };
  for (const auto& [cell, b] : c.cells) rows(cell, b);
  if (c.cells.size() > 1) rows("all", c.overall);
  out += "\nPercentages. The interval is a paired bootstrap over episodes (" +
         std::to_string(c.bootstrap_samples) +
         " samples); McNemar's exact test counts the pairs only one side solved (before vs "
         "after).\n";
  return out;
}

}  // namespace cogddn::core
