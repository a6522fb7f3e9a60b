// The detector as ONNX: the exported shipped weights give OpenCV the same head outputs as the
// Darknet files do, and a model that breaks the output contract is refused at load time.
#include "core/perception/onnx_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/file_write.h"
#include "core/common/rng.h"
#include "core/perception/learned_detector.h"

namespace cogddn::core {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("cogddn-onnx-" + std::to_string(::getpid()) + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

// An ONNX folder of `net` with `convs` and the shipped card (its classes and input size).
std::string onnx_folder(const std::string& name, const DetectorNetSpec& net,
                        const std::vector<ConvParams>& convs) {
  const std::string dir = fresh_dir(name);
  auto bytes = detector_onnx(net, convs);
  EXPECT_TRUE(bytes.ok()) << bytes.error().message();
  EXPECT_TRUE(write_file_atomic(dir + "/model.onnx", bytes.ok() ? *bytes : "").ok());
  fs::copy_file(builtin_detector_dir() + "/model_card.json", dir + "/model_card.json");
  return dir;
}

float max_difference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float worst = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(OnnxExport, TheShippedWeightsGiveTheSameHeadsAsTheDarknetFiles) {
  auto darknet = load_detector_model(builtin_detector_dir());
  ASSERT_TRUE(darknet.ok()) << darknet.error().message();
  auto convs = read_darknet_weights(builtin_detector_dir() + "/model.weights", (*darknet)->net);
  ASSERT_TRUE(convs.ok()) << convs.error().message();
  const std::string dir = onnx_folder("-shipped", (*darknet)->net, *convs);
  auto onnx = load_detector_model(dir);
  ASSERT_TRUE(onnx.ok()) << onnx.error().message();
  EXPECT_FALSE((*onnx)->onnx.empty());

  const int px = (*darknet)->net.input_px;
  std::vector<float> blob(size_t(3) * px * px);
  Rng rng(5);
  for (float& v : blob) v = float(rng.uniform());
  const HeadMaps a = LearnedDetector(*darknet).run_blob(blob);
  const HeadMaps b = LearnedDetector(*onnx).run_blob(blob);
  // batch norm folded into the weights changes rounding only
  EXPECT_LT(max_difference(a.heatmap, b.heatmap), 1e-3f);
  EXPECT_LT(max_difference(a.regression, b.regression), 1e-3f);
  EXPECT_LT(max_difference(a.free, b.free), 1e-3f);
  fs::remove_all(dir);
}

TEST(OnnxExport, AModelThatBreaksTheContractIsRefusedSayingHow) {
  // a net with 5 heatmap channels under a card that promises 109
  const DetectorNetSpec small = make_detector_net(5, 4);
  std::vector<ConvParams> convs;
  const std::vector<int> channels = layer_channels(small);
  for (size_t i = 0; i < small.layers.size(); ++i) {
    const NetLayer& l = small.layers[i];
    if (l.kind != NetLayer::Kind::Conv) continue;
    const size_t in = i == 0 ? 3 : size_t(channels[i - 1]), n = size_t(l.filters);
    ConvParams p;
    p.biases.assign(n, 0.1f);
    if (l.batch_norm) p.scales.assign(n, 1), p.mean.assign(n, 0), p.variance.assign(n, 1);
    p.weights.assign(n * in * size_t(l.size * l.size), 0.01f);
    convs.push_back(std::move(p));
  }
  const std::string dir = onnx_folder("-small", small, convs);
  auto refused = load_detector_model(dir);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("output \"heatmap\" holds"), std::string::npos)
      << refused.error().message();

  std::ofstream(dir + "/model.onnx", std::ios::trunc) << "not a protobuf";
  auto garbage = load_detector_model(dir);
  ASSERT_FALSE(garbage.ok());
  EXPECT_NE(garbage.error().message().find("OpenCV cannot run it"), std::string::npos)
      << garbage.error().message();

  EXPECT_FALSE(detector_onnx(small, {}).ok());  // parameters for another net
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cogddn::core
