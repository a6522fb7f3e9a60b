#include "core/perception/perception_spec.h"

#include <cmath>
#include <string>
#include <utility>

namespace cogddn::core {

std::string_view perception_mode_name(PerceptionSpec::Mode mode) {
  switch (mode) {
    case PerceptionSpec::Mode::Oracle:
      return "oracle";
    case PerceptionSpec::Mode::Noisy:
      return "noisy";
    case PerceptionSpec::Mode::Learned:
      return "learned";
  }
  return "noisy";
}

Result<PerceptionSpec::Mode> parse_perception_mode(std::string_view name) {
  if (name == "oracle") return PerceptionSpec::Mode::Oracle;
  if (name == "noisy") return PerceptionSpec::Mode::Noisy;
  if (name == "learned") return PerceptionSpec::Mode::Learned;
  return Error{"perception mode",
               "unknown mode '" + std::string(name) + "' (use oracle, noisy or learned)"};
}

std::string_view modality_name(PerceptionSpec::Modality modality) {
  return modality == PerceptionSpec::Modality::Rgb ? "rgb" : "rgbd";
}

Result<PerceptionSpec::Modality> parse_modality(std::string_view name) {
  if (name == "rgb") return PerceptionSpec::Modality::Rgb;
  if (name == "rgbd") return PerceptionSpec::Modality::Rgbd;
  return Error{"modality", "unknown modality '" + std::string(name) + "' (use rgb or rgbd)"};
}

std::string perception_input_name(const PerceptionSpec& spec) {
  if (spec.mode != PerceptionSpec::Mode::Learned) return "RGB-D + exact ids";
  return spec.modality == PerceptionSpec::Modality::Rgb ? "RGB" : "RGB-D";
}

namespace {

Status check_probability(double p, const char* field) {
  if (!(p >= 0.0 && p <= 1.0))
    return Error{std::string("perception.") + field,
                 "must be a probability in [0, 1], got " + std::to_string(p)};
  return Ok{};
}

}  // namespace

Status validate(const PerceptionSpec& spec) {
  if (spec.min_pixels < 0)
    return Error{"perception.min_pixels", "must be >= 0, got " + std::to_string(spec.min_pixels)};
  if (!(spec.far_m >= 0.0))
    return Error{"perception.far_m", "must be a distance >= 0, got " + std::to_string(spec.far_m)};
  if (!(spec.center_noise_fraction >= 0.0) || std::isinf(spec.center_noise_fraction))
    return Error{"perception.center_noise_fraction",
                 "must be >= 0, got " + std::to_string(spec.center_noise_fraction)};
  if (spec.confusion_neighbours < 1)
    return Error{"perception.confusion_neighbours",
                 "must be >= 1, got " + std::to_string(spec.confusion_neighbours)};
  for (auto [value, field] : {std::pair{spec.box_noise_fraction, "box_noise_fraction"},
                              {spec.false_positives_per_frame, "false_positives_per_frame"}})
    if (!(value >= 0.0) || std::isinf(value))
      return Error{std::string("perception.") + field,
                   "must be >= 0, got " + std::to_string(value)};
  if (!(spec.miss_persistence >= 0.0 && spec.miss_persistence < 1.0))
    return Error{"perception.miss_persistence",
                 "must be in [0, 1), got " + std::to_string(spec.miss_persistence)};
  for (auto [p, field] : {std::pair{spec.miss_probability_small, "miss_probability_small"},
                          {spec.miss_probability_medium, "miss_probability_medium"},
                          {spec.miss_probability_large, "miss_probability_large"},
                          {spec.far_miss_probability, "far_miss_probability"}})
    if (Status s = check_probability(p, field); !s) return s;
  return check_probability(spec.confusion_probability, "confusion_probability");
}

}  // namespace cogddn::core
