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
  std::string detector_dir;             // learned: the model folder ("" = the shipped one)
  int min_pixels = 50;                  // noisy: instances with fewer pixels are missed
  double far_m = 4.0;                   // noisy: centres farther than this (horizontally)...
  double far_miss_probability = 0.2;    // ...are missed with this probability
  double center_noise_fraction = 0.05;  // noisy: centre noise std per axis, x distance
  double confusion_probability = 0.03;  // noisy: chance of a wrong category of similar size
  int confusion_neighbours = 3;         // the wrong category is one of this many nearest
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
