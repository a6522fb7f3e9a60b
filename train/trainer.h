// `cogddn perception train`: trains the learned detector on a `perception dataset` folder,
// validates each epoch on its val split, checkpoints after each epoch (--resume continues
// from the last one) and finally writes what the run time loads: model.cfg and
// model.weights (Darknet, read by OpenCV's dnn module) and model_card.json (the command, the
// seed, the fingerprints of the data and the measured quality).
#pragma once

#include <cstdint>
#include <string>

#include "core/common/json_view.h"
#include "core/common/result.h"

namespace cogddn::train {

struct TrainSpec {
  std::string dataset_dir;
  std::string out_dir;
  int epochs = 12;
  int batch = 32;
  double learning_rate = 2e-3;
  int width = 12;        // the net's channel multiplier (detector_net.h)
  int max_frames = 0;    // train frames used (0 = all)
  int val_frames = 600;  // val frames scored each epoch (0 = all)
  int threads = 2;
  uint64_t seed = 0;
  bool resume = false;
  bool mirror = true;   // flip half the frames left-right
  std::string command;  // as typed, for the model card
};

// Runs the training; prints one line per epoch. Errors name the file or the option.
core::Result<core::Json> train_detector(const TrainSpec& spec);

}  // namespace cogddn::train
