// The learned detector's training tool (train/): OpenCV's dnn module, reading the Darknet
// export, computes what libtorch computes; a short run on a few rendered frames lowers the
// loss, checkpoints, resumes and writes a model the run time loads.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/common/json_view.h"
#include "core/perception/learned_detector.h"
#include "sim/perception_data/dataset.h"
#include "train/torch_detector.h"
#include "train/trainer.h"

namespace cogddn::train {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A model folder for `model` as the trainer writes it, without training.
void write_model_folder(TorchDetector& model, const fs::path& dir) {
  const core::DetectorNetSpec& net = model->net();
  std::ofstream(dir / "model.cfg") << core::darknet_cfg(net);
  ASSERT_TRUE(
      core::write_darknet_weights((dir / "model.weights").string(), net, model->export_convs(), 0)
          .ok());
  core::Json card = {
      {"format", "cogddn-detector"},
      {"net", {{"input_px", net.input_px}, {"width", net.width}, {"classes", net.classes}}},
      {"categories", core::Json::array()}};
  for (int c = 0; c < net.classes; ++c) card["categories"].push_back("C" + std::to_string(c));
  std::ofstream(dir / "model_card.json") << card.dump();
}

TEST(DetectorExport, OpenCvComputesWhatLibtorchComputes) {
  torch::manual_seed(3);
  TorchDetector model(core::make_detector_net(109, 4, 192));
  // A few steps in training mode give the batch norms running statistics of their own, so
  // the test covers the exported means and variances, not just their initial 0 and 1.
  model->train();
  for (int i = 0; i < 3; ++i) model->forward(torch::rand({4, 3, 192, 192}) * (1 + i));
  model->eval();
  const fs::path dir = temp_dir("cogddn_export");
  write_model_folder(model, dir);

  auto loaded = core::load_detector_model(dir.string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  core::LearnedDetector detector(loaded.value());
  for (int trial = 0; trial < 3; ++trial) {
    const torch::Tensor x = torch::rand({1, 3, 192, 192});
    HeadTensors expected;
    {
      torch::NoGradGuard no_grad;
      expected = model->forward(x);
    }
    const std::vector<float> blob(x.data_ptr<float>(), x.data_ptr<float>() + x.numel());
    const core::HeadMaps got = detector.run_blob(blob);
    auto compare = [&](const torch::Tensor& t, const std::vector<float>& v, const char* head) {
      const torch::Tensor c = t.contiguous();
      ASSERT_EQ(size_t(c.numel()), v.size()) << head;
      const float* e = c.data_ptr<float>();
      double worst = 0, scale = 0;
      for (size_t i = 0; i < v.size(); ++i) {
        worst = std::max(worst, double(std::abs(e[i] - v[i])));
        scale = std::max(scale, double(std::abs(e[i])));
      }
      EXPECT_LT(worst, 1e-4 * std::max(1.0, scale)) << head << " (largest output " << scale << ")";
    };
    compare(expected.heatmap, got.heatmap, "heatmap");
    compare(expected.regression, got.regression, "regression");
    compare(expected.free, got.free, "free");
  }
  fs::remove_all(dir);
}

double mean_of(const core::Json& log, const char* key, size_t from, size_t to) {
  double s = 0;
  for (size_t i = from; i < to; ++i) s += log[i][key].get<double>();
  return s / double(to - from);
}

core::Json read_log(const fs::path& path) {
  core::Json lines = core::Json::array();
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(core::Json::parse(line));
  return lines;
}

TEST(DetectorTraining, AShortRunLowersTheLossResumesAndWritesALoadableModel) {
  const fs::path root = temp_dir("cogddn_train");
  sim::DatasetSpec data;
  data.first_seed = 0;
  data.last_seed = 19;
  data.frames = 120;
  data.image_px = 96;
  data.frames_per_walk = 6;
  data.mesh_models = false;
  data.out_dir = (root / "data").string();
  auto written = sim::write_perception_dataset(data);
  ASSERT_TRUE(written.ok()) << written.error().message();

  TrainSpec spec;
  spec.dataset_dir = data.out_dir;
  spec.out_dir = (root / "model").string();
  spec.batch = 8;
  spec.width = 4;
  spec.val_frames = 16;
  spec.learning_rate = 3e-3;
  spec.epochs = 3;
  auto first = train_detector(spec);
  ASSERT_TRUE(first.ok()) << first.error().message();

  // Running again into the same folder without --resume is refused; with it, training goes on
  // from the last epoch.
  auto again = train_detector(spec);
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message().find("--resume"), std::string::npos);
  spec.resume = true;
  spec.epochs = 8;
  auto resumed = train_detector(spec);
  ASSERT_TRUE(resumed.ok()) << resumed.error().message();

  const core::Json log = read_log(fs::path(spec.out_dir) / "train_log.jsonl");
  ASSERT_EQ(log.size(), 8u);
  for (size_t i = 0; i < log.size(); ++i) EXPECT_EQ(log[i]["epoch"].get<int>(), int(i) + 1);
  EXPECT_LT(mean_of(log, "loss_heatmap", 6, 8), 0.8 * mean_of(log, "loss_heatmap", 0, 2));
  EXPECT_LT(mean_of(log, "loss_regression", 6, 8), mean_of(log, "loss_regression", 0, 2));

  auto model = core::load_detector_model(spec.out_dir);
  ASSERT_TRUE(model.ok()) << model.error().message();
  const core::Json& card = model.value()->card;
  EXPECT_EQ(card["training"]["epochs"].get<int>(), 8);
  EXPECT_EQ(card["fingerprints"]["generator_version"].get<int>(), 2);
  EXPECT_EQ(card["fingerprints"]["dataset_frames"].get<int>(), 120);
  EXPECT_TRUE(card["quality"].contains("val_mean_ap50"));
  const std::vector<std::string> differences =
      core::fingerprint_differences(*model.value(), {3, "0000"});
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_NE(differences[0].find("version 2, running version 3"), std::string::npos);
  fs::remove_all(root);
}

}  // namespace
}  // namespace cogddn::train
