// The learned detector's description: the Darknet weight file round trip and its errors, and
// that decoding the heads' own targets gives back the labelled boxes (training and run time
// read the heads the same way).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/perception/box_fit.h"
#include "core/perception/detector_heads.h"
#include "core/perception/detector_net.h"

namespace cogddn::core {
namespace {

namespace fs = std::filesystem;

std::vector<ConvParams> numbered_params(const DetectorNetSpec& net) {
  const std::vector<int> channels = layer_channels(net);
  std::vector<ConvParams> out;
  float next = 0;
  for (size_t i = 0; i < net.layers.size(); ++i) {
    const NetLayer& l = net.layers[i];
    if (l.kind != NetLayer::Kind::Conv) continue;
    const int in = i == 0 ? 3 : channels[i - 1];
    ConvParams p;
    auto fill = [&](std::vector<float>& v, size_t n) {
      for (size_t k = 0; k < n; ++k) v.push_back(next += 0.5f);
    };
    fill(p.biases, size_t(l.filters));
    if (l.batch_norm) {
      fill(p.scales, size_t(l.filters));
      fill(p.mean, size_t(l.filters));
      fill(p.variance, size_t(l.filters));
    }
    fill(p.weights, size_t(l.filters) * in * l.size * l.size);
    out.push_back(std::move(p));
  }
  return out;
}

TEST(DetectorNet, LayerShapesEndInTheThreeHeads) {
  const DetectorNetSpec net = make_detector_net(109, 4, 192);
  const std::vector<int> channels = layer_channels(net), sizes = layer_sizes(net);
  EXPECT_EQ(channels[size_t(net.heatmap_layer)], 109);
  EXPECT_EQ(sizes[size_t(net.heatmap_layer)], net.grid());
  EXPECT_EQ(channels[size_t(net.regression_layer)], kRegressionChannels);
  EXPECT_EQ(sizes[size_t(net.regression_layer)], 24);
  EXPECT_EQ(channels[size_t(net.free_layer)], kFreeBins);
  EXPECT_EQ(sizes[size_t(net.free_layer)], 1);
}

TEST(DetectorNet, DarknetWeightsRoundTripAndRejectFilesOfAnotherNet) {
  const DetectorNetSpec net = make_detector_net(7, 2, 96);
  const std::vector<ConvParams> params = numbered_params(net);
  const fs::path dir = fs::temp_directory_path() / ("cogddn_weights_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "model.weights").string();
  ASSERT_TRUE(write_darknet_weights(path, net, params, 1234).ok());
  auto read = read_darknet_weights(path, net);
  ASSERT_TRUE(read.ok()) << read.error().message();
  ASSERT_EQ(read->size(), params.size());
  for (size_t k = 0; k < params.size(); ++k) {
    EXPECT_EQ((*read)[k].weights, params[k].weights);
    EXPECT_EQ((*read)[k].biases, params[k].biases);
    EXPECT_EQ((*read)[k].variance, params[k].variance);
  }
  // A wider net needs more parameters than the file holds; a narrower one fewer.
  auto wider = read_darknet_weights(path, make_detector_net(7, 3, 96));
  ASSERT_FALSE(wider.ok());
  EXPECT_NE(wider.error().message().find("ends inside layer"), std::string::npos);
  auto narrower = read_darknet_weights(path, make_detector_net(5, 2, 96));
  ASSERT_FALSE(narrower.ok());
  EXPECT_NE(narrower.error().message().find("more parameters"), std::string::npos);
  // Parameters of the wrong size are refused before anything is written.
  std::vector<ConvParams> short_params = params;
  short_params[3].weights.pop_back();
  EXPECT_FALSE(write_darknet_weights((dir / "bad.weights").string(), net, short_params, 0).ok());
  EXPECT_FALSE(fs::exists(dir / "bad.weights"));
  fs::remove_all(dir);
}

TEST(DetectorNet, CfgNamesEveryLayerWithItsPadding) {
  const DetectorNetSpec net = make_detector_net(109, 12, 192);
  const std::string cfg = darknet_cfg(net);
  size_t sections = 0;
  for (size_t at = cfg.find("\n["); at != std::string::npos; at = cfg.find("\n[", at + 1))
    ++sections;
  EXPECT_EQ(sections, net.layers.size());
  EXPECT_NE(cfg.find("filters=109\nsize=1\nstride=1\npadding=0\nactivation=linear"),
            std::string::npos);
  EXPECT_NE(cfg.find("filters=9\nsize=6\nstride=1\npadding=0\nactivation=linear"),
            std::string::npos);
}

// Head outputs that say exactly what the targets say: a high logit at each centre cell of
// its category, a low one elsewhere, the regression targets themselves.
struct PerfectHeads {
  std::vector<float> heatmap, regression, free;
};
PerfectHeads perfect_heads(const HeadTargets& t) {
  PerfectHeads h;
  for (float v : t.heatmap) h.heatmap.push_back(v == 1.0f ? 4.0f : -6.0f);
  h.regression = t.regression;
  for (float v : t.free) h.free.push_back(std::log(v / (1 - v + 1e-9f) + 1e-9f));
  return h;
}

TEST(DetectorHeads, DecodingTheTargetsGivesBackTheLabelledObjects) {
  const DetectorNetSpec net = make_detector_net(4, 2, 192);
  const std::vector<std::string> names = {"Mug", "Chair", "Bed", "Apple"};
  for (double horizon : {-30.0, 0.0, 30.0, 60.0}) {
    const NetCamera camera{192, 90, horizon};
    // Objects placed in the image (their 3D centre's pixel and depth), back-projected into
    // the level frame for this pitch, with 2D boxes around the projection.
    std::vector<ObjectTarget> objects;
    const double pixel_u[] = {40, 130, 95}, pixel_v[] = {60, 150, 100}, depth[] = {2.0, 3.5, 1.2};
    const Vec3 sizes[] = {{0.1, 0.12, 0.09}, {0.5, 0.9, 0.55}, {2.0, 0.6, 1.6}};
    for (int i = 0; i < 3; ++i) {
      const double f = camera.focal_px(), z = depth[i];
      const double x = (pixel_u[i] - 96) * z / f, y = -(pixel_v[i] - 96) * z / f;
      const double t = deg_to_rad(horizon), c = std::cos(t), s = std::sin(t);
      ObjectTarget o;
      o.category = i;
      o.box3d = canonical_box({{x, y * c - z * s, y * s + z * c}, sizes[i], 10.0 * i - 5});
      const int half = 8 + 6 * i, u = int(pixel_u[i]), v = int(pixel_v[i]);
      o.box = {u - half, v - half + 3, u + half + 2, v + half};
      o.pixels = o.box.area();
      objects.push_back(o);
    }
    const std::vector<float> free = {0.5f, 1, 1.5f, 2, 2.5f, 3, 3.5f, 4, 4.5f};
    const HeadTargets targets = encode_targets(net, camera, objects, free);
    EXPECT_EQ(targets.objects, 3);
    const PerfectHeads heads = perfect_heads(targets);
    DecodeOptions options;
    const DecodedFrame d = decode_heads(
        net, camera, {heads.heatmap.data(), heads.regression.data(), heads.free.data()}, names,
        options);
    ASSERT_EQ(d.detections.size(), 3u) << "horizon " << horizon;
    for (const Detection& det : d.detections) {
      const int i = det.category == "Mug" ? 0 : det.category == "Chair" ? 1 : 2;
      const ObjectTarget& o = objects[size_t(i)];
      EXPECT_LE(std::abs(det.box.x0 - o.box.x0), 1) << det.category;
      EXPECT_LE(std::abs(det.box.y1 - o.box.y1), 1) << det.category;
      EXPECT_NEAR(det.box3d.center.x, o.box3d.center.x, 1e-3) << det.category << " " << horizon;
      EXPECT_NEAR(det.box3d.center.y, o.box3d.center.y, 1e-3) << det.category << " " << horizon;
      EXPECT_NEAR(det.box3d.center.z, o.box3d.center.z, 1e-3) << det.category << " " << horizon;
      EXPECT_NEAR(det.box3d.size.y, o.box3d.size.y, 1e-4);
      EXPECT_NEAR(det.box3d.yaw_deg, o.box3d.yaw_deg, 1e-3);
      EXPECT_NEAR(det.distance_m, horizontal_distance_m(o.box3d.center), 1e-3);
    }
    for (size_t b = 0; b < free.size(); ++b) EXPECT_NEAR(d.free_m[b], free[b], 1e-3);
  }
}

TEST(DetectorHeads, TheLargerObjectOwnsASharedCentreCellAndTinyOnesGetNoTarget) {
  const DetectorNetSpec net = make_detector_net(3, 2, 192);
  ObjectTarget big, small, tiny;
  big.category = 0, big.box = {60, 60, 100, 100}, big.pixels = 1600;
  small.category = 1, small.box = {76, 76, 84, 84}, small.pixels = 64;
  tiny.category = 2, tiny.box = {10, 10, 13, 13}, tiny.pixels = 9;
  big.box3d.center = small.box3d.center = tiny.box3d.center = {0, 0, 2};
  big.box3d.size = small.box3d.size = tiny.box3d.size = {0.3, 0.3, 0.3};
  const HeadTargets t = encode_targets(net, NetCamera{}, {small, big, tiny}, {});
  EXPECT_EQ(t.objects, 1);
  const int g = net.grid(), cell = 10 * g + 10;
  EXPECT_FLOAT_EQ(t.regression[size_t(kRegLogWidth) * g * g + cell], float(std::log(5.0)));
  EXPECT_FLOAT_EQ(t.heatmap[size_t(1) * g * g + cell], 1.0f);  // its heatmap peak stays
  float tiny_heat = 0;
  for (int k = 0; k < g * g; ++k) tiny_heat += t.heatmap[size_t(2) * g * g + k];
  EXPECT_EQ(tiny_heat, 0.0f);
}

}  // namespace
}  // namespace cogddn::core
