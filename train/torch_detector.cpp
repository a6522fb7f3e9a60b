#include "train/torch_detector.h"

#include <cmath>
#include <string>

namespace cogddn::train {

namespace {

void copy_into(torch::Tensor& dst, const std::vector<float>& src) {
  torch::NoGradGuard no_grad;
  dst.copy_(torch::from_blob(const_cast<float*>(src.data()), dst.sizes(), torch::kFloat32));
}

}  // namespace

std::vector<float> tensor_values(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kFloat32).contiguous();
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

TorchDetectorImpl::TorchDetectorImpl(core::DetectorNetSpec net) : net_(std::move(net)) {
  const std::vector<int> channels = core::layer_channels(net_);
  for (size_t i = 0; i < net_.layers.size(); ++i) {
    const core::NetLayer& l = net_.layers[i];
    convs_.emplace_back(nullptr);
    norms_.emplace_back(nullptr);
    if (l.kind != core::NetLayer::Kind::Conv) continue;
    const int in = i == 0 ? 3 : channels[i - 1];
    convs_[i] = register_module("conv" + std::to_string(i),
                                torch::nn::Conv2d(torch::nn::Conv2dOptions(in, l.filters, l.size)
                                                      .stride(l.stride)
                                                      .padding(l.pad)
                                                      .bias(!l.batch_norm)));
    if (l.batch_norm)
      norms_[i] =
          register_module("norm" + std::to_string(i),
                          torch::nn::BatchNorm2d(
                              torch::nn::BatchNorm2dOptions(l.filters).eps(core::kBatchNormEps)));
  }
  // The heatmap starts at a prior of 0.1 per cell (CenterNet's), so early training is not
  // swamped by the loss of empty cells.
  torch::NoGradGuard no_grad;
  convs_[size_t(net_.heatmap_layer)]->bias.fill_(-std::log((1 - 0.1) / 0.1));
}

HeadTensors TorchDetectorImpl::forward(const torch::Tensor& x) {
  std::vector<torch::Tensor> out;
  out.reserve(net_.layers.size());
  torch::Tensor previous = x;
  for (size_t i = 0; i < net_.layers.size(); ++i) {
    const core::NetLayer& l = net_.layers[i];
    torch::Tensor y;
    switch (l.kind) {
      case core::NetLayer::Kind::Conv:
        y = convs_[i]->forward(previous);
        if (l.batch_norm) y = torch::leaky_relu(norms_[i]->forward(y), core::kLeakySlope);
        break;
      case core::NetLayer::Kind::Upsample:
        y = torch::upsample_nearest2d(
            previous, std::vector<int64_t>{previous.size(2) * 2, previous.size(3) * 2});
        break;
      case core::NetLayer::Kind::Route: {
        std::vector<torch::Tensor> parts;
        for (int from : l.from) parts.push_back(out[size_t(from)]);
        y = parts.size() == 1 ? parts.front() : torch::cat(parts, 1);
        break;
      }
    }
    out.push_back(y);
    previous = y;
  }
  return {out[size_t(net_.heatmap_layer)], out[size_t(net_.regression_layer)],
          out[size_t(net_.free_layer)].flatten(1)};
}

std::vector<core::ConvParams> TorchDetectorImpl::export_convs() {
  std::vector<core::ConvParams> out;
  for (size_t i = 0; i < net_.layers.size(); ++i) {
    if (net_.layers[i].kind != core::NetLayer::Kind::Conv) continue;
    core::ConvParams p;
    p.weights = tensor_values(convs_[i]->weight);
    if (net_.layers[i].batch_norm) {
      p.biases = tensor_values(norms_[i]->bias);
      p.scales = tensor_values(norms_[i]->weight);
      p.mean = tensor_values(norms_[i]->running_mean);
      p.variance = tensor_values(norms_[i]->running_var);
    } else {
      p.biases = tensor_values(convs_[i]->bias);
    }
    out.push_back(std::move(p));
  }
  return out;
}

void TorchDetectorImpl::import_convs(const std::vector<core::ConvParams>& convs) {
  size_t k = 0;
  for (size_t i = 0; i < net_.layers.size(); ++i) {
    if (net_.layers[i].kind != core::NetLayer::Kind::Conv) continue;
    const core::ConvParams& p = convs.at(k++);
    copy_into(convs_[i]->weight, p.weights);
    if (net_.layers[i].batch_norm) {
      copy_into(norms_[i]->bias, p.biases);
      copy_into(norms_[i]->weight, p.scales);
      copy_into(norms_[i]->running_mean, p.mean);
      copy_into(norms_[i]->running_var, p.variance);
    } else {
      copy_into(convs_[i]->bias, p.biases);
    }
  }
}

}  // namespace cogddn::train
