// Sections: [camera geometry] [goal test] [search]
#include "sim/nav/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <queue>

#include "sim/nav/astar.h"
#include "sim/nav/distance_field.h"
#include "sim/nav/motion.h"

namespace cogddn::sim {

// ---- [camera geometry] ------------------------------------------------------------------

bool centre_in_frame(const core::AgentSpec& agent, const LatticePlannerSpec& spec,
                     const core::Pose& pose, Vec3 target) {
  const double yaw = core::deg_to_rad(pose.yaw_deg), pitch = core::deg_to_rad(pose.horizon_deg);
  // Unity camera axes: forward along the heading tilted down by the horizon, right = +x at yaw 0
  const Vec3 forward{std::sin(yaw) * std::cos(pitch), -std::sin(pitch),
                     std::cos(yaw) * std::cos(pitch)};
  const Vec3 right{std::cos(yaw), 0, -std::sin(yaw)};
  const Vec3 up{std::sin(yaw) * std::sin(pitch), std::cos(pitch), std::cos(yaw) * std::sin(pitch)};
  const Vec3 d = target - Vec3{pose.position.x, agent.camera_height_m, pose.position.z};
  const double z = d.dot(forward);
  if (z <= 1e-6) return false;
  const double limit = std::tan(core::deg_to_rad(0.5 * spec.fov_deg - spec.fov_margin_deg));
  return std::abs(d.dot(right)) <= z * limit && std::abs(d.dot(up)) <= z * limit;
}

std::optional<int> horizon_seeing(const core::AgentSpec& agent, const LatticePlannerSpec& spec,
                                  const core::Pose& pose, Vec3 target) {
  const int step = std::max(1, agent.look_step_deg);
  std::optional<int> best;
  for (int k = -360 / step; k <= 360 / step; ++k) {
    const int h = pose.horizon_deg + k * step;
    if (h < agent.min_horizon_deg || h > agent.max_horizon_deg) continue;
    if (best && std::abs(k) >= std::abs(*best - pose.horizon_deg) / step) continue;
    core::Pose p = pose;
    p.horizon_deg = h;
    if (centre_in_frame(agent, spec, p, target)) best = h;
  }
  return best;
}

namespace {

// ---- [goal test] ------------------------------------------------------------------------

struct GoalTest {
  const Occupancy& occ;
  const core::AgentSpec& agent;
  const LatticePlannerSpec& spec;
  const std::vector<LatticeGoal>& goals;
  double reach_m;

  // Whether the goal is in reach and sight from this position (any yaw).
  bool sees_from(Vec2 p, const LatticeGoal& g) const {
    return core::distance(p, g.center.xz()) <= reach_m &&
           occ.line_of_sight(p, g.center.xz(), g.object_index);
  }
  // The first goal this pose sees within `reach` (after looking up or down), and the
  // horizon to look at.
  std::optional<std::pair<int, int>> satisfied(const core::Pose& pose, double reach) const {
    for (size_t i = 0; i < goals.size(); ++i) {
      const Vec2 c = goals[i].center.xz();
      const double d = core::distance(pose.position, c);
      if (d > reach) continue;
      // cheap bearing filter before the frame and sight tests
      const double bearing =
          std::abs(core::angle_diff_deg(pose.yaw_deg, core::yaw_towards(pose.position, c)));
      if (d > 0.05 && bearing > 0.5 * spec.fov_deg) continue;
      const auto h = horizon_seeing(agent, spec, pose, goals[i].center);
      if (!h || !occ.line_of_sight(pose.position, c, goals[i].object_index)) continue;
      return std::pair{int(i), *h};
    }
    return std::nullopt;
  }
  // Turns still needed to bring the nearest goal within the frame's half-width.
  double turns_to_face(const core::Pose& pose) const {
    double best = 180;
    for (const LatticeGoal& g : goals)
      if (core::distance(pose.position, g.center.xz()) <= reach_m + occ.cell_m())
        best = std::min(best, std::abs(core::angle_diff_deg(
                                  pose.yaw_deg, core::yaw_towards(pose.position, g.center.xz()))));
    return std::max(0.0, best - (0.5 * spec.fov_deg - spec.fov_margin_deg)) /
           std::max(1, agent.rotate_step_deg);
  }
};

// ---- [search] ---------------------------------------------------------------------------

struct Node {
  core::Pose pose;
  int parent = -1;
  core::Action via = core::Action::Done;
  int g = 0;
};

void append_looks(LatticePlan& plan, const core::AgentSpec& agent, int target_horizon) {
  while (plan.final_pose.horizon_deg != target_horizon) {
    const bool down = target_horizon > plan.final_pose.horizon_deg;
    plan.actions.push_back(down ? core::Action::LookDown : core::Action::LookUp);
    plan.final_pose.horizon_deg += down ? agent.look_step_deg : -agent.look_step_deg;
  }
}

// Per-query state arrays, reused on one thread; a stamp marks the current query's entries.
struct Scratch {
  std::vector<int> node_of;
  std::vector<uint32_t> stamp_of, closed_at;
  uint32_t stamp = 0;

  void prepare(size_t n) {
    if (node_of.size() != n) {
      node_of.assign(n, -1);
      stamp_of.assign(n, 0);
      closed_at.assign(n, 0);
      stamp = 0;
    }
    if (++stamp == 0) {
      std::fill(stamp_of.begin(), stamp_of.end(), 0);
      std::fill(closed_at.begin(), closed_at.end(), 0);
      stamp = 1;
    }
  }
  int node(size_t k) const { return stamp_of[k] == stamp ? node_of[k] : -1; }
  void set_node(size_t k, int i) { node_of[k] = i, stamp_of[k] = stamp; }
  bool closed(size_t k) const { return closed_at[k] == stamp; }
  void close(size_t k) { closed_at[k] = stamp; }
};

}  // namespace

LatticePlan plan_on_lattice(const Occupancy& occ, const core::AgentSpec& agent,
                            const core::Pose& start, const std::vector<LatticeGoal>& goals,
                            const LatticePlannerSpec& spec) {
  LatticePlan plan;
  plan.final_pose = start;
  const GoalTest test{occ, agent, spec, goals, agent.success_distance_m - spec.reach_margin_m};
  if (auto hit = test.satisfied(start, test.reach_m)) {
    plan.reached = true;
    plan.goal_index = hit->first;
    append_looks(plan, agent, hit->second);
    return plan;
  }
  const int start_region = occ.region_of(start.position);
  if (start_region < 0 || goals.empty() || agent.move_step_m <= 0) return plan;

  // Cells whose centre has a goal in reach and sight: the search's targets. A state counts
  // as arrived when its cell is one of them and its exact pose frames and sees the goal
  // within reach + one cell (still inside the success distance, since the margin is larger).
  std::vector<Vec2> centres;
  for (const LatticeGoal& g : goals) centres.push_back(g.center.xz());
  std::vector<int> sources;
  std::vector<uint8_t> is_source(occ.free_cells().size(), 0);
  for (int i : goal_cells(occ, centres, test.reach_m)) {
    if (occ.region_cells()[size_t(i)] != start_region) continue;
    const Vec2 p = occ.center_of(occ.cell_at(i));
    if (std::any_of(goals.begin(), goals.end(),
                    [&](const LatticeGoal& g) { return test.sees_from(p, g); }))
      sources.push_back(i), is_source[size_t(i)] = 1;
  }
  if (sources.empty()) return plan;
  const int start_cell = occ.index_of(occ.cell_of(start.position));
  const DistanceField field = distance_field(occ, sources, start_cell);
  const double arrive_reach_m = std::min(test.reach_m + occ.cell_m(), agent.success_distance_m);

  const int yaw_gcd = std::gcd(360, std::max(1, agent.rotate_step_deg));
  const int yaw_count = 360 / yaw_gcd;
  auto key = [&](const core::Pose& p) {
    const int yaw_index = core::wrap_yaw(p.yaw_deg - start.yaw_deg) / yaw_gcd;
    return size_t(occ.index_of(occ.cell_of(p.position))) * size_t(yaw_count) + size_t(yaw_index);
  };
  // Moves left (the field over the step) plus the turns the pose needs: towards the
  // field's steepest descent (beyond 45 degrees of slack) or, at a target cell, to frame it.
  auto heuristic = [&](const core::Pose& p) {
    const Cell c = occ.cell_of(p.position);
    const double d = field.at_least(occ.index_of(c));
    if (!std::isfinite(d)) return d;
    if (is_source[size_t(occ.index_of(c))]) return test.turns_to_face(p);
    double best = d;
    Cell down = c;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const Cell n{c.col + dc, c.row + dr};
        if (!occ.cell_free(n)) continue;
        const double dn = field.at_least(occ.index_of(n));
        if (dn < best) best = dn, down = n;
      }
    double turns = 0;
    if (!(down == c)) {
      const double off = std::abs(core::angle_diff_deg(
          p.yaw_deg, core::yaw_towards(occ.center_of(c), occ.center_of(down))));
      turns = std::max(0.0, off - 45) / std::max(1, agent.rotate_step_deg);
    }
    return d / agent.move_step_m + turns;
  };

  thread_local Scratch scratch;
  scratch.prepare(size_t(occ.width()) * size_t(occ.height()) * size_t(yaw_count));
  std::vector<Node> nodes{{start, -1, core::Action::Done, 0}};
  scratch.set_node(key(start), 0);
  // (f, h, node): ties on f go to the state nearer the goal
  using Entry = std::tuple<double, double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const double w = std::max(1.0, spec.heuristic_weight);
  open.push({w * heuristic(start), heuristic(start), 0});
  constexpr core::Action kMoves[3] = {core::Action::MoveAhead, core::Action::RotateLeft,
                                      core::Action::RotateRight};
  while (!open.empty() && plan.expansions < spec.max_expansions) {
    const int cur = std::get<2>(open.top());
    open.pop();
    const size_t cur_key = key(nodes[size_t(cur)].pose);
    if (scratch.closed(cur_key) || scratch.node(cur_key) != cur) continue;
    scratch.close(cur_key);
    ++plan.expansions;
    const Node node = nodes[size_t(cur)];
    const int cell = occ.index_of(occ.cell_of(node.pose.position));
    if (is_source[size_t(cell)]) {
      if (auto hit = test.satisfied(node.pose, arrive_reach_m)) {
        for (int i = cur; nodes[size_t(i)].parent >= 0; i = nodes[size_t(i)].parent)
          plan.actions.push_back(nodes[size_t(i)].via);
        std::reverse(plan.actions.begin(), plan.actions.end());
        plan.reached = true;
        plan.goal_index = hit->first;
        plan.final_pose = node.pose;
        append_looks(plan, agent, hit->second);
        return plan;
      }
    }
    for (core::Action a : kMoves) {
      const MotionResult next = apply_action(occ, agent, node.pose, a);
      if (!next.success) continue;
      const size_t k = key(next.pose);
      if (scratch.closed(k)) continue;
      const int g = node.g + 1;
      const int existing = scratch.node(k);
      if (existing >= 0 && nodes[size_t(existing)].g <= g) continue;
      const double h = heuristic(next.pose);
      if (!std::isfinite(h)) continue;
      scratch.set_node(k, int(nodes.size()));
      nodes.push_back({next.pose, cur, a, g});
      open.push({g + w * h, h, int(nodes.size()) - 1});
    }
  }
  return plan;
}

}  // namespace cogddn::sim
