#include "core/perception/perception_rates.h"

#include <cmath>
#include <string>

namespace cogddn::core {

namespace {

struct RealRate {
  const char* name;
  double PerceptionSpec::*field;
  double lo, hi;
};

struct WholeRate {
  const char* name;
  int PerceptionSpec::*field;
  double lo, hi;
};

// validate() holds the finer rules (miss_persistence below 1); these are the JSON bounds.
constexpr RealRate kReal[] = {
    {"miss_probability_small", &PerceptionSpec::miss_probability_small, 0, 1},
    {"miss_probability_medium", &PerceptionSpec::miss_probability_medium, 0, 1},
    {"miss_probability_large", &PerceptionSpec::miss_probability_large, 0, 1},
    {"miss_persistence", &PerceptionSpec::miss_persistence, 0, 1},
    {"far_m", &PerceptionSpec::far_m, 0, 100},
    {"far_miss_probability", &PerceptionSpec::far_miss_probability, 0, 1},
    {"center_noise_fraction", &PerceptionSpec::center_noise_fraction, 0, 1},
    {"box_noise_fraction", &PerceptionSpec::box_noise_fraction, 0, 1},
    {"false_positives_per_frame", &PerceptionSpec::false_positives_per_frame, 0, 50},
    {"confusion_probability", &PerceptionSpec::confusion_probability, 0, 1},
};
constexpr WholeRate kWhole[] = {
    {"min_pixels", &PerceptionSpec::min_pixels, 0, 1e6},
    {"confusion_neighbours", &PerceptionSpec::confusion_neighbours, 1, 100},
};

}  // namespace

Json perception_rates_to_json(const PerceptionSpec& spec) {
  Json j = Json::object();
  for (const WholeRate& r : kWhole) j[r.name] = spec.*r.field;
  for (const RealRate& r : kReal) j[r.name] = spec.*r.field;
  return j;
}

Result<PerceptionSpec> perception_rates_from_json(const JsonView& j, PerceptionSpec base) {
  try {
    if (!j.is_object()) j.fail("expected an object of noisy perception's rates");
    for (const auto& [key, value] : j.raw().items()) {
      bool known = false;
      for (const RealRate& r : kReal)
        if (key == r.name) {
          base.*r.field = j[r.name].number_in(r.lo, r.hi);
          known = true;
        }
      for (const WholeRate& r : kWhole)
        if (key == r.name) {
          const double v = j[r.name].number_in(r.lo, r.hi);
          if (v != std::floor(v)) j[r.name].fail("must be a whole number");
          base.*r.field = int(v);
          known = true;
        }
      if (!known) {
        std::string names;
        for (const WholeRate& r : kWhole) names += std::string(names.empty() ? "" : ", ") + r.name;
        for (const RealRate& r : kReal) names += std::string(", ") + r.name;
        JsonView(value, j.path() + "." + key).fail("unknown rate (known: " + names + ")");
      }
    }
  } catch (const JsonError& e) {
    return e.error();
  }
  if (Status s = validate(base); !s) return s.error().within(j.path());
  return base;
}

Result<PerceptionSpec> read_perception_config(const std::string& path, PerceptionSpec base) {
  auto j = read_json_file(path);
  if (!j) return j.error();
  return perception_rates_from_json(JsonView(j.value(), path), std::move(base));
}

}  // namespace cogddn::core
