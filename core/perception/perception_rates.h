// noisy perception's rates as JSON ({"min_pixels": 50, "miss_probability_small": 0.8, ...}):
// what a run's config records under "perception_rates" and what `--perception-config FILE`
// reads, for sensitivity studies.
#pragma once

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/perception/perception_spec.h"

namespace cogddn::core {

// Every rate of the spec.
Json perception_rates_to_json(const PerceptionSpec& spec);

// `base` with the rates `j` names set; the others keep base's values. An unknown key, a value
// of the wrong type or out of range fails naming it ("perception_rates.miss_persistence").
Result<PerceptionSpec> perception_rates_from_json(const JsonView& j, PerceptionSpec base);

// The same, from a JSON file holding such an object; errors name the file.
Result<PerceptionSpec> read_perception_config(const std::string& path, PerceptionSpec base);

}  // namespace cogddn::core
