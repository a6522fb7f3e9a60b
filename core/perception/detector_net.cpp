#include "core/perception/detector_net.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/file_write.h"

namespace cogddn::core {

namespace {

NetLayer conv(int filters, int size, int stride, bool batch_norm = true) {
  NetLayer l;
  l.filters = filters;
  l.size = size;
  l.stride = stride;
  l.pad = size / 2;
  l.batch_norm = batch_norm;
  return l;
}

NetLayer upsample() {
  NetLayer l;
  l.kind = NetLayer::Kind::Upsample;
  return l;
}

NetLayer route(std::vector<int> from) {
  NetLayer l;
  l.kind = NetLayer::Kind::Route;
  l.from = std::move(from);
  return l;
}

}  // namespace

DetectorNetSpec make_detector_net(int classes, int width, int input_px) {
  DetectorNetSpec net;
  net.classes = classes;
  net.width = width;
  net.input_px = input_px;
  const int w = width;
  auto& L = net.layers;
  L.push_back(conv(w, 3, 2));                           // 0: stride 2
  L.push_back(conv(2 * w, 3, 2));                       // 1: stride 4
  L.push_back(conv(2 * w, 3, 1));                       // 2
  L.push_back(conv(4 * w, 3, 2));                       // 3: stride 8
  L.push_back(conv(4 * w, 3, 1));                       // 4: stride-8 features
  L.push_back(conv(8 * w, 3, 2));                       // 5: stride 16
  L.push_back(conv(8 * w, 3, 1));                       // 6: stride-16 features
  L.push_back(conv(8 * w, 3, 2));                       // 7: stride 32
  L.push_back(conv(8 * w, 3, 1));                       // 8: stride-32 features
  L.push_back(upsample());                              // 9
  L.push_back(route({9, 6}));                           // 10
  L.push_back(conv(4 * w, 1, 1));                       // 11
  L.push_back(upsample());                              // 12
  L.push_back(route({12, 4}));                          // 13
  L.push_back(conv(4 * w, 3, 1));                       // 14: the neck, stride 8
  L.push_back(conv(4 * w, 3, 1));                       // 15
  L.push_back(conv(classes, 1, 1, false));              // 16: heatmap logits
  L.push_back(route({14}));                             // 17
  L.push_back(conv(4 * w, 3, 1));                       // 18
  L.push_back(conv(kRegressionChannels, 1, 1, false));  // 19: regression
  L.push_back(route({8}));                              // 20
  // 21: free floor: a convolution as large as the stride-32 grid (a dense layer that keeps
  // where in the view each feature is).
  NetLayer free_head = conv(kFreeBins, input_px / 32, 1, false);
  free_head.pad = 0;
  L.push_back(free_head);
  net.heatmap_layer = 16;
  net.regression_layer = 19;
  net.free_layer = 21;
  return net;
}

std::vector<int> layer_channels(const DetectorNetSpec& net) {
  std::vector<int> out;
  int previous = 3;
  for (const NetLayer& l : net.layers) {
    int c = previous;
    if (l.kind == NetLayer::Kind::Conv) c = l.filters;
    if (l.kind == NetLayer::Kind::Route) {
      c = 0;
      for (int i : l.from) c += out[size_t(i)];
    }
    out.push_back(c);
    previous = c;
  }
  return out;
}

std::vector<int> layer_sizes(const DetectorNetSpec& net) {
  std::vector<int> out;
  int previous = net.input_px;
  for (const NetLayer& l : net.layers) {
    int s = previous;
    if (l.kind == NetLayer::Kind::Conv) s = (previous + 2 * l.pad - l.size) / l.stride + 1;
    if (l.kind == NetLayer::Kind::Upsample) s = previous * 2;
    if (l.kind == NetLayer::Kind::Route) s = out[size_t(l.from.front())];
    out.push_back(s);
    previous = s;
  }
  return out;
}

std::string darknet_cfg(const DetectorNetSpec& net) {
  std::ostringstream cfg;
  cfg << "[net]\nbatch=1\nwidth=" << net.input_px << "\nheight=" << net.input_px
      << "\nchannels=3\n";
  for (const NetLayer& l : net.layers) {
    switch (l.kind) {
      case NetLayer::Kind::Conv:
        cfg << "\n[convolutional]\n";
        if (l.batch_norm) cfg << "batch_normalize=1\n";
        // Darknet's pad=1 means size/2; padding= sets it exactly.
        cfg << "filters=" << l.filters << "\nsize=" << l.size << "\nstride=" << l.stride
            << "\npadding=" << l.pad << "\nactivation=" << (l.batch_norm ? "leaky" : "linear")
            << "\n";
        break;
      case NetLayer::Kind::Upsample:
        cfg << "\n[upsample]\nstride=2\n";
        break;
      case NetLayer::Kind::Route:
        cfg << "\n[route]\nlayers=";
        for (size_t i = 0; i < l.from.size(); ++i) cfg << (i ? "," : "") << l.from[i];
        cfg << "\n";
        break;
    }
  }
  return cfg.str();
}

namespace {

// The parameter counts of conv layer `index` given its input channels.
struct ConvShape {
  size_t outputs, weights;
};

std::vector<std::pair<int, ConvShape>> conv_shapes(const DetectorNetSpec& net) {
  const std::vector<int> channels = layer_channels(net);
  std::vector<std::pair<int, ConvShape>> out;
  for (size_t i = 0; i < net.layers.size(); ++i) {
    const NetLayer& l = net.layers[i];
    if (l.kind != NetLayer::Kind::Conv) continue;
    const int in = i == 0 ? 3 : channels[i - 1];
    out.push_back({int(i), {size_t(l.filters), size_t(l.filters) * in * l.size * l.size}});
  }
  return out;
}

}  // namespace

Status write_darknet_weights(const std::string& path, const DetectorNetSpec& net,
                             const std::vector<ConvParams>& convs, uint64_t images_seen) {
  const auto shapes = conv_shapes(net);
  if (shapes.size() != convs.size())
    return Error{path, "the net has " + std::to_string(shapes.size()) + " convolutions, " +
                           std::to_string(convs.size()) + " given"};
  std::string bytes;
  auto put = [&](const void* p, size_t n) { bytes.append(static_cast<const char*>(p), n); };
  const int32_t header[3] = {0, 2, 0};
  put(header, sizeof header);
  put(&images_seen, sizeof images_seen);
  for (size_t k = 0; k < shapes.size(); ++k) {
    const NetLayer& l = net.layers[size_t(shapes[k].first)];
    const ConvParams& p = convs[k];
    const ConvShape& s = shapes[k].second;
    const bool shapes_match =
        p.biases.size() == s.outputs && p.weights.size() == s.weights &&
        (!l.batch_norm || (p.scales.size() == s.outputs && p.mean.size() == s.outputs &&
                           p.variance.size() == s.outputs));
    if (!shapes_match)
      return Error{path, "layer " + std::to_string(shapes[k].first) +
                             ": parameter sizes do not match the net"};
    put(p.biases.data(), p.biases.size() * sizeof(float));
    if (l.batch_norm) {
      put(p.scales.data(), p.scales.size() * sizeof(float));
      put(p.mean.data(), p.mean.size() * sizeof(float));
      put(p.variance.data(), p.variance.size() * sizeof(float));
    }
    put(p.weights.data(), p.weights.size() * sizeof(float));
  }
  return write_file_atomic(path, bytes);
}

Result<std::vector<ConvParams>> read_darknet_weights(const std::string& path,
                                                     const DetectorNetSpec& net) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, "cannot open"};
  int32_t header[3];
  uint64_t seen = 0;
  if (!in.read(reinterpret_cast<char*>(header), sizeof header) ||
      !in.read(reinterpret_cast<char*>(&seen), sizeof seen))
    return Error{path, "too short for a Darknet weight header"};
  if (header[0] * 10 + header[1] < 2)
    return Error{path, "Darknet weight version " + std::to_string(header[0]) + "." +
                           std::to_string(header[1]) + " (0.2 or later expected)"};
  std::vector<ConvParams> out;
  for (const auto& [index, s] : conv_shapes(net)) {
    const NetLayer& l = net.layers[size_t(index)];
    ConvParams p;
    auto take = [&](std::vector<float>& v, size_t n) {
      v.resize(n);
      return bool(in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(float))));
    };
    bool ok = take(p.biases, s.outputs);
    if (ok && l.batch_norm)
      ok = take(p.scales, s.outputs) && take(p.mean, s.outputs) && take(p.variance, s.outputs);
    ok = ok && take(p.weights, s.weights);
    if (!ok) return Error{path, "ends inside layer " + std::to_string(index) + "'s parameters"};
    out.push_back(std::move(p));
  }
  if (in.peek() != std::char_traits<char>::eof())
    return Error{path, "holds more parameters than the net has (a different net?)"};
  return out;
}

}  // namespace cogddn::core
