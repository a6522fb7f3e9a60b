// Detects the hindrances that call the analytic process (System II): a blocked move, no
// progress over k steps, and oscillation (undoing one's own turns, or coming back to the
// same pose). Fed once per executed action.
#pragma once

#include <deque>
#include <optional>

#include "core/agent/action.h"
#include "core/agent/pose.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

struct HindranceSpec {
  int no_progress_steps = 8;        // k
  double exploit_progress_m = 0.3;  // the target must come this much closer in k steps
  double explore_progress_m = 0.5;  // the agent must move this far in 1.5 k steps
  int oscillation_window = 8;
  int explore_blocked_repeats = 2;  // explore replans itself on one blocked move (X)
};

class HindranceDetector {
 public:
  explicit HindranceDetector(HindranceSpec spec = {}) : spec_(spec) {}

  void reset();
  // One executed action; `exploiting` and the target distance (when exploiting) let it
  // judge progress. Returns the hindrance this step revealed, if any.
  std::optional<Hindrance> observe(Action action, bool success, const Pose& pose_after,
                                   bool exploiting, double target_distance_m);
  // After reflection, progress is judged afresh.
  void acknowledge();

 private:
  struct Step {
    Action action;
    bool success;
    Pose pose;
    bool exploiting;
    double target_distance_m;
  };
  HindranceSpec spec_;
  std::deque<Step> history_;
  size_t since_ack_ = 0;
};

}  // namespace cogddn::core
