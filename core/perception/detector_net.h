// The learned detector's network, described once: the training tool builds its libtorch
// module from this layer list and the run time loads the same list, written as a Darknet cfg,
// through OpenCV's dnn module (libtorch has no ONNX exporter, and Darknet's format is a layer
// list plus a flat weight file). A CenterNet-style single-stage net: an encoder of strided
// 3x3 convolutions, a two-level upsampling neck back to stride 8, and three heads (class
// heatmaps, box/3D regression at stride 8, free-floor distances from the deepest level).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"

namespace cogddn::core {

struct NetLayer {
  enum class Kind { Conv, Upsample, Route } kind = Kind::Conv;
  // Conv: filters x size x size, stride, zero padding; batch norm then leaky ReLU (0.1), or
  // neither (a linear head with a bias).
  int filters = 0, size = 3, stride = 1, pad = 1;
  bool batch_norm = true;
  // Route: the concatenation (along channels) of these earlier layers' outputs, in order.
  std::vector<int> from;
};

struct DetectorNetSpec {
  int input_px = 192;  // square RGB input, values in [0, 1]
  int width = 12;      // channel multiplier of the encoder
  int classes = 0;     // heatmap channels: the category table's size
  std::vector<NetLayer> layers;
  // The layers whose outputs are the heads (heatmap, regression, free floor).
  int heatmap_layer = 0, regression_layer = 0, free_layer = 0;

  int stride() const { return 8; }
  int grid() const { return input_px / stride(); }
};

// The regression head's channels at an object's centre cell (stride-8 grid units: "cells").
enum RegressionChannel : int {
  kRegLogWidth = 0,  // log of the 2D box width in cells
  kRegLogHeight,     // log of the 2D box height in cells
  kRegOffsetX,       // 2D box centre minus the cell's corner, cells
  kRegOffsetY,
  kRegLogDepth,     // log of the 3D centre's depth along the optical axis, metres
  kRegProjectedDx,  // the 3D centre's image projection minus the 2D box centre, cells
  kRegProjectedDy,
  kRegLogSizeX,  // log of the 3D box size (canonical yaw), metres
  kRegLogSizeY,
  kRegLogSizeZ,
  kRegSin4Yaw,  // the canonical yaw in [-45, 45) as an angle of period 90 degrees
  kRegCos4Yaw,
  kRegressionChannels
};

inline constexpr int kFreeBins = 9;         // free-floor distances across the view
inline constexpr double kFreeMaxM = 5.0;    // their cap
inline constexpr double kLeakySlope = 0.1;  // Darknet's "leaky"

// The layer list for `classes` heatmap channels. `width` scales every layer's channels.
DetectorNetSpec make_detector_net(int classes, int width = 12, int input_px = 192);

// The channels each layer outputs (Route: the sum of its inputs).
std::vector<int> layer_channels(const DetectorNetSpec& net);
// The spatial size each layer outputs (square).
std::vector<int> layer_sizes(const DetectorNetSpec& net);

// The Darknet cfg text of the net ([net] then one section per layer).
std::string darknet_cfg(const DetectorNetSpec& net);

// One convolution's parameters in Darknet's order: with batch norm, biases = BN beta,
// scales = gamma, running mean and variance; without, biases are the conv's. weights are
// filters x in_channels x size x size.
struct ConvParams {
  std::vector<float> biases, scales, mean, variance, weights;
};

// Darknet's weight file: header (major 0, minor 2, revision 0, images seen) then every
// convolution in layer order.
Status write_darknet_weights(const std::string& path, const DetectorNetSpec& net,
                             const std::vector<ConvParams>& convs, uint64_t images_seen);
// Reads a weight file written for `net`; the error says which layer is short or what is left.
Result<std::vector<ConvParams>> read_darknet_weights(const std::string& path,
                                                     const DetectorNetSpec& net);

// The batch-norm epsilon OpenCV's Darknet importer uses; training uses the same.
inline constexpr double kBatchNormEps = 1e-6;

}  // namespace cogddn::core
