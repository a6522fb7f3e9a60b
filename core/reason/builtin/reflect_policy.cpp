#include "core/reason/builtin/reflect_policy.h"

#include <algorithm>
#include <cmath>
#include <optional>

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

// What the diagnosis says: why the decision failed and what the corrected plan does.
struct Diagnosis {
  std::string cause;
  std::string fix;
};

// The quarter to take when nothing else decides: the side whose floor is more open.
double more_open_side(const FreeSpaceProfile& fs) {
  return side_openness(fs, 1) >= side_openness(fs, -1) ? 1 : -1;
}

// A blocked move: through the open gap nearest the wanted bearing (turning back toward the
// target when exploiting), or, with no gap, a quarter turn to the more open side.
Diagnosis correct_blocked_move(const ReflectInput& in, const ReflectParams& p, bool exploiting,
                               double wanted, std::vector<Action>& s) {
  const FreeSpaceProfile& now = in.now.free_space;
  Diagnosis d;
  d.cause = in.before.free_space.ahead_clear_m >= 0.5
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
    d.fix = "The gap " + describe_bearing(b) + " is open for " +
            describe_distance(now.free_m[size_t(gap)]) + "; I go through it" +
            (exploiting ? " and turn back toward the " + in.target_before->category : "") + ".";
  } else {
    const double sign = more_open_side(now);
    append(s, sign > 0 ? Action::RotateRight : Action::RotateLeft, 3);
    append(s, Action::MoveAhead, 1);
    d.fix = std::string("No gap is open in view, so I turn a quarter to the ") +
            (sign > 0 ? "right" : "left") + ", the more open side, and step on.";
  }
  return d;
}

struct Opening {
  double bearing_deg = 0;  // from the heading now, + right
  double free_m = 0;
};

// The most open direction seen from here; nullopt when none reaches `min_free_m`. Straight on
// is preferred a little over turning.
std::optional<Opening> most_open_seen(const ReflectInput& in, double min_free_m) {
  std::optional<Opening> best;
  double best_score = 0;
  if (!in.seen_here) return best;
  for (const SeenOpening& o : *in.seen_here) {
    const double bearing = angle_diff_deg(in.now.obs.pose.yaw_deg, o.yaw_deg);
    const double score = o.free_m - 0.005 * std::abs(bearing);
    if (o.free_m >= min_free_m && (!best || score > best_score))
      best = Opening{bearing, o.free_m}, best_score = score;
  }
  return best;
}

// Steps to leave a stalled spot along `free_m` of floor: two short of it, one to four.
int moves_out(double free_m) {
  return std::clamp(int(free_m / 0.25) - 2, 1, 4);
}

// No progress: round what stands before the target when exploiting, else leave the spot.
Diagnosis correct_no_progress(const ReflectInput& in, const ReflectParams& p, bool exploiting,
                              std::vector<Action>& s) {
  const FreeSpaceProfile& now = in.now.free_space;
  Diagnosis d;
  if (exploiting) {
    d.cause = "Heading straight for the " + in.target_before->category +
              " kept me in place: something stands between us.";
    const double sign = more_open_side(now);
    const Action away = sign > 0 ? Action::RotateRight : Action::RotateLeft;
    const Action back = sign > 0 ? Action::RotateLeft : Action::RotateRight;
    append(s, away, 2);
    append(s, Action::MoveAhead, 3);
    append(s, back, 2);
    d.fix = std::string("I take a wide way round on the ") + (sign > 0 ? "right" : "left") +
            ", where the floor is more open, then face it again.";
  } else {
    d.cause = "My exploration plans kept me in the same spot.";
    // Looking around here already showed every way out: take the most open one, not the way
    // behind, whose floor the view now does not show.
    if (const auto open = most_open_seen(in, p.open_gap_m)) {
      const auto turn = turn_towards(open->bearing_deg);
      s.insert(s.end(), turn.begin(), turn.end());
      append(s, Action::MoveAhead, moves_out(open->free_m));
      d.fix = "While here I saw the floor " + describe_bearing(open->bearing_deg) + " open for " +
              describe_distance(open->free_m) + ", the most open way; I leave the spot that way.";
      return d;
    }
    append(s, Action::RotateRight, 6);
    append(s, Action::MoveAhead, moves_out(now.free_m.empty() ? 1.0 : now.ahead_clear_m));
    d.fix = "I turn around and leave this spot the way that is open.";
  }
  return d;
}

// Oscillation: commit to the more open side and move on before deciding again.
Diagnosis correct_oscillation(const FreeSpaceProfile& now, std::vector<Action>& s) {
  Diagnosis d;
  d.cause = "I undid my own turns: two choices looked equally good and I kept switching.";
  const double sign = more_open_side(now);
  append(s, sign > 0 ? Action::RotateRight : Action::RotateLeft, 2);
  append(s, Action::MoveAhead, 2);
  d.fix = std::string("I commit to the ") + (sign > 0 ? "right" : "left") +
          " and move on before deciding again.";
  return d;
}

// D: the hindrance, the decision it defeated and how open the floor is now.
std::string describe_hindrance(const ReflectInput& in) {
  const std::string failed =
      "My decision was " + actions_text(in.failed_thought.decision) +
      (in.failed_thought.reasoning.empty() ? "" : " (\"" + in.failed_thought.reasoning + "\")");
  return "Hindrance: " + std::string(hindrance_name(in.hindrance.kind)) + ", " +
         in.hindrance.detail + ". " + failed + ". Now the floor ahead is clear for " +
         describe_distance(in.now.free_space.ahead_clear_m) + ".";
}

}  // namespace

Thought reflect_plan(const ReflectInput& in, const ReflectParams& p) {
  Thought t;
  const FreeSpaceProfile& now = in.now.free_space;
  const bool exploiting = in.failed_process == KbProcess::Exploit && in.target_before.has_value();
  const double wanted = exploiting ? in.target_before->bearing_deg : 0.0;
  std::vector<Action>& s = t.decision;
  t.description = describe_hindrance(in);

  Diagnosis d;
  switch (in.hindrance.kind) {
    case HindranceKind::BlockedMove:
      d = correct_blocked_move(in, p, exploiting, wanted, s);
      break;
    case HindranceKind::NoProgress:
      d = correct_no_progress(in, p, exploiting, s);
      break;
    case HindranceKind::Oscillation:
      d = correct_oscillation(now, s);
      break;
  }
  // A plan that starts by walking into what just blocked it is no correction.
  if (!s.empty() && s.front() == Action::MoveAhead && !clear_to_move(now, p.exploit))
    s.insert(s.begin(), Action::RotateRight);
  t.reasoning = d.cause + " " + d.fix;
  return t;
}

}  // namespace cogddn::core
