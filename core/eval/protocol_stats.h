// What kind of episodes a cell held, so a table can be read against DDN's: how many could be
// solved at all, how many started already in view of a goal, how far the goals were
// (geodesic, from the start to the success region: free floor within the success distance of
// a goal object, as SPL's shortest path) and how NSR falls with that distance,
// and the results per goal category. Pure functions of the results, like aggregate.h.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/eval/aggregate.h"

namespace cogddn::core {

// Geodesic distance bins in metres: [0, 1), [1, 2), [2, 4), [4, 8), [8, inf).
inline constexpr std::array<double, 5> kDistanceBinStarts = {0, 1, 2, 4, 8};

struct DistanceBin {
  long episodes = 0;
  long successes = 0;  // NSR's numerator
};

struct ProtocolStats {
  long episodes = 0;
  long solvable = 0;         // the expert could reach a pose that sees a goal
  long start_satisfied = 0;  // ... without moving: a goal is in view within reach at the start
  long unreachable = 0;      // no geodesic distance (counted apart from the bins)
  double median_geodesic_m = 0, p90_geodesic_m = 0;  // over the reachable episodes
  std::array<DistanceBin, kDistanceBinStarts.size()> bins{};
  std::map<std::string, MetricBlock> by_category;
};

ProtocolStats protocol_stats(const std::vector<const EpisodeResult*>& results);

// {"episodes", "solvable_share", "start_satisfied_share", "geodesic_m": {"median", "p90",
//  "unreachable", "histogram": [{"from", "to", "episodes", "nsr"}, ...]}, "by_category"}
Json protocol_stats_to_json(const ProtocolStats& s);

// Per cell and overall: {"overall": {...}, "cells": {"seen-seen": {...}, ...}}.
Json protocol_summary(const std::vector<EpisodeResult>& results);

}  // namespace cogddn::core
