#include "core/kb/stop_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace cogddn::core {

namespace {

constexpr const char* kScorePrefix = "score:";
constexpr const char* kGoalDistancePrefix = "goal_m:";
// Judged distances outside this range say little of a stop's (a Done is rarely that far).
constexpr double kReachMinJudgedM = 0.3, kReachMaxJudgedM = 3.0;
// How many of the stops a reach estimate drew on are listed.
constexpr size_t kReachShown = 4;

// The score's band: floored to a tenth.
double score_band(double score) {
  return std::floor(std::clamp(score, 0.0, 1.0) * 10 + 1e-9) / 10;
}

}  // namespace

std::string stop_score_tag(double score) {
  char text[24];
  std::snprintf(text, sizeof text, "%s%.1f", kScorePrefix, score_band(score));
  return text;
}

std::string stop_goal_distance_tag(double distance_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%s%.2f", kGoalDistancePrefix, std::max(0.0, distance_m));
  return text;
}

std::optional<double> stop_goal_distance_of(const KbEntry& e) {
  const size_t n = std::char_traits<char>::length(kGoalDistancePrefix);
  for (const std::string& t : e.tags)
    if (t.rfind(kGoalDistancePrefix, 0) == 0) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str() + n, &end);
      if (end && *end == '\0' && v >= 0 && std::isfinite(v)) return v;
    }
  return std::nullopt;
}

std::optional<double> stop_score_of(const KbEntry& e) {
  for (const std::string& t : e.tags)
    if (t.rfind(kScorePrefix, 0) == 0) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str() + 6, &end);
      if (end && *end == '\0' && v >= 0 && v <= 1) return v;
    }
  return std::nullopt;
}

std::optional<bool> stop_outcome_of(const KbEntry& e) {
  if (!has_tag(e, kStopTag) || e.situation.target_categories.empty()) return std::nullopt;
  if (has_tag(e, kStopSucceededTag)) return true;
  if (has_tag(e, kStopFailedTag)) return false;
  return std::nullopt;
}

StopCalibration::StopCalibration(const std::vector<std::shared_ptr<const KbEntry>>& entries) {
  for (const auto& e : entries)
    if (e) add(*e);
}

void StopCalibration::add(const KbEntry& e) {
  const std::optional<bool> outcome = stop_outcome_of(e);
  if (!outcome) return;
  stops_[{e.situation.perception, e.situation.target_categories.front()}].push_back(
      {e.id, e.situation.target_distance_m, stop_score_of(e).value_or(1.0), *outcome});
  ++size_;
  // Calibrated reach reads a quantile at every Done: the ratios are kept sorted here.
  const std::optional<double> goal_m = stop_goal_distance_of(e);
  const double judged = e.situation.target_distance_m;
  if (!goal_m || judged < kReachMinJudgedM || judged > kReachMaxJudgedM) return;
  const Ratio r{*goal_m / judged, e.id};
  for (std::vector<Ratio>* v :
       {&ratios_[{e.situation.perception, e.situation.target_categories.front()}],
        &ratios_[{e.situation.perception, ""}]})
    v->insert(std::upper_bound(v->begin(), v->end(), r), r);
}

StopEvidence StopCalibration::evidence(const StopQuery& q, const StopParams& p) const {
  StopEvidence out;
  // The query's score is banded as the entries' are, so equal bands compare equal.
  const double score = score_band(q.score);
  std::vector<std::pair<double, const Stop*>> near;
  auto gather = [&](const std::vector<Stop>& stops) {
    for (const Stop& s : stops) {
      const double dd = std::abs(s.distance_m - q.distance_m);
      const double ds = std::abs(s.score - score);
      if (dd > p.distance_window_m + 1e-9 || ds > p.score_window + 1e-9) continue;
      near.push_back({dd / p.distance_window_m + ds / std::max(p.score_window, 1e-9), &s});
    }
  };
  if (q.category.empty()) {
    for (auto it = stops_.lower_bound({q.perception, ""});
         it != stops_.end() && it->first.first == q.perception; ++it)
      gather(it->second);
  } else if (auto it = stops_.find({q.perception, q.category}); it != stops_.end()) {
    gather(it->second);
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second->id < b.second->id;
  });
  for (const auto& [_, s] : near) {
    (s->succeeded ? out.succeeded : out.failed)++;
    out.entries.push_back(s->id);
  }
  return out;
}

ReachEvidence StopCalibration::reach(const std::string& perception, const std::string& category,
                                     double quantile, int min_stops) const {
  ReachEvidence out;
  const std::vector<Ratio>* ratios = nullptr;
  for (const std::string& key : {category, std::string()}) {
    auto it = ratios_.find({perception, key});
    if (it != ratios_.end() && int(it->second.size()) >= min_stops) {
      ratios = &it->second;
      out.per_category = !key.empty();
      break;
    }
  }
  if (!ratios || ratios->empty()) return out;
  const size_t at =
      std::min(ratios->size() - 1, size_t(std::floor(quantile * double(ratios->size()))));
  out.stops = int(ratios->size());
  out.ratio = (*ratios)[at].first;
  // the stops at and just above the quantile: the ones that set it
  for (size_t i = at; i < ratios->size() && out.entries.size() < kReachShown; ++i)
    out.entries.push_back((*ratios)[i].second);
  return out;
}

}  // namespace cogddn::core
