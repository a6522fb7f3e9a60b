#include "core/loop/exploration_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/perception/camera_frame.h"
#include "core/perception/free_space.h"

namespace cogddn::core {

ExplorationMap::ExplorationMap(Vec2 origin, ExplorationMapSpec spec) : spec_(spec) {
  n_ = int(std::ceil(spec_.extent_m / spec_.cell_m));
  origin_ = {origin.x - spec_.extent_m / 2, origin.z - spec_.extent_m / 2};
  cells_.assign(size_t(n_) * n_, Unknown);
  visited_.assign(size_t(n_) * n_, 0);
}

std::pair<int, int> ExplorationMap::cell_of(Vec2 p) const {
  return {int(std::floor((p.x - origin_.x) / spec_.cell_m)),
          int(std::floor((p.z - origin_.z) / spec_.cell_m))};
}

Vec2 ExplorationMap::center_of(int i, int j) const {
  return {origin_.x + (i + 0.5) * spec_.cell_m, origin_.z + (j + 0.5) * spec_.cell_m};
}

void ExplorationMap::integrate(const Frame& frame, const Pose& pose, double camera_height_m) {
  if (frame.depth_m.size() != frame.pixel_count()) return;
  const LevelRays rays(frame, pose.horizon_deg);
  const int stride = std::max(1, spec_.pixel_stride);
  for (int v = 0; v < frame.height; v += stride)
    for (int u = 0; u < frame.width; u += stride) {
      const float d = frame.depth_m[size_t(v) * frame.width + u];
      if (!std::isfinite(d) || d <= 0) continue;
      const Vec3 level = rays.point(u, v, d);
      const double range = std::hypot(level.x, level.z);
      if (range > spec_.max_range_m) continue;
      const double height = level.y + camera_height_m;
      const Vec3 world = level_to_world(level, pose, camera_height_m);
      auto [i, j] = cell_of(world.xz());
      if (!inside(i, j)) continue;
      uint8_t& c = cells_[size_t(j) * n_ + i];
      if (height >= kObstacleMinHeight_m && height <= kObstacleMaxHeight_m) {
        c = Obstacle;
      } else if (height < kObstacleMinHeight_m && c != Obstacle) {
        c = Free;
      }
    }
  inflation_dirty_ = true;
}

void ExplorationMap::integrate_profile(const FreeSpaceProfile& profile, const Pose& pose) {
  // The profile's cap (5 m) means "nothing seen": only shorter distances end in an obstacle.
  constexpr double kCapM = 5.0 - 1e-3;
  const double step = spec_.cell_m / 2;
  for (size_t b = 0; b < profile.free_m.size() && b < profile.bearing_deg.size(); ++b) {
    const double free_m = profile.free_m[b];
    const Vec2 dir = heading(pose.yaw_deg + profile.bearing_deg[b]);
    const double reach = std::min(free_m, spec_.max_range_m);
    for (double r = 0; r < reach - spec_.cell_m; r += step) {
      auto [i, j] = cell_of(pose.position + dir * r);
      if (!inside(i, j)) break;
      uint8_t& c = cells_[size_t(j) * n_ + i];
      if (c != Obstacle) c = Free;
    }
    if (free_m < kCapM && free_m <= spec_.max_range_m) {
      auto [i, j] = cell_of(pose.position + dir * free_m);
      if (inside(i, j)) cells_[size_t(j) * n_ + i] = Obstacle;
    }
  }
  inflation_dirty_ = true;
}

void ExplorationMap::mark_visited(Vec2 p) {
  auto [i, j] = cell_of(p);
  const int r = int(std::ceil(spec_.agent_radius_m / spec_.cell_m));
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      if (!inside(i + di, j + dj) || di * di + dj * dj > r * r) continue;
      const size_t k = size_t(j + dj) * n_ + (i + di);
      visited_[k] = 1;
      if (cells_[k] == Unknown) cells_[k] = Free;
    }
  inflation_dirty_ = true;
}

void ExplorationMap::mark_blocked_ahead(const Pose& pose, double distance_m) {
  const Vec2 p = pose.position + heading(pose.yaw_deg) * distance_m;
  auto [i, j] = cell_of(p);
  if (inside(i, j)) cells_[size_t(j) * n_ + i] = Obstacle;
  inflation_dirty_ = true;
}

ExplorationMap::Cell ExplorationMap::at(Vec2 p) const {
  auto [i, j] = cell_of(p);
  return inside(i, j) ? Cell(cells_[size_t(j) * n_ + i]) : Unknown;
}

bool ExplorationMap::visited_near(Vec2 p, double radius_m) const {
  auto [i, j] = cell_of(p);
  const int r = int(std::ceil(radius_m / spec_.cell_m));
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di)
      if (inside(i + di, j + dj) && di * di + dj * dj <= r * r &&
          visited_[size_t(j + dj) * n_ + (i + di)])
        return true;
  return false;
}

void ExplorationMap::rebuild_inflation() const {
  inflated_.assign(cells_.size(), 0);
  const int r = int(std::ceil(spec_.agent_radius_m / spec_.cell_m));
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) {
      if (cells_[size_t(j) * n_ + i] != Obstacle) continue;
      for (int dj = -r; dj <= r; ++dj)
        for (int di = -r; di <= r; ++di)
          if (inside(i + di, j + dj) && di * di + dj * dj <= r * r)
            inflated_[size_t(j + dj) * n_ + (i + di)] = 1;
    }
  inflation_dirty_ = false;
}

bool ExplorationMap::blocked_inflated(int i, int j) const {
  if (inflation_dirty_) rebuild_inflation();
  return inflated_[size_t(j) * n_ + i] != 0;
}

std::vector<ExplorationMap::Frontier> ExplorationMap::frontiers(int min_cells) const {
  std::vector<uint8_t> is_frontier(cells_.size(), 0);
  for (int j = 1; j + 1 < n_; ++j)
    for (int i = 1; i + 1 < n_; ++i) {
      const size_t k = size_t(j) * n_ + i;
      if (cells_[k] != Free || blocked_inflated(i, j)) continue;
      if (cells_[k - 1] == Unknown || cells_[k + 1] == Unknown || cells_[k - n_] == Unknown ||
          cells_[k + n_] == Unknown)
        is_frontier[k] = 1;
    }
  std::vector<Frontier> out;
  std::vector<uint8_t> seen(cells_.size(), 0);
  for (size_t start = 0; start < cells_.size(); ++start) {
    if (!is_frontier[start] || seen[start]) continue;
    std::vector<size_t> stack{start};
    seen[start] = 1;
    double sx = 0, sz = 0;
    int count = 0;
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      const int i = int(k % n_), j = int(k / n_);
      const Vec2 c = center_of(i, j);
      sx += c.x, sz += c.z, ++count;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!inside(i + di, j + dj)) continue;
          const size_t q = size_t(j + dj) * n_ + (i + di);
          if (is_frontier[q] && !seen[q]) seen[q] = 1, stack.push_back(q);
        }
    }
    if (count >= min_cells) out.push_back({{sx / count, sz / count}, count});
  }
  return out;
}

std::vector<Vec2> ExplorationMap::plan(Vec2 from, Vec2 to) const {
  auto [si, sj] = cell_of(from);
  auto [gi, gj] = cell_of(to);
  if (!inside(si, sj) || !inside(gi, gj)) return {};
  constexpr double kUnknownCost = 3.0;  // prefer seen floor, but allow guessing through unknown
  const size_t total = cells_.size();
  std::vector<double> g(total, std::numeric_limits<double>::infinity());
  std::vector<int> parent(total, -1);
  using Node = std::pair<double, size_t>;
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  const size_t start = size_t(sj) * n_ + si, goal = size_t(gj) * n_ + gi;
  auto h = [gi = gi, gj = gj](int i, int j) { return std::hypot(i - gi, j - gj); };
  g[start] = 0;
  open.push({h(si, sj), start});
  while (!open.empty()) {
    auto [f, k] = open.top();
    open.pop();
    if (k == goal) break;
    const int i = int(k % n_), j = int(k / n_);
    if (f - h(i, j) > g[k] + 1e-9) continue;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || !inside(i + di, j + dj)) continue;
        const size_t q = size_t(j + dj) * n_ + (i + di);
        if (q != goal && cells_[q] == Obstacle) continue;
        // Close to an obstacle is costly rather than forbidden: an agent that stands next
        // to a wall must still be able to leave it.
        const double step = (di && dj) ? 1.41421356 : 1.0;
        const double cost = step * (cells_[q] == Unknown ? kUnknownCost : 1.0) *
                            (blocked_inflated(i + di, j + dj) ? 10.0 : 1.0);
        if (g[k] + cost < g[q]) {
          g[q] = g[k] + cost;
          parent[q] = int(k);
          open.push({g[q] + h(i + di, j + dj), q});
        }
      }
  }
  if (!std::isfinite(g[goal])) return {};
  std::vector<Vec2> path;
  for (int k = int(goal); k != -1; k = parent[size_t(k)]) path.push_back(center_of(k % n_, k / n_));
  std::reverse(path.begin(), path.end());
  return path;
}

double ExplorationMap::seen_fraction(Vec2 p, double radius_m) const {
  auto [i, j] = cell_of(p);
  const int r = int(std::ceil(radius_m / spec_.cell_m));
  int seen = 0, all = 0;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di) {
      if (!inside(i + di, j + dj) || di * di + dj * dj > r * r) continue;
      ++all;
      seen += cells_[size_t(j + dj) * n_ + (i + di)] != Unknown;
    }
  return all ? double(seen) / all : 0.0;
}

size_t ExplorationMap::free_cells() const {
  return size_t(std::count(cells_.begin(), cells_.end(), uint8_t(Free)));
}

}  // namespace cogddn::core
