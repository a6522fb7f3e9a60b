#include "core/reason/builtin/explore_policy.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/kb/entry.h"
#include "core/reason/builtin/geometry_text.h"

namespace cogddn::core {

namespace {

void append(std::vector<Action>& plan, Action a, int n) {
  for (int i = 0; i < n; ++i) plan.push_back(a);
}

int moves_for(double free_m, const ExploreParams& p) {
  const double usable = free_m - p.body_radius_m - 0.15;
  return std::clamp(int(std::floor(usable / p.move_step_m)), 0, p.max_moves);
}

// Parents (receptacles, rooms' furniture) that commonly hold one of the candidates.
std::set<std::string> likely_holders(const std::vector<std::string>& candidates,
                                     const CategoryTable& table) {
  std::set<std::string> out;
  for (size_t i = 0; i < candidates.size() && i < 4; ++i)
    if (const Category* c = table.find(candidates[i]))
      for (const ReceptacleRule& r : c->receptacles)
        if (r.probability >= 0.05) out.insert(r.parent);
  return out;
}

// Moves done since the last turn-in-place: how far the agent has come since it looked around.
int moves_since_scan(const ShortTermMemory& memory) {
  int moves = 0;
  for (auto it = memory.items().rbegin(); it != memory.items().rend(); ++it) {
    if (it->action == Action::RotateLeft || it->action == Action::RotateRight) {
      if (it->count >= 3) break;
      continue;
    }
    if (it->action == Action::MoveAhead && it->success) moves += it->count;
  }
  return moves;
}

// Step 1: tilts the camera to the explore horizon; says why, or nothing when already level.
std::string level_camera(const ExploreContext& ctx, const ExploreParams& p,
                         std::vector<Action>& plan) {
  std::string why;
  if (ctx.pose.horizon_deg != p.explore_horizon_deg) {
    const int steps = (p.explore_horizon_deg - ctx.pose.horizon_deg) / 30;
    append(plan, steps > 0 ? Action::LookDown : Action::LookUp, std::abs(steps));
    why += "I tilt the camera to " + std::to_string(p.explore_horizon_deg) +
           " deg so both the floor and table tops are in view. ";
  }
  return why;
}

// D: why nothing here will do and how open the floor is, whichever step then decides.
std::string describe_view(const ExploreContext& ctx) {
  const FreeSpaceProfile& fs = ctx.free_space;
  double best_open = 0;
  for (float f : fs.free_m) best_open = std::max(best_open, double(f));
  return "Nothing in view satisfies the demand. The floor ahead is clear for " +
         describe_distance(fs.ahead_clear_m) + "; the most open direction reaches " +
         describe_distance(best_open) + ". Recent actions: " + ctx.memory.to_text() +
         (ctx.obstacle_flag ? ". My last move was blocked." : ".");
}

// Newly arrived somewhere (or at the start), or in the middle of looking around, unblocked.
bool due_to_scan(const ExploreContext& ctx, const ExploreParams& p) {
  const int turned = ctx.memory.rotation_since_move_deg(p.rotate_step_deg);
  const int scan_deg = p.scan_rotations * p.rotate_step_deg;
  const bool arrived =
      moves_since_scan(ctx.memory) >= p.scan_after_moves || ctx.memory.items().empty();
  return !ctx.obstacle_flag && (arrived || (std::abs(turned) > 0 && std::abs(turned) < scan_deg &&
                                            moves_since_scan(ctx.memory) == 0));
}

// The holder lesson about `category`, if one says its approaches seldom paid.
const HolderVerdict* lesson_about(const ExploreContext& ctx, const std::string& category) {
  if (!ctx.seldom_paid_holders) return nullptr;
  for (const HolderVerdict& v : *ctx.seldom_paid_holders)
    if (v.receptacle == category) return &v;
  return nullptr;
}

// Step 2: a receptacle that often holds what is wanted is worth a closer look; but where the
// knowledge base says going closer to one seldom paid, only after looking around here.
bool approach_likely_holder(const ExploreContext& ctx, const ExploreParams& p,
                            const std::string& why, Thought& t) {
  std::vector<Action>& plan = t.decision;
  const auto holders = likely_holders(ctx.candidates, ctx.table);
  const Detection* holder = nullptr;
  for (const Detection& d : ctx.detections)
    if (holders.count(d.category) && d.distance_m > 1.3 && d.distance_m < p.receptacle_range_m &&
        (!holder || d.distance_m < holder->distance_m))
      holder = &d;
  if (!holder || ctx.obstacle_flag) return false;
  const int turned = ctx.memory.rotation_since_move_deg(p.rotate_step_deg);
  if (const HolderVerdict* v = lesson_about(ctx, holder->category); v && due_to_scan(ctx, p)) {
    const HolderEvidence& ev = v->evidence;
    append(plan, turned < 0 ? Action::RotateLeft : Action::RotateRight, 3);
    t.reasoning =
        why + "A " + holder->category + " " + describe_bearing(holder->bearing_deg) +
        " often holds a " + ctx.candidates.front() + ", but going closer to one " +
        "brought something that satisfies " +
        (ev.per_category ? "a want for a " + ctx.candidates.front() : std::string("a demand")) +
        " into view in only " + std::to_string(ev.paid) + " of " + std::to_string(ev.count()) +
        " past tries (" + entry_ids_text(ev.entries) + "), so I look around here first (turned " +
        std::to_string(std::abs(turned)) + " deg so far).";
    t.kb_drawn = ev.entries;
    return true;
  }
  t.approached = holder->category;
  const auto turn = turn_towards(holder->bearing_deg, p.rotate_step_deg);
  plan.insert(plan.end(), turn.begin(), turn.end());
  append(plan, Action::MoveAhead,
         std::clamp(int((holder->distance_m - 1.2) / p.move_step_m), 1, p.max_moves));
  t.reasoning = why + "A " + holder->category + " " + describe_bearing(holder->bearing_deg) +
                " often holds a " + ctx.candidates.front() + ", so I go closer to look at it.";
  return true;
}

// Step 2a: a landmark in view that past finds of what is wanted had in view (the learned
// exploration prior) is worth a closer look.
bool approach_landmark(const ExploreContext& ctx, const ExploreParams& p, const std::string& why,
                       Thought& t) {
  if (!ctx.landmark || ctx.obstacle_flag) return false;
  const LandmarkEvidence& ev = *ctx.landmark;
  const Detection* near = nullptr;
  for (const Detection& d : ctx.detections)
    if (d.category == ev.landmark && d.distance_m > 1.3 && d.distance_m < p.receptacle_range_m &&
        (!near || d.distance_m < near->distance_m))
      near = &d;
  if (!near) return false;
  const auto turn = turn_towards(near->bearing_deg, p.rotate_step_deg);
  t.decision.insert(t.decision.end(), turn.begin(), turn.end());
  append(t.decision, Action::MoveAhead,
         std::clamp(int((near->distance_m - 1.2) / p.move_step_m), 1, p.max_moves));
  t.reasoning = why + "In past experiences a " + ev.goal + " was found with a " + ev.landmark +
                " in view (" + std::to_string(ev.together) + " of " +
                std::to_string(ev.goal_finds) + " finds: " + entry_ids_text(ev.entries) +
                "), and a " + ev.landmark + " is " + describe_bearing(near->bearing_deg) +
                ", so I go closer to look there.";
  return true;
}

// Large frontiers near the agent first; those beside visited floor count for less.
const ExplorationMap::Frontier* most_promising_frontier(
    const ExplorationMap& map, const std::vector<ExplorationMap::Frontier>& frontiers,
    Vec2 position) {
  const ExplorationMap::Frontier* best = nullptr;
  double best_score = -1;
  for (const auto& f : frontiers) {
    const double d = distance(f.center, position);
    if (d < 0.6) continue;
    const double score =
        std::sqrt(double(f.cells)) / (1.0 + d) * (map.visited_near(f.center, 0.8) ? 0.3 : 1.0);
    if (score > best_score) best = &f, best_score = score;
  }
  return best;
}

// Step 3: with a long-term map, head for the most promising frontier along seen free floor.
bool head_for_frontier(const ExploreContext& ctx, const ExploreParams& p, const std::string& why,
                       Thought& t) {
  if (!ctx.map) return false;
  const FreeSpaceProfile& fs = ctx.free_space;
  std::vector<Action>& plan = t.decision;
  const auto frontiers = ctx.map->frontiers();
  const ExplorationMap::Frontier* best =
      most_promising_frontier(*ctx.map, frontiers, ctx.pose.position);
  if (!best) return false;
  const auto path = ctx.map->plan(ctx.pose.position, best->center);
  if (path.size() < 2) return false;
  // Aim at a point ~0.75 m along the path, then walk the straight part.
  size_t aim = std::min(path.size() - 1, size_t(std::lround(0.75 / ctx.map->cell_m())));
  const Vec2 target = path[aim];
  const double yaw = yaw_towards(ctx.pose.position, target);
  const double bearing = angle_diff_deg(ctx.pose.yaw_deg, yaw);
  const auto turn = turn_towards(bearing, p.rotate_step_deg);
  plan.insert(plan.end(), turn.begin(), turn.end());
  const double run = std::min(distance(ctx.pose.position, best->center), 2.0);
  const bool facing_now = turn.empty();
  const int moves = facing_now ? std::min(moves_for(fs.ahead_clear_m, p), int(run / p.move_step_m))
                               : std::max(1, int(run / p.move_step_m) / 2);
  append(plan, Action::MoveAhead, std::max(moves, turn.empty() ? 1 : 0));
  t.reasoning = why + "My map shows unexplored space " +
                describe_distance(distance(ctx.pose.position, best->center)) + " away, " +
                describe_bearing(bearing) + "; I head for it along seen free floor.";
  return true;
}

// Step 4: look around when newly arrived somewhere (or at the start), unless blocked.
bool scan_if_arrived(const ExploreContext& ctx, const ExploreParams& p, const std::string& why,
                     Thought& t) {
  if (!due_to_scan(ctx, p)) return false;
  const int turned = ctx.memory.rotation_since_move_deg(p.rotate_step_deg);
  const Action dir = turned < 0 ? Action::RotateLeft : Action::RotateRight;
  append(t.decision, dir, 3);
  t.reasoning = why + "I have not looked around here yet (turned " +
                std::to_string(std::abs(turned)) +
                " deg so far), so I keep turning to scan the room.";
  return true;
}

// Step 5: walk toward the most open direction, preferring straight on and not back.
bool walk_most_open(const ExploreContext& ctx, const ExploreParams& p, const std::string& why,
                    Thought& t) {
  const FreeSpaceProfile& fs = ctx.free_space;
  std::vector<Action>& plan = t.decision;
  int best_bin = -1;
  double best_score = -1;
  for (size_t i = 0; i < fs.free_m.size(); ++i) {
    const double open = fs.free_m[i];
    if (open < p.min_open_m) continue;
    if (ctx.obstacle_flag && std::abs(fs.bearing_deg[i]) < 15) continue;  // X: not straight again
    const double score = open - 0.01 * std::abs(fs.bearing_deg[i]);
    if (score > best_score) best_bin = int(i), best_score = score;
  }
  if (best_bin < 0) return false;
  const double bearing = fs.bearing_deg[size_t(best_bin)];
  const auto turn = turn_towards(bearing, p.rotate_step_deg);
  plan.insert(plan.end(), turn.begin(), turn.end());
  append(plan, Action::MoveAhead, std::max(1, moves_for(fs.free_m[size_t(best_bin)], p)));
  t.reasoning = why + "The floor " + describe_bearing(bearing) + " is open for " +
                describe_distance(fs.free_m[size_t(best_bin)]) +
                ", so I walk that way to reach new space" +
                (ctx.obstacle_flag ? " instead of the blocked way ahead." : ".");
  return true;
}

// Step 6: boxed in: turn a quarter toward the less cluttered side and look again.
void turn_out_of_box(const ExploreContext& ctx, const std::string& why, Thought& t) {
  const FreeSpaceProfile& fs = ctx.free_space;
  double left = 0, right = 0;
  for (size_t i = 0; i < fs.free_m.size(); ++i)
    (fs.bearing_deg[i] < 0 ? left : right) += fs.free_m[i];
  append(t.decision, left > right ? Action::RotateLeft : Action::RotateRight, 3);
  t.reasoning =
      why +
      "No direction in view is open enough to walk, so I turn a quarter to look for a way out.";
}

}  // namespace

std::vector<Action> turn_towards(double bearing_deg, int rotate_step_deg) {
  const int steps = int(std::lround(bearing_deg / rotate_step_deg));
  std::vector<Action> out;
  append(out, steps > 0 ? Action::RotateRight : Action::RotateLeft, std::abs(steps));
  return out;
}

// The steps are tried in order; the first that finds something to do writes the plan's R.
Thought explore_plan(const ExploreContext& ctx, const ExploreParams& p) {
  Thought t;
  const std::string why = level_camera(ctx, p, t.decision);
  t.description = describe_view(ctx);
  if (approach_landmark(ctx, p, why, t)) return t;
  if (approach_likely_holder(ctx, p, why, t)) return t;
  if (head_for_frontier(ctx, p, why, t)) return t;
  if (scan_if_arrived(ctx, p, why, t)) return t;
  if (walk_most_open(ctx, p, why, t)) return t;
  turn_out_of_box(ctx, why, t);
  return t;
}

}  // namespace cogddn::core
