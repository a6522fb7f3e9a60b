// The labels of one rendered frame, as the learned detector is trained on them (the paper
// made its labels the same way, from the simulator's depth and segmentation): per visible
// object, door and window its category, tight 2D box, visible pixels, and the 3D box fitted
// to its point cloud in the level camera frame; per bearing bin across the view, the free
// floor distance. Enclosed objects are never drawn, so they never have a label.
#pragma once

#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/env/frame.h"
#include "core/perception/detection.h"
#include "core/perception/detector_net.h"

namespace cogddn::sim {

// Free-floor bins per frame and their cap: what the detector's free-floor head predicts.
inline constexpr int kFreeFloorBins = core::kFreeBins;
inline constexpr double kFreeFloorMaxM = core::kFreeMaxM;

struct FrameLabels {
  std::vector<core::Detection> objects;  // in ascending instance id order
  std::vector<float> free_floor_m;       // kFreeFloorBins, left to right
  std::vector<float> free_bearing_deg;   // the bins' centres, + to the right
};

FrameLabels label_frame(const core::Observation& obs);

// {"category", "category_index", "box": [x0, y0, x1, y1], "pixels", "center_m": [x, y, z],
//  "size_m": [x, y, z], "yaw_deg", "distance_m", "bearing_deg"} per object.
core::Json frame_labels_to_json(const FrameLabels& labels);

}  // namespace cogddn::sim
