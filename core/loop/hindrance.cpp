#include "core/loop/hindrance.h"

#include <cmath>
#include <string>

namespace cogddn::core {

void HindranceDetector::reset() {
  history_.clear();
  since_ack_ = 0;
}

void HindranceDetector::acknowledge() {
  since_ack_ = 0;
}

std::optional<Hindrance> HindranceDetector::observe(Action action, bool success,
                                                    const Pose& pose_after, bool exploiting,
                                                    double target_distance_m) {
  history_.push_back({action, success, pose_after, exploiting, target_distance_m});
  while (history_.size() > 32) history_.pop_front();
  ++since_ack_;
  const size_t n = history_.size();

  if (action == Action::MoveAhead && !success) {
    if (exploiting)
      return Hindrance{HindranceKind::BlockedMove, "MoveAhead toward the target was blocked"};
    int blocked = 0;
    for (size_t i = n >= 4 ? n - 4 : 0; i < n; ++i)
      blocked += history_[i].action == Action::MoveAhead && !history_[i].success;
    if (blocked >= spec_.explore_blocked_repeats)
      return Hindrance{
          HindranceKind::BlockedMove,
          "MoveAhead was blocked " + std::to_string(blocked) + " times in the last 4 steps"};
  }

  // Oscillation: the last four actions turn back and forth, or a pose repeats three times.
  if (since_ack_ >= 4 && n >= 4) {
    const Action a = history_[n - 4].action, b = history_[n - 3].action, c = history_[n - 2].action,
                 d = history_[n - 1].action;
    const bool turn_a = a == Action::RotateLeft || a == Action::RotateRight;
    const bool turn_b = b == Action::RotateLeft || b == Action::RotateRight;
    if (turn_a && turn_b && a != b && a == c && b == d)
      return Hindrance{HindranceKind::Oscillation, "turning left and right in turn without moving"};
  }
  if (since_ack_ >= size_t(spec_.oscillation_window)) {
    int same = 0;
    for (size_t i = n - size_t(spec_.oscillation_window); i < n; ++i)
      same += distance(history_[i].pose.position, pose_after.position) < 0.05 &&
              history_[i].pose.yaw_deg == pose_after.yaw_deg &&
              history_[i].pose.horizon_deg == pose_after.horizon_deg;
    if (same >= 3)
      return Hindrance{HindranceKind::Oscillation, "back at the same pose three times in " +
                                                       std::to_string(spec_.oscillation_window) +
                                                       " steps"};
  }

  // No progress over k steps.
  const size_t k = size_t(spec_.no_progress_steps);
  if (exploiting && since_ack_ >= k && n >= k) {
    const Step& first = history_[n - k];
    if (first.exploiting && first.target_distance_m - target_distance_m < spec_.exploit_progress_m)
      return Hindrance{HindranceKind::NoProgress,
                       "the target came no closer than " +
                           std::to_string(int(spec_.exploit_progress_m * 100)) + " cm in " +
                           std::to_string(k) + " steps"};
  }
  const size_t ke = k + k / 2;
  if (!exploiting && since_ack_ >= ke && n >= ke) {
    double moved = 0;
    for (size_t i = n - ke; i + 1 < n; ++i)
      moved = std::max(moved, distance(history_[i].pose.position, pose_after.position));
    if (moved < spec_.explore_progress_m)
      return Hindrance{HindranceKind::NoProgress,
                       "I stayed within " + std::to_string(int(spec_.explore_progress_m * 100)) +
                           " cm for " + std::to_string(ke) + " steps"};
  }
  return std::nullopt;
}

}  // namespace cogddn::core
