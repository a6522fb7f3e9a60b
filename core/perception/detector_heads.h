// What the learned detector's heads mean: the training targets a labelled frame gives
// (encode_targets) and the detections and free-floor distances raw head outputs give
// (decode_heads). Both directions live here so that training and run time cannot disagree.
//
// Heads on the stride-8 grid (detector_net.h): per category a centre heatmap (a Gaussian
// around each object's 2D box centre, CenterNet's); at the centre cell the regression
// channels (RegressionChannel); per bearing bin the free floor as a fraction of kFreeMaxM.
// 3D comes from the depth of the 3D centre and its image projection, back-projected with the
// camera's known horizon (proprioception, not depth) into the level camera frame.
#pragma once

#include <string>
#include <vector>

#include "core/common/geometry.h"
#include "core/perception/detection.h"
#include "core/perception/detector_net.h"

namespace cogddn::core {

// One labelled object as the heads learn it; image coordinates in net-input pixels.
struct ObjectTarget {
  int category = 0;  // heatmap channel (the category table's index)
  PixelBox box;
  long pixels = 0;
  Box3 box3d;  // level camera frame
};

// Dense targets of one frame: heatmap classes x grid x grid, regression channels x grid x
// grid (valid where mask is 1), kFreeBins free-floor fractions.
struct HeadTargets {
  std::vector<float> heatmap, regression, free;
  std::vector<float> mask;  // grid x grid
  int objects = 0;          // centre cells written
};

// The camera the net sees through: square input, vertical field of view, pitch.
struct NetCamera {
  int input_px = 192;
  double fov_deg = 90;
  double horizon_deg = 0;
  double focal_px() const;
};

// Objects with fewer visible pixels than this get no target (too few to learn from).
inline constexpr long kMinTrainPixels = 16;

HeadTargets encode_targets(const DetectorNetSpec& net, const NetCamera& camera,
                           const std::vector<ObjectTarget>& objects,
                           const std::vector<float>& free_floor_m);

// Raw head outputs of one frame (logits; planar, channel-major), as both libtorch and OpenCV
// produce them.
struct HeadOutputs {
  const float* heatmap = nullptr;     // classes x grid x grid
  const float* regression = nullptr;  // kRegressionChannels x grid x grid
  const float* free = nullptr;        // kFreeBins
};

struct DecodeOptions {
  double score_threshold = 0.3;
  int max_detections = 100;
  // Peaks of different categories whose boxes overlap more than this: the weaker goes.
  double cross_category_iou = 0.7;
  // The frame the detections are reported in (boxes scale from the net's input to it).
  int frame_width = 192, frame_height = 192;
};

struct DecodedFrame {
  std::vector<Detection> detections;  // by score, best first; instance_id 0
  std::vector<float> free_m;          // kFreeBins, left to right, metres
};

// `categories[c]` names heatmap channel c.
DecodedFrame decode_heads(const DetectorNetSpec& net, const NetCamera& camera,
                          const HeadOutputs& heads, const std::vector<std::string>& categories,
                          const DecodeOptions& options);

}  // namespace cogddn::core
