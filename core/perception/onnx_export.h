// The learned detector as an ONNX model (opset 11), written without any ONNX library: the
// same layer list as the Darknet files, batch norm folded into each convolution, so that other
// tools (onnxruntime, Netron) read the shipped weights and so that a user's own model has a
// worked example of the input and output contract docs/perception.md states:
//   input  "image"       [1, 3, S, S] float, RGB in [0, 1]
//   output "heatmap"     [1, classes, S/8, S/8] centre logits, one channel per card category
//   output "regression"  [1, 12, S/8, S/8] the RegressionChannel values at centre cells
//   output "free"        [1, 9, 1, 1] free-floor logits (sigmoid x 5 m) across the view
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/perception/detector_net.h"

namespace cogddn::core {

// The serialised ModelProto of `net` with `convs` (read_darknet_weights's order).
Result<std::string> detector_onnx(const DetectorNetSpec& net, const std::vector<ConvParams>& convs);

}  // namespace cogddn::core
