#include "core/perception/onnx_export.h"

#include <cmath>
#include <cstring>
#include <string_view>

namespace cogddn::core {

namespace {

// Protocol-buffer wire format, only what ONNX's messages need.
class Proto {
 public:
  void integer(int field, uint64_t v) {
    key(field, 0);
    varint(v);
  }
  void bytes(int field, std::string_view s) {
    key(field, 2);
    varint(s.size());
    out_.append(s);
  }
  void message(int field, const Proto& m) { bytes(field, m.out_); }
  void f32(int field, float f) {
    key(field, 5);
    char b[4];
    std::memcpy(b, &f, 4);  // little-endian, as the wire format is
    out_.append(b, 4);
  }
  const std::string& str() const { return out_; }

 private:
  void key(int field, int wire) { varint(uint64_t(field) << 3 | uint64_t(wire)); }
  void varint(uint64_t v) {
    while (v >= 0x80) {
      out_ += char((v & 0x7F) | 0x80);
      v >>= 7;
    }
    out_ += char(v);
  }
  std::string out_;
};

// Field numbers of onnx.proto.
enum : int {
  kModelIrVersion = 1,
  kModelProducer = 2,
  kModelGraph = 7,
  kModelOpset = 8,
  kOpsetVersion = 2,
  kGraphNode = 1,
  kGraphName = 2,
  kGraphInitializer = 5,
  kGraphInput = 11,
  kGraphOutput = 12,
  kNodeInput = 1,
  kNodeOutput = 2,
  kNodeName = 3,
  kNodeOp = 4,
  kNodeAttribute = 5,
  kAttrName = 1,
  kAttrFloat = 2,
  kAttrInt = 3,
  kAttrString = 4,
  kAttrInts = 8,
  kAttrType = 20,
  kTensorDims = 1,
  kTensorType = 2,
  kTensorName = 8,
  kTensorRaw = 9,
  kValueName = 1,
  kValueType = 2,
  kTypeTensor = 1,
  kTensorElemType = 1,
  kTensorShape = 2,
  kShapeDim = 1,
  kDimValue = 1,
};
enum : int { kAttrTypeFloat = 1, kAttrTypeInt = 2, kAttrTypeString = 3, kAttrTypeInts = 7 };
constexpr int kFloat = 1;  // TensorProto.DataType

Proto attribute_ints(const char* name, std::vector<int64_t> values) {
  Proto a;
  a.bytes(kAttrName, name);
  for (int64_t v : values) a.integer(kAttrInts, uint64_t(v));
  a.integer(kAttrType, kAttrTypeInts);
  return a;
}
Proto attribute_int(const char* name, int64_t v) {
  Proto a;
  a.bytes(kAttrName, name);
  a.integer(kAttrInt, uint64_t(v));
  a.integer(kAttrType, kAttrTypeInt);
  return a;
}
Proto attribute_float(const char* name, float v) {
  Proto a;
  a.bytes(kAttrName, name);
  a.f32(kAttrFloat, v);
  a.integer(kAttrType, kAttrTypeFloat);
  return a;
}
Proto attribute_string(const char* name, const char* v) {
  Proto a;
  a.bytes(kAttrName, name);
  a.bytes(kAttrString, v);
  a.integer(kAttrType, kAttrTypeString);
  return a;
}

Proto tensor(const std::string& name, const std::vector<int64_t>& dims,
             const std::vector<float>& values) {
  Proto t;
  for (int64_t d : dims) t.integer(kTensorDims, uint64_t(d));
  t.integer(kTensorType, kFloat);
  t.bytes(kTensorName, name);
  t.bytes(kTensorRaw, std::string_view(reinterpret_cast<const char*>(values.data()),
                                       values.size() * sizeof(float)));
  return t;
}

Proto value_info(const std::string& name, const std::vector<int64_t>& dims) {
  Proto shape;
  for (int64_t d : dims) {
    Proto dim;
    dim.integer(kDimValue, uint64_t(d));
    shape.message(kShapeDim, dim);
  }
  Proto tensor_type;
  tensor_type.integer(kTensorElemType, kFloat);
  tensor_type.message(kTensorShape, shape);
  Proto type;
  type.message(kTypeTensor, tensor_type);
  Proto v;
  v.bytes(kValueName, name);
  v.message(kValueType, type);
  return v;
}

Proto node(const char* op, const std::vector<std::string>& inputs, const std::string& output,
           const std::vector<Proto>& attributes = {}) {
  Proto n;
  for (const std::string& in : inputs) n.bytes(kNodeInput, in);
  n.bytes(kNodeOutput, output);
  n.bytes(kNodeName, output);
  n.bytes(kNodeOp, op);
  for (const Proto& a : attributes) n.message(kNodeAttribute, a);
  return n;
}

}  // namespace

Result<std::string> detector_onnx(const DetectorNetSpec& net,
                                  const std::vector<ConvParams>& convs) {
  const std::vector<int> channels = layer_channels(net);
  const std::vector<int> sizes = layer_sizes(net);
  Proto graph;
  graph.bytes(kGraphName, "cogddn-detector");
  std::vector<std::string> out(net.layers.size());  // each layer's tensor
  auto head_name = [&](size_t i) -> std::string {
    if (int(i) == net.heatmap_layer) return "heatmap";
    if (int(i) == net.regression_layer) return "regression";
    if (int(i) == net.free_layer) return "free";
    return "layer" + std::to_string(i);
  };
  // nearest-neighbour x2, as Darknet's upsample: every pixel copied into a 2x2 block
  graph.message(kGraphInitializer, tensor("upsample_roi", {0}, {}));
  graph.message(kGraphInitializer, tensor("upsample_scales", {4}, {1, 1, 2, 2}));
  size_t conv = 0;
  for (size_t i = 0; i < net.layers.size(); ++i) {
    const NetLayer& l = net.layers[i];
    const std::string input = i == 0 ? "image" : out[i - 1];
    const std::string name = head_name(i);
    switch (l.kind) {
      case NetLayer::Kind::Conv: {
        if (conv >= convs.size())
          return Error{"onnx export", "fewer convolution parameters than the net's layers"};
        const ConvParams& p = convs[conv++];
        const int in = i == 0 ? 3 : channels[i - 1];
        const size_t per_filter = size_t(in) * size_t(l.size) * size_t(l.size);
        if (p.weights.size() != size_t(l.filters) * per_filter ||
            p.biases.size() != size_t(l.filters))
          return Error{"onnx export",
                       "layer " + std::to_string(i) + ": parameter sizes do not match"};
        std::vector<float> w = p.weights, b = p.biases;
        if (l.batch_norm)  // y = gamma (conv - mean) / sqrt(var + eps) + beta, folded
          for (int f = 0; f < l.filters; ++f) {
            const float k =
                float(p.scales[size_t(f)] / std::sqrt(p.variance[size_t(f)] + kBatchNormEps));
            for (size_t j = 0; j < per_filter; ++j) w[size_t(f) * per_filter + j] *= k;
            b[size_t(f)] = p.biases[size_t(f)] - p.mean[size_t(f)] * k;
          }
        const std::string wn = "w" + std::to_string(i), bn = "b" + std::to_string(i);
        graph.message(kGraphInitializer, tensor(wn, {l.filters, in, l.size, l.size}, w));
        graph.message(kGraphInitializer, tensor(bn, {l.filters}, b));
        const std::string conv_out = l.batch_norm ? "conv" + std::to_string(i) : name;
        graph.message(kGraphNode,
                      node("Conv", {input, wn, bn}, conv_out,
                           {attribute_ints("kernel_shape", {l.size, l.size}),
                            attribute_ints("strides", {l.stride, l.stride}),
                            attribute_ints("pads", {l.pad, l.pad, l.pad, l.pad}),
                            attribute_ints("dilations", {1, 1}), attribute_int("group", 1)}));
        if (l.batch_norm)
          graph.message(kGraphNode, node("LeakyRelu", {conv_out}, name,
                                         {attribute_float("alpha", float(kLeakySlope))}));
        out[i] = name;
        break;
      }
      case NetLayer::Kind::Upsample:
        graph.message(kGraphNode,
                      node("Resize", {input, "upsample_roi", "upsample_scales"}, name,
                           {attribute_string("mode", "nearest"),
                            attribute_string("coordinate_transformation_mode", "asymmetric"),
                            attribute_string("nearest_mode", "floor")}));
        out[i] = name;
        break;
      case NetLayer::Kind::Route:
        if (l.from.size() == 1) {  // a route of one layer reads it again
          out[i] = out[size_t(l.from.front())];
          break;
        }
        std::vector<std::string> parts;
        for (int f : l.from) parts.push_back(out[size_t(f)]);
        graph.message(kGraphNode, node("Concat", parts, name, {attribute_int("axis", 1)}));
        out[i] = name;
        break;
    }
  }
  if (conv != convs.size())
    return Error{"onnx export", "more convolution parameters than the net's layers"};
  graph.message(kGraphInput, value_info("image", {1, 3, net.input_px, net.input_px}));
  for (int head : {net.heatmap_layer, net.regression_layer, net.free_layer})
    graph.message(kGraphOutput,
                  value_info(out[size_t(head)], {1, channels[size_t(head)], sizes[size_t(head)],
                                                 sizes[size_t(head)]}));
  Proto opset;
  opset.integer(kOpsetVersion, 11);
  Proto model;
  model.integer(kModelIrVersion, 6);
  model.bytes(kModelProducer, "cogddn");
  model.message(kModelGraph, graph);
  model.message(kModelOpset, opset);
  return model.str();
}

}  // namespace cogddn::core
