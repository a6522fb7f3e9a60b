// Calibrated stopping: how Done went before at a target like this one. The analytic process
// writes a stop entry for every Done it learns the outcome of (an exploit situation with
// the category, the estimated distance and bearing, the selected box, the detector's score
// as the tag "score:0.4" and "stop-succeeded" or "stop-failed"); before a Done the fast
// process asks for the stops of the same category and perception at a similar distance and
// score, and does not stop where they mostly failed; it also compares the stops of any
// category here with those one step nearer, and steps closer where nearer paid
// (docs/knowledge_base.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/kb/entry.h"

namespace cogddn::core {

inline constexpr const char* kStopTag = "stop";
inline constexpr const char* kStopSucceededTag = "stop-succeeded";
inline constexpr const char* kStopFailedTag = "stop-failed";

// "score:0.4": the detector's score floored to a tenth (1 for exact detections).
std::string stop_score_tag(double score);
// "goal_m:1.32": how far the goal the stop's box covered really was (written by the
// analytic process after the episode; only when the box covered a goal).
std::string stop_goal_distance_tag(double distance_m);
std::optional<double> stop_goal_distance_of(const KbEntry& entry);
// The score a stop entry's tags hold; nullopt when none does.
std::optional<double> stop_score_of(const KbEntry& entry);
// Whether an entry is a stop entry, and how that stop went (nullopt: not a stop entry).
std::optional<bool> stop_outcome_of(const KbEntry& entry);

struct StopQuery {
  std::string category;    // "" = stops at any category
  std::string perception;  // Situation::perception
  double distance_m = 0;   // the agent's estimate
  double score = 1;
};

struct StopEvidence {
  int succeeded = 0, failed = 0;
  std::vector<int64_t> entries;  // the stops it drew on, nearest first (at most a few shown)
  // (succeeded + 1) / (succeeded + failed + 2): no evidence says even odds
  double success_rate() const { return (succeeded + 1.0) / (succeeded + failed + 2.0); }
  int count() const { return succeeded + failed; }
};

// What past stops with a known true distance say of how far a target judged at some
// distance really is: the judged distance times `ratio`, a quantile of true / judged.
struct ReachEvidence {
  int stops = 0;              // 0: too few to say anything
  bool per_category = false;  // from the category's own stops, else the perception's
  double ratio = 1;
  std::vector<int64_t> entries;  // the stops at and just above the quantile (a few)
};

struct StopParams {
  double distance_window_m = 0.35;  // stops this much nearer or farther count
  double score_window = 0.15;       // ... and this much more or less confident
};

// The stop entries of a knowledge base, by perception and category.
class StopCalibration {
 public:
  StopCalibration() = default;
  explicit StopCalibration(const std::vector<std::shared_ptr<const KbEntry>>& entries);
  void add(const KbEntry& entry);

  StopEvidence evidence(const StopQuery& q, const StopParams& p = {}) const;
  // The `quantile` of true / judged distance over the stops of `category` (at least
  // `min_stops` of them), else over every stop of `perception`, else nothing.
  ReachEvidence reach(const std::string& perception, const std::string& category, double quantile,
                      int min_stops) const;
  size_t size() const { return size_; }

 private:
  struct Stop {
    int64_t id;
    double distance_m, score;
    bool succeeded;
  };
  std::map<std::pair<std::string, std::string>, std::vector<Stop>> stops_;  // perception, cat
  // Sorted true / judged distances of the stops that know the true one, with their entry:
  // per perception and category, and per perception under the category "".
  using Ratio = std::pair<double, int64_t>;
  std::map<std::pair<std::string, std::string>, std::vector<Ratio>> ratios_;
  size_t size_ = 0;
};

}  // namespace cogddn::core
