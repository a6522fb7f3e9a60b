#include "core/perception/noise_model.h"

#include <algorithm>
#include <cmath>

#include "core/common/rng.h"
#include "core/perception/camera_frame.h"

namespace cogddn::core {

namespace {

// Log of (height, longer horizontal side, shorter horizontal side): comparable between an
// asset's table size and a box whose x and z may be swapped, and scale-relative (a mug and
// a cup differ by as much as a bed and a sofa when their ratios match).
Vec3 size_signature(Vec3 size_m) {
  const auto log_of = [](double v) { return std::log(std::max(v, 0.01)); };
  return {log_of(size_m.y), log_of(std::max(size_m.x, size_m.z)),
          log_of(std::min(size_m.x, size_m.z))};
}

// An instance's miss draws are one Gaussian per step; the value that decides a step is their
// moving average with weights persistence^k over the last kMissMemory steps, normalised, so
// consecutive steps correlate by about `persistence` and every step is standard normal.
constexpr int kMissMemory = 24;

double standard_normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

// Invented objects lie this near and far along the optical axis (log-uniform).
constexpr double kInventedNearM = 0.5, kInventedFarM = 6.0;

}  // namespace

NoiseModel::NoiseModel(const PerceptionSpec& spec, const CategoryTable& table) : spec_(spec) {
  for (const Category& c : table.all())
    if (c.placement != Placement::Structure)
      candidates_.push_back({c.name, size_signature(c.typical_size_m), c.typical_size_m});
  for (const Category& c : table.all())
    neighbours_[c.name] = nearest_by_size(size_signature(c.typical_size_m), c.name);
}

std::vector<std::string> NoiseModel::nearest_by_size(Vec3 shape, std::string_view exclude) const {
  std::vector<std::pair<double, const std::string*>> ranked;
  for (const SizedCategory& c : candidates_) {
    if (c.name == exclude) continue;
    const Vec3 d = c.shape - shape;
    ranked.emplace_back(d.x * d.x + d.y * d.y + d.z * d.z, &c.name);
  }
  const size_t keep = std::min(ranked.size(), size_t(spec_.confusion_neighbours));
  // ties broken by name so the neighbour lists never depend on the table's order
  std::partial_sort(ranked.begin(), ranked.begin() + std::ptrdiff_t(keep), ranked.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first < b.first : *a.second < *b.second;
                    });
  std::vector<std::string> names;
  for (size_t i = 0; i < keep; ++i) names.push_back(*ranked[i].second);
  return names;
}

std::vector<std::string> NoiseModel::confusable_with(std::string_view category,
                                                     Vec3 box_size_m) const {
  if (auto it = neighbours_.find(category); it != neighbours_.end()) return it->second;
  return nearest_by_size(size_signature(box_size_m), category);
}

bool NoiseModel::missed(long pixels, uint64_t sequence_seed, uint32_t instance, int step) const {
  const double p = pixels < 200    ? spec_.miss_probability_small
                   : pixels < 1000 ? spec_.miss_probability_medium
                                   : spec_.miss_probability_large;
  if (p <= 0) return false;
  if (p >= 1) return true;
  const uint64_t instance_seed = derive_seed(sequence_seed, instance);
  const double a = spec_.miss_persistence;
  double z = 0, weights = 0, w = 1;
  for (int k = 0; k < (a > 0 ? kMissMemory : 1); ++k, w *= a) {
    Rng rng(derive_seed(instance_seed, uint64_t(int64_t(step) - k)));
    z += w * rng.normal();
    weights += w * w;
  }
  return standard_normal_cdf(z / std::sqrt(weights)) < p;
}

std::vector<Detection> NoiseModel::invented(const Frame& frame, int horizon_deg,
                                            uint64_t frame_seed) const {
  std::vector<Detection> out;
  if (spec_.false_positives_per_frame <= 0 || candidates_.empty() || frame.width <= 0) return out;
  Rng rng(derive_seed(frame_seed, hash_string("invented objects")));
  // A Poisson count by multiplying uniforms (Knuth): the rates here are a few per frame.
  int count = 0;
  for (double product = rng.uniform(), limit = std::exp(-spec_.false_positives_per_frame);
       product > limit && count < 100; product *= rng.uniform())
    ++count;
  const LevelRays rays(frame, horizon_deg);
  const double focal_px = 0.5 * frame.height / std::tan(deg_to_rad(frame.fov_deg) / 2);
  for (int i = 0; i < count; ++i) {
    const SizedCategory& c = candidates_[size_t(rng.below(candidates_.size()))];
    const int u = int(rng.below(uint64_t(frame.width)));
    const int v = int(rng.below(uint64_t(frame.height)));
    const double z = kInventedNearM * std::pow(kInventedFarM / kInventedNearM, rng.uniform());
    const double w_px = std::max(c.typical_size_m.x, c.typical_size_m.z) * focal_px / z;
    const double h_px = c.typical_size_m.y * focal_px / z;
    Detection d;
    d.category = c.name;
    d.box = {std::max(0, int(u - w_px / 2)), std::max(0, int(v - h_px / 2)),
             std::min(frame.width, int(u + w_px / 2) + 1),
             std::min(frame.height, int(v + h_px / 2) + 1)};
    d.pixels = long(d.box.x1 - d.box.x0) * (d.box.y1 - d.box.y0);
    d.box3d = {rays.point(u, v, z), c.typical_size_m, 0};
    d.distance_m = horizontal_distance_m(d.box3d.center);
    d.bearing_deg = bearing_deg_of(d.box3d.center);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<Detection> NoiseModel::apply(std::vector<Detection> exact, const Frame& frame,
                                         int horizon_deg, uint64_t frame_key, uint64_t sequence_key,
                                         int step) const {
  const uint64_t frame_seed = derive_seed(spec_.seed, frame_key);
  const uint64_t sequence_seed = derive_seed(spec_.seed, sequence_key);
  std::vector<Detection> kept;
  kept.reserve(exact.size());
  for (Detection& d : exact) {
    Rng rng(derive_seed(frame_seed, d.instance_id));
    // every draw is made whatever the outcome, so each decision has its own fixed numbers
    const double far_draw = rng.uniform();
    const Vec3 unit_noise{rng.normal(), rng.normal(), rng.normal()};
    const double confusion_draw = rng.uniform();
    const uint64_t pick_draw = rng.next_u64();
    const double edge_noise[4] = {rng.normal(), rng.normal(), rng.normal(), rng.normal()};

    if (d.pixels < spec_.min_pixels) continue;
    if (d.distance_m > spec_.far_m && far_draw < spec_.far_miss_probability) continue;
    if (missed(d.pixels, sequence_seed, d.instance_id, step)) continue;

    d.box3d.center = d.box3d.center + unit_noise * (spec_.center_noise_fraction * d.distance_m);
    d.distance_m = horizontal_distance_m(d.box3d.center);
    d.bearing_deg = bearing_deg_of(d.box3d.center);

    if (spec_.box_noise_fraction > 0) {
      const double w = d.box.x1 - d.box.x0, h = d.box.y1 - d.box.y0;
      const double s = spec_.box_noise_fraction;
      const auto edge = [](double v, int hi) { return std::clamp(int(std::lround(v)), 0, hi); };
      PixelBox b{edge(d.box.x0 + s * w * edge_noise[0], frame.width - 1),
                 edge(d.box.y0 + s * h * edge_noise[1], frame.height - 1), 0, 0};
      b.x1 = std::max(b.x0 + 1, edge(d.box.x1 + s * w * edge_noise[2], frame.width));
      b.y1 = std::max(b.y0 + 1, edge(d.box.y1 + s * h * edge_noise[3], frame.height));
      d.box = b;
    }

    if (confusion_draw < spec_.confusion_probability) {
      const std::vector<std::string> options = confusable_with(d.category, d.box3d.size);
      if (!options.empty()) {
        d.category = options[size_t(pick_draw % options.size())];
        d.category_confused = true;
      }
    }
    kept.push_back(std::move(d));
  }
  for (Detection& d : invented(frame, horizon_deg, frame_seed)) kept.push_back(std::move(d));
  return kept;
}

}  // namespace cogddn::core
