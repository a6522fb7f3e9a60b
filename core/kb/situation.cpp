// Situation features, weights and distance; see situation.h for the layout.
#include "core/kb/situation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cogddn::core {

namespace {

constexpr int kBearingLane = 0;
constexpr int kDistanceLane = 1;
constexpr int kFreeFirstLane = 2;
constexpr int kObstacleLane = kFreeFirstLane + kFreeAheadBins;
constexpr int kHorizonLane = kObstacleLane + 1;
static_assert(kHorizonLane + 1 == kSituationFeatureDims);

constexpr double kBearingScaleDeg = 30.0;  // one rotation step
constexpr double kDistanceScaleM = 1.0;
constexpr double kDistanceCapM = 20.0;
constexpr double kHorizonScaleDeg = 30.0;  // one look step

constexpr SituationFeatures make_weights(float bearing, float distance, float free_bin,
                                         float obstacle, float horizon) {
  SituationFeatures w{};
  w[kBearingLane] = bearing;
  w[kDistanceLane] = distance;
  for (int i = 0; i < kFreeAheadBins; ++i) w[kFreeFirstLane + i] = free_bin;
  w[kObstacleLane] = obstacle;
  w[kHorizonLane] = horizon;
  return w;
}

constexpr SituationFeatures kExploitWeights = make_weights(1.0f, 1.0f, 0.05f, 0.5f, 0.25f);
constexpr SituationFeatures kExploreWeights = make_weights(0.0f, 0.0f, 0.5f, 1.0f, 0.25f);

}  // namespace

std::optional<KbProcess> parse_kb_process(std::string_view name) {
  if (name == "explore") return KbProcess::Explore;
  if (name == "exploit") return KbProcess::Exploit;
  return std::nullopt;
}

std::string_view kb_process_name(KbProcess process) {
  return process == KbProcess::Explore ? "explore" : "exploit";
}

SituationFeatures situation_features(const Situation& s) {
  SituationFeatures f{};
  f[kBearingLane] = float(std::clamp(s.target_bearing_deg, -180.0, 180.0) / kBearingScaleDeg);
  f[kDistanceLane] = float(std::clamp(s.target_distance_m, 0.0, kDistanceCapM) / kDistanceScaleM);
  for (int i = 0; i < kFreeAheadBins; ++i)
    f[kFreeFirstLane + i] = std::clamp(s.free_ahead_m[i], 0.0f, kFreeAheadCapM) / kFreeAheadCapM;
  f[kObstacleLane] = s.obstacle_flag ? 1.0f : 0.0f;
  f[kHorizonLane] = float(s.horizon_deg / kHorizonScaleDeg);
  return f;
}

const SituationFeatures& situation_weights(KbProcess process) {
  return process == KbProcess::Explore ? kExploreWeights : kExploitWeights;
}

SituationFeatures weighted_situation_features(const Situation& s, KbProcess process) {
  SituationFeatures f = situation_features(s);
  const SituationFeatures& w = situation_weights(process);
  for (int i = 0; i < kSituationFeatureDims; ++i) f[i] *= std::sqrt(w[i]);
  return f;
}

double situation_distance(const Situation& a, const Situation& b) {
  if (a.process != b.process) return std::numeric_limits<double>::infinity();
  const SituationFeatures fa = situation_features(a);
  const SituationFeatures fb = situation_features(b);
  const SituationFeatures& w = situation_weights(a.process);
  double sum = 0;
  for (int i = 0; i < kSituationFeatureDims; ++i) {
    const double d = double(fa[i]) - double(fb[i]);
    sum += double(w[i]) * d * d;
  }
  return std::sqrt(sum);
}

Status validate_situation(const Situation& s) {
  if (!std::isfinite(s.target_bearing_deg) || std::abs(s.target_bearing_deg) > 180.0)
    return Error{"situation.target_bearing_deg", "must be a number in [-180, 180]"};
  if (!std::isfinite(s.target_distance_m) || s.target_distance_m < 0)
    return Error{"situation.target_distance_m", "must be a number >= 0"};
  for (int i = 0; i < kFreeAheadBins; ++i) {
    if (!std::isfinite(s.free_ahead_m[i]) || s.free_ahead_m[i] < 0)
      return Error{"situation.free_ahead_m[" + std::to_string(i) + "]", "must be a number >= 0"};
  }
  if (s.horizon_deg < -90 || s.horizon_deg > 90)
    return Error{"situation.horizon_deg", "must lie in [-90, 90]"};
  if (s.process == KbProcess::Exploit && s.target_categories.empty())
    return Error{"situation.target_categories", "an exploit situation needs its target's category"};
  for (size_t i = 0; i < s.target_categories.size(); ++i) {
    if (s.target_categories[i].empty())
      return Error{"situation.target_categories[" + std::to_string(i) + "]", "is empty"};
  }
  return Ok{};
}

Json situation_to_json(const Situation& s) {
  Json free = Json::array();
  for (float v : s.free_ahead_m) free.push_back(v);
  Json j{{"process", std::string(kb_process_name(s.process))},
         {"target_categories", s.target_categories},
         {"target_bearing_deg", s.target_bearing_deg},
         {"target_distance_m", s.target_distance_m},
         {"free_ahead_m", std::move(free)},
         {"obstacle_flag", s.obstacle_flag},
         {"horizon_deg", s.horizon_deg}};
  if (!s.perception.empty()) j["perception"] = s.perception;
  return j;
}

Result<Situation> situation_from_json(const JsonView& j) {
  try {
    Situation s;
    const JsonView process = j["process"];
    const std::string process_name = process.str();
    if (auto cats = j.get("target_categories")) {
      for (size_t i = 0; i < cats->size(); ++i) s.target_categories.push_back(cats->at(i).str());
    }
    if (auto v = j.get("target_bearing_deg")) s.target_bearing_deg = v->number_in(-180, 180);
    if (auto v = j.get("target_distance_m")) s.target_distance_m = v->number_in(0, 1e6);
    if (auto free = j.get("free_ahead_m")) {
      if (free->size() != size_t(kFreeAheadBins))
        free->fail("expected " + std::to_string(kFreeAheadBins) + " bins, got " +
                   std::to_string(free->size()));
      for (int i = 0; i < kFreeAheadBins; ++i)
        s.free_ahead_m[i] = float(free->at(size_t(i)).number_in(0, 1e6));
    }
    if (auto v = j.get("obstacle_flag")) s.obstacle_flag = v->boolean();
    if (auto v = j.get("horizon_deg")) s.horizon_deg = int(v->integer());
    if (auto v = j.get("perception")) s.perception = v->str();
    const auto parsed = parse_kb_process(process_name);
    if (!parsed) process.fail("\"" + process_name + "\" is not \"explore\" or \"exploit\"");
    s.process = *parsed;
    return s;
  } catch (const JsonError& e) {
    return e.error();
  }
}

}  // namespace cogddn::core
