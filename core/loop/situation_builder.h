// The Situation a decision is made in, as the knowledge base stores and compares it. The
// agent's fast path and the A* expert's entries must build it the same way, or retrieval
// compares unlike with unlike.
#pragma once

#include <optional>
#include <string>

#include "core/agent/pose.h"
#include "core/kb/situation.h"
#include "core/perception/free_space.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

// `perception` is what the features came from (perception_input_name).
Situation make_situation(KbProcess process, const FreeSpaceProfile& free_space, const Pose& pose,
                         const std::optional<TargetEstimate>& target, bool obstacle_flag,
                         std::string perception);

// The estimate of a detection as a target (the level-frame centre's bearing, distance, height).
TargetEstimate target_from_detection(const Detection& d, double camera_height_m);
// The categories of `dets` other than `target`, sorted, each once: what a Done had in view
// besides its target (context_prior.h).
std::vector<std::string> context_categories(const std::vector<Detection>& dets,
                                            const std::string& target);

}  // namespace cogddn::core
