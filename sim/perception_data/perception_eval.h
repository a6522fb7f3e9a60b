// `cogddn perception eval`: how well a perception mode detects, measured against the labels
// of frames it did not train on (unseen houses by default). Per mode: AP at 2D IoU 0.5 per
// category and their mean (objects of `min_pixels` or more count; smaller ones are ignored:
// neither a miss nor, when matched, a false positive), recall by visible pixels and by
// distance, false positives per frame, the 3D centre error of the true positives by
// distance, and the free-space error by distance (0 for the built-in modes, which read exact
// depth as the labels do). Modes without scores (oracle, noisy) rank their detections by
// visible pixels; the learned detector ranks by its scores (AP counts every detection down
// to a score of 0.05; recall, false positives and 3D errors are those at the model card's
// operating threshold, what the agent acts on) and predicts the free floor from RGB (its
// free-space error is measured).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/perception/learned_detector.h"
#include "core/perception/perception_spec.h"
#include "sim/perception_data/dataset.h"

namespace cogddn::sim {

// A mode under evaluation: a built-in one (oracle, noisy) by its spec, or the learned
// detector by its model (then `spec` is unused).
struct EvalMode {
  std::string name;
  core::PerceptionSpec spec;
  std::shared_ptr<const core::DetectorModel> detector;
};

struct PerceptionEvalSpec {
  DatasetSpec frames;  // the houses and walks; out_dir unused
  std::string scenes;  // how the houses were named, for the report ("": frames' range)
  std::vector<EvalMode> modes;
  int min_pixels = 50;
};

// {"frames", "houses", "min_pixels", "mean_ap50" (the first mode's), "modes": {name: {
//  "mean_ap50", "ap50": {category: ap}, "recall_by_pixels": [{"from", "to", "objects",
//  "recall"}], "recall_by_distance_m": [...], "false_positives_per_frame",
//  "center_error_by_distance_m": [{"from", "to", "matches", "median_m", "median_relative"}],
//  "free_space_error_by_distance_m": [{"from", "to", "bins", "median_m"}]}}}
core::Result<core::Json> evaluate_perception(const PerceptionEvalSpec& spec);

// The figures as Markdown tables (perception_eval.md).
std::string perception_eval_markdown(const core::Json& figures);

}  // namespace cogddn::sim
