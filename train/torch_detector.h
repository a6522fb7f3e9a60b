// The detector of core/perception/detector_net.h as a libtorch module, for training. Its
// parameters export to (and import from) Darknet's weight layout, which OpenCV's dnn module
// runs at inference without libtorch.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "core/perception/detector_net.h"

namespace cogddn::train {

// Raw head outputs of a batch: heatmap logits [B, classes, G, G], regression [B, 12, G, G],
// free-floor logits [B, 9].
struct HeadTensors {
  torch::Tensor heatmap, regression, free;
};

// A tensor's values, detached, as float32 in row-major order.
std::vector<float> tensor_values(const torch::Tensor& t);

class TorchDetectorImpl : public torch::nn::Module {
 public:
  explicit TorchDetectorImpl(core::DetectorNetSpec net);

  // x: [B, 3, input_px, input_px] RGB in [0, 1].
  HeadTensors forward(const torch::Tensor& x);

  const core::DetectorNetSpec& net() const { return net_; }

  // Parameters in Darknet's order and layout, one entry per convolution.
  std::vector<core::ConvParams> export_convs();
  void import_convs(const std::vector<core::ConvParams>& convs);

 private:
  core::DetectorNetSpec net_;
  std::vector<torch::nn::Conv2d> convs_;       // per layer; empty for non-conv layers
  std::vector<torch::nn::BatchNorm2d> norms_;  // per layer; empty without batch norm
};
TORCH_MODULE(TorchDetector);

}  // namespace cogddn::train
