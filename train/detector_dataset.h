// One split of a `cogddn perception dataset` folder in memory, for training: the frames'
// RGB as one uint8 tensor and their labels as detector targets (core/perception/
// detector_heads.h), with batches drawn shuffled and optionally mirrored.
#pragma once

#include <torch/torch.h>

#include <random>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/perception/detection.h"
#include "core/perception/detector_heads.h"

namespace cogddn::train {

struct FrameRecord {
  std::string image;  // relative to the dataset folder
  double horizon_deg = 0;
  std::vector<core::ObjectTarget> objects;
  std::vector<core::Detection> truth;  // the same objects as the evaluation reads them
  std::vector<float> free_floor_m;
};

struct DetectorDataset {
  std::string dir;
  int image_px = 0;
  double fov_deg = 90;
  std::vector<std::string> categories;  // the table the labels index (category_index)
  std::vector<FrameRecord> frames;
  torch::Tensor images;  // [N, H, W, 3] uint8
};

// Loads the split's frames ("train", "val", "test"); at most `max_frames` (0 = all), taken
// evenly over the split so every house contributes. Errors name the file and line.
core::Result<DetectorDataset> load_detector_dataset(const std::string& dir,
                                                    const std::string& split, int max_frames = 0);

// A batch: images [B, 3, H, W] float in [0, 1], targets stacked (heatmap [B, C, G, G],
// regression [B, 12, G, G], mask [B, 1, G, G], free [B, 9]).
struct Batch {
  torch::Tensor images, heatmap, regression, mask, free;
  int objects = 0;
};

// Frames `indices` of the dataset; `mirror[i]` flips frame i left-right (boxes, 3D centres,
// yaws and free-floor bins with it).
Batch make_batch(const DetectorDataset& data, const core::DetectorNetSpec& net,
                 const std::vector<size_t>& indices, const std::vector<bool>& mirror);

}  // namespace cogddn::train
