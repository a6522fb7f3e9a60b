// The `noisy` perception mode's error model, applied to exact (oracle) detections: misses by
// visible size (always under min_pixels), correlated over an episode's consecutive steps, and
// with a further probability of far ones; Gaussian noise on the 2D box edges and on the 3D
// centre in proportion to the distance; now and then a wrong category of similar size; and a
// Poisson number of invented objects per frame. Its defaults are fitted to the learned
// detector (perception_spec.h).
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/catalog/category_table.h"
#include "core/env/frame.h"
#include "core/perception/detection.h"
#include "core/perception/perception_spec.h"

namespace cogddn::core {

class NoiseModel {
 public:
  // The spec must pass validate(); the table is read once, here.
  NoiseModel(const PerceptionSpec& spec, const CategoryTable& table);

  // Exact detections of `frame` with the error model applied, in the same order minus the
  // missed ones, then the invented ones. Deterministic for (spec.seed, frame_key, and for the
  // misses sequence_key and step); each instance draws from its own stream, so what happens to
  // one object does not depend on what else is in view. Misses of one instance agree over
  // consecutive steps of one sequence (spec.miss_persistence).
  std::vector<Detection> apply(std::vector<Detection> exact, const Frame& frame, int horizon_deg,
                               uint64_t frame_key, uint64_t sequence_key, int step) const;

  // Categories that a detection of `category` can be confused with: the spec's
  // confusion_neighbours nearest by typical size, never itself nor a structure category
  // (doors, windows). For a name the table does not know, the box size stands in.
  std::vector<std::string> confusable_with(std::string_view category, Vec3 box_size_m) const;

 private:
  struct SizedCategory {
    std::string name;
    Vec3 shape;  // orientation-free size signature, see size_signature()
    Vec3 typical_size_m;
  };
  std::vector<std::string> nearest_by_size(Vec3 shape, std::string_view exclude) const;
  // Whether an instance of `pixels` is missed at `step` of a sequence.
  bool missed(long pixels, uint64_t sequence_seed, uint32_t instance, int step) const;
  std::vector<Detection> invented(const Frame& frame, int horizon_deg, uint64_t frame_seed) const;

  PerceptionSpec spec_;
  std::vector<SizedCategory> candidates_;  // every non-structure category
  std::map<std::string, std::vector<std::string>, std::less<>> neighbours_;
};

}  // namespace cogddn::core
