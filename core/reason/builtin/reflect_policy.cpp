#include "core/reason/builtin/reflect_policy.h"

#include <cmath>

#include "core/loop/exploration_map.h"
#include "core/reason/builtin/explore_policy.h"
#include "core/reason/builtin/geometry_text.h"

namespace cogddn::core {

namespace {

void append(std::vector<Action>& plan, Action a, int n) {
  for (int i = 0; i < n; ++i) plan.push_back(a);
}

// The open gap (bin) nearest the wanted bearing, away from the blocked centre; -1 if none.
int best_gap(const FreeSpaceProfile& fs, double wanted_bearing_deg, double min_free_m) {
  int best = -1;
  double best_cost = 1e9;
  for (size_t i = 0; i < fs.free_m.size(); ++i) {
    if (fs.free_m[i] < min_free_m || std::abs(fs.bearing_deg[i]) < 15) continue;
    const double cost = std::abs(fs.bearing_deg[i] - wanted_bearing_deg) - 0.2 * fs.free_m[i];
    if (cost < best_cost) best = int(i), best_cost = cost;
  }
  return best;
}

double side_openness(const FreeSpaceProfile& fs, double sign) {
  double sum = 0;
  for (size_t i = 0; i < fs.free_m.size(); ++i)
    if (fs.bearing_deg[i] * sign > 0) sum += fs.free_m[i];
  return sum;
}

std::string actions_text(const std::vector<Action>& s) {
  std::string out;
  for (Action a : s) out += (out.empty() ? "" : ", ") + std::string(action_name(a));
  return out.empty() ? "nothing" : out;
}

}  // namespace

Thought reflect_plan(const ReflectInput& in, const ReflectParams& p) {
  Thought t;
  const FreeSpaceProfile& now = in.now.free_space;
  const bool exploiting = in.failed_process == KbProcess::Exploit && in.target_before.has_value();
  const double wanted = exploiting ? in.target_before->bearing_deg : 0.0;
  std::vector<Action>& s = t.decision;

  const std::string failed =
      "My decision was " + actions_text(in.failed_thought.decision) +
      (in.failed_thought.reasoning.empty() ? "" : " (\"" + in.failed_thought.reasoning + "\")");
  t.description = "Hindrance: " + std::string(hindrance_name(in.hindrance.kind)) + ", " +
                  in.hindrance.detail + ". " + failed + ". Now the floor ahead is clear for " +
                  describe_distance(now.ahead_clear_m) + ".";

  std::string cause, fix;
  switch (in.hindrance.kind) {
    case HindranceKind::BlockedMove: {
      cause = in.before.free_space.ahead_clear_m >= 0.5
                  ? "Depth showed " + describe_distance(in.before.free_space.ahead_clear_m) +
                        " clear ahead, yet my body hit something: an obstacle low or beside my "
                        "path that the "
                        "straight corridor missed."
                  : "I moved although depth showed only " +
                        describe_distance(in.before.free_space.ahead_clear_m) +
                        " clear ahead, too little for my step and body.";
      const int gap = best_gap(now, wanted, p.open_gap_m);
      if (gap >= 0) {
        const double b = now.bearing_deg[size_t(gap)];
        const auto turn = turn_towards(b);
        s.insert(s.end(), turn.begin(), turn.end());
        append(s, Action::MoveAhead, p.detour_moves);
        if (exploiting) {
          const auto back = turn_towards(-b);
          s.insert(s.end(), back.begin(), back.end());
        }
        fix = "The gap " + describe_bearing(b) + " is open for " +
              describe_distance(now.free_m[size_t(gap)]) + "; I go through it" +
              (exploiting ? " and turn back toward the " + in.target_before->category : "") + ".";
      } else {
        const double sign = side_openness(now, 1) >= side_openness(now, -1) ? 1 : -1;
        append(s, sign > 0 ? Action::RotateRight : Action::RotateLeft, 3);
        append(s, Action::MoveAhead, 1);
        fix = std::string("No gap is open in view, so I turn a quarter to the ") +
              (sign > 0 ? "right" : "left") + ", the more open side, and step on.";
      }
      break;
    }
    case HindranceKind::NoProgress: {
      if (exploiting) {
        cause = "Heading straight for the " + in.target_before->category +
                " kept me in place: something stands between us.";
        const double sign = side_openness(now, 1) >= side_openness(now, -1) ? 1 : -1;
        const Action away = sign > 0 ? Action::RotateRight : Action::RotateLeft;
        const Action back = sign > 0 ? Action::RotateLeft : Action::RotateRight;
        append(s, away, 2);
        append(s, Action::MoveAhead, 3);
        append(s, back, 2);
        fix = std::string("I take a wide way round on the ") + (sign > 0 ? "right" : "left") +
              ", where the floor is more open, then face it again.";
      } else {
        cause = "My exploration plans kept me in the same spot.";
        append(s, Action::RotateRight, 6);
        const int moves =
            std::max(1, int((now.free_m.empty() ? 1.0 : now.ahead_clear_m) / 0.25) - 2);
        append(s, Action::MoveAhead, std::min(moves, 4));
        fix = "I turn around and leave this spot the way that is open.";
      }
      break;
    }
    case HindranceKind::Oscillation: {
      cause = "I undid my own turns: two choices looked equally good and I kept switching.";
      const double sign = side_openness(now, 1) >= side_openness(now, -1) ? 1 : -1;
      append(s, sign > 0 ? Action::RotateRight : Action::RotateLeft, 2);
      append(s, Action::MoveAhead, 2);
      fix = std::string("I commit to the ") + (sign > 0 ? "right" : "left") +
            " and move on before deciding again.";
      break;
    }
  }
  // A plan that starts by walking into what just blocked it is no correction.
  if (!s.empty() && s.front() == Action::MoveAhead && !clear_to_move(now, p.exploit))
    s.insert(s.begin(), Action::RotateRight);
  t.reasoning = cause + " " + fix;
  return t;
}

}  // namespace cogddn::core
