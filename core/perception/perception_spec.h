// How 3D robot perception behaves: `oracle` (exact boxes from depth and segmentation),
// `noisy` (oracle plus a seeded error model; its rates are configurable), or `learned` (the
// detector trained on this simulator's frames, learned_detector.h, reading RGB only in the
// `rgb` modality, RGB for boxes and depth for 3D and free space in `rgbd`).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/common/result.h"

namespace cogddn::core {

struct PerceptionSpec {
  enum class Mode { Oracle, Noisy, Learned } mode = Mode::Noisy;
  // learned: what 3D positions and free space come from (the network, or depth in the box)
  enum class Modality { Rgb, Rgbd } modality = Modality::Rgb;
  std::string detector_dir;  // learned: the model folder ("" = the shipped one)
  // noisy: an error model fitted to the learned detector's measured errors on unseen houses
  // (scripts/fit_noisy.py, results/noisy_fit.json; docs/perception.md shows the fit).
  int min_pixels = 50;  // instances with fewer pixels are missed
  // the chance of missing an instance by its visible pixels: [min_pixels, 200), [200, 1000),
  // 1000 or more (perception eval's recall bins)
  double miss_probability_small = 0.811;
  double miss_probability_medium = 0.506;
  double miss_probability_large = 0.234;
  // how much an instance's miss draws in one episode agree from one step to the next: the
  // lag-one correlation of the Gaussian behind them (0: every frame independent)
  double miss_persistence = 0.825;
  double far_m = 4.0;                        // centres farther than this (horizontally)...
  double far_miss_probability = 0.0;         // ...are missed with this further probability
  double center_noise_fraction = 0.107;      // centre noise std per axis, x distance
  double box_noise_fraction = 0.08;          // 2D box edge noise std, x the box's width or height
  double false_positives_per_frame = 1.161;  // the mean of a Poisson count of invented objects
  double confusion_probability = 0.03;       // chance of a wrong category of similar size
  int confusion_neighbours = 3;              // the wrong category is one of this many nearest
  uint64_t seed = 0;
};

// "oracle" / "noisy" / "learned".
std::string_view perception_mode_name(PerceptionSpec::Mode mode);
// Parses a mode name; the error lists the accepted names.
Result<PerceptionSpec::Mode> parse_perception_mode(std::string_view name);
// "rgb" / "rgbd".
std::string_view modality_name(PerceptionSpec::Modality modality);
Result<PerceptionSpec::Modality> parse_modality(std::string_view name);
// What the agent reads, as records and tables name it: "RGB" for learned rgb, "RGB-D" for
// learned rgbd, "RGB-D + exact ids" for oracle and noisy (they box instances from the
// renderer's segmentation and depth).
std::string perception_input_name(const PerceptionSpec& spec);

// Checks the rates a user may set (probabilities in [0, 1], non-negative sizes); the error
// names the field ("perception.far_miss_probability").
Status validate(const PerceptionSpec& spec);

}  // namespace cogddn::core
