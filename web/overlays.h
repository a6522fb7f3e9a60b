// The pictures the API serves beyond the raw frames: the detections drawn over the RGB
// frame, and the top-down map with the trajectory up to a step.
#pragma once

#include <string>
#include <vector>

#include "core/common/image.h"
#include "core/env/frame.h"
#include "core/loop/step_record.h"
#include "core/perception/detection_metrics.h"
#include "sim/house/house.h"

namespace cogddn::web {

// The RGB frame at `scale` times its size with every detection's box, category and
// distance; matched objects (O_m) thick and amber, the box chosen with Done in green.
core::Image detections_overlay(const core::Frame& frame, const core::StepRecord& record,
                               int scale = 2);

// The RGB frame at `scale` times its size with the step's detections against the truth:
// true positives green with their IoU, false positives red, misses orange.
core::Image truth_overlay(const core::Frame& frame, const std::vector<core::TruthItem>& items,
                          int scale = 2);

}  // namespace cogddn::web
