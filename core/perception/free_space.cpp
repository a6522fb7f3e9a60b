#include "core/perception/free_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/perception/camera_frame.h"
#include "core/perception/point_cloud.h"

namespace cogddn::core {

FreeSpaceProfile free_space_profile(const Frame& frame, int horizon_deg, double camera_height_m,
                                    int bins, double max_m, double agent_radius_m) {
  // Depth alone: an agent that may not read the renderer's ids (learned rgbd) has none.
  if (frame.width < 0 || frame.height < 0 || frame.depth_m.size() != frame.pixel_count())
    throw std::invalid_argument("free_space_profile: the depth buffer does not match " +
                                std::to_string(frame.width) + "x" + std::to_string(frame.height));
  if (bins < 1) throw std::invalid_argument("free_space_profile: bins must be >= 1");
  if (!(max_m > 0)) throw std::invalid_argument("free_space_profile: max_m must be > 0");

  const LevelRays rays(frame, horizon_deg);
  const double half_deg = rays.half_hfov_deg();
  const double bin_deg = 2.0 * half_deg / bins;
  FreeSpaceProfile profile;
  profile.free_m.assign(size_t(bins), float(max_m));
  profile.bearing_deg.resize(size_t(bins));
  // bins are told apart by x/z against the tangents of their edges: no atan per pixel
  std::vector<double> edge_tan(size_t(bins - 1));
  for (int b = 0; b < bins; ++b)
    profile.bearing_deg[size_t(b)] = float(-half_deg + (b + 0.5) * bin_deg);
  for (int b = 1; b < bins; ++b)
    edge_tan[size_t(b - 1)] = std::tan(deg_to_rad(-half_deg + b * bin_deg));

  std::vector<double> nearest_sq(size_t(bins), max_m * max_m);
  double ahead_m = max_m;
  for (int v = 0; v < frame.height; ++v) {
    const double ky = rays.y_factor(v), kz = rays.z_factor(v);
    const float* depth_row = frame.depth_m.data() + size_t(v) * size_t(frame.width);
    for (int u = 0; u < frame.width; ++u) {
      const double depth = depth_row[u];
      if (!(depth > 0) || std::isinf(depth)) continue;
      const double height_m = camera_height_m + ky * depth;
      if (height_m < kObstacleMinHeight_m || height_m > kObstacleMaxHeight_m) continue;
      const double z = kz * depth;
      if (z <= 0) continue;
      const double x = rays.x_factor(u) * depth;
      const double dist_sq = x * x + z * z;
      const size_t bin =
          size_t(std::upper_bound(edge_tan.begin(), edge_tan.end(), x / z) - edge_tan.begin());
      nearest_sq[bin] = std::min(nearest_sq[bin], dist_sq);
      if (std::abs(x) <= agent_radius_m) ahead_m = std::min(ahead_m, z);
    }
  }
  for (size_t b = 0; b < nearest_sq.size(); ++b)
    profile.free_m[b] = float(std::sqrt(nearest_sq[b]));
  profile.ahead_clear_m = float(ahead_m);
  return profile;
}

}  // namespace cogddn::core
