// The reasoner's inputs as prompt text: detections with their 3D positions, the free floor
// from depth, the short-term memory, the long-term map, the target, retrieved experiences as
// worked examples, the action space and the hindrance. Objects are numbered from 1, the
// numbers the model answers with. Numbers carry their sign and unit ("bearing -12 deg").
#pragma once

#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/agent/pose.h"
#include "core/catalog/category_table.h"
#include "core/kb/retrieval.h"
#include "core/loop/exploration_map.h"
#include "core/perception/detection.h"
#include "core/perception/free_space.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

// "Mug: distance 2.95 m, bearing +6 deg (right); centre x=+0.31 y=-0.72 z=+2.93 m; size
// 0.30 x 0.30 x 0.30 m; box [120, 88, 141, 110]" -- one detection, as the annotator and
// every list below write it.
std::string detection_text(const Detection& d);
// Numbered lines, one per detection ("1. Mug: ..."), with the image size the boxes refer to;
// "none" when nothing is detected.
std::string detections_text(const std::vector<Detection>& dets, int image_width, int image_height);
// The free-floor distance per bearing bin and the clear corridor straight ahead.
std::string free_space_text(const FreeSpaceProfile& fs);
// The target to approach: category, distance, bearing, height, in view or remembered.
std::string target_text(const TargetEstimate& t, const std::vector<Detection>& dets);
// The frontiers of the long-term map relative to the agent; "" without a map.
std::string map_text(const ExplorationMap* map, const Pose& pose);
// Retrieved experiences as worked examples, nearest first; "" when there are none.
std::string examples_text(const std::vector<KbMatch>& examples);
// One line per action: its name and what it does (the paper's Table 2).
std::string actions_text(const std::vector<Action>& allowed);
// "MoveAhead, RotateLeft" -- names only, for the repair request.
std::string action_names_text(const std::vector<Action>& allowed);
// "blocked move: MoveAhead blocked 2 times in the last 3 steps"
std::string hindrance_text(const Hindrance& h);
// The category names of the table, comma-separated.
std::string categories_text(const CategoryTable& table);

}  // namespace cogddn::core
