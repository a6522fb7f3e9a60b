// Training loop of the learned detector.
//
// [SECTION] losses: CenterNet's focal loss on the heatmap, L1 on the regression channels at
//           object centres, L1 on the free-floor fractions
// [SECTION] validation: the val split decoded and scored as `perception eval` scores
// [SECTION] checkpoints and the exported model
// [SECTION] the loop
#include "train/trainer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>

#include "core/catalog/category_table.h"
#include "core/common/file_write.h"
#include "core/common/rng.h"
#include "core/perception/detection_metrics.h"
#include "core/perception/detector_heads.h"
#include "core/perception/learned_detector.h"
#include "core/reason/openai/request_hash.h"
#include "train/detector_dataset.h"
#include "train/torch_detector.h"

namespace cogddn::train {

namespace fs = std::filesystem;

namespace {

// [SECTION] losses

struct Losses {
  torch::Tensor heatmap, regression, free, total;
};

Losses detector_losses(const HeadTensors& out, const Batch& batch) {
  const torch::Tensor p = torch::sigmoid(out.heatmap).clamp(1e-4, 1 - 1e-4);
  const torch::Tensor positive = batch.heatmap.eq(1.0f).to(torch::kFloat32);
  const torch::Tensor negative_weight = torch::pow(1 - batch.heatmap, 4);
  const torch::Tensor pos_loss = torch::log(p) * torch::pow(1 - p, 2) * positive;
  const torch::Tensor neg_loss =
      torch::log(1 - p) * torch::pow(p, 2) * negative_weight * (1 - positive);
  const double objects = std::max(1.0, positive.sum().item<double>());
  Losses l;
  l.heatmap = -(pos_loss.sum() + neg_loss.sum()) / objects;
  const double centres = std::max(1.0, batch.mask.sum().item<double>());
  l.regression = ((out.regression - batch.regression).abs() * batch.mask).sum() / centres;
  l.free = (torch::sigmoid(out.free) - batch.free).abs().mean() * core::kFreeMaxM;
  l.total = l.heatmap + l.regression + l.free;
  return l;
}

// [SECTION] validation

struct Validation {
  core::Json figures;
  double mean_ap50 = 0;
};

// The val frames' raw head outputs, computed once and decoded at any threshold.
std::vector<core::HeadMaps> val_heads(TorchDetector& model, const DetectorDataset& val) {
  torch::NoGradGuard no_grad;
  model->eval();
  std::vector<core::HeadMaps> out;
  const size_t n = val.frames.size();
  for (size_t first = 0; first < n; first += 64) {
    std::vector<size_t> indices;
    for (size_t i = first; i < std::min(n, first + 64); ++i) indices.push_back(i);
    const Batch batch =
        make_batch(val, model->net(), indices, std::vector<bool>(indices.size(), false));
    const HeadTensors heads = model->forward(batch.images);
    for (size_t k = 0; k < indices.size(); ++k)
      out.push_back({tensor_values(heads.heatmap[int64_t(k)]),
                     tensor_values(heads.regression[int64_t(k)]),
                     tensor_values(heads.free[int64_t(k)])});
  }
  model->train();
  return out;
}

Validation score(const core::DetectorNetSpec& net, const DetectorDataset& val,
                 const std::vector<core::HeadMaps>& heads,
                 const std::vector<std::string>& categories, double threshold) {
  core::DetectionTally tally;
  core::DecodeOptions decode;
  decode.score_threshold = threshold;
  decode.frame_width = decode.frame_height = val.image_px;
  for (size_t i = 0; i < heads.size(); ++i) {
    const FrameRecord& f = val.frames[i];
    const core::NetCamera camera{val.image_px, val.fov_deg, f.horizon_deg};
    core::DecodedFrame d = core::decode_heads(net, camera, heads[i].view(), categories, decode);
    tally.add_frame(f.truth, std::move(d.detections), f.free_floor_m, d.free_m);
  }
  Validation v;
  v.figures = tally.json();
  v.mean_ap50 = v.figures["mean_ap50"].get<double>();
  return v;
}

// The operating point the agent uses: the score threshold with the best F1 (true positives
// against misses and false positives, objects of 50 pixels or more) on the val split.
double operating_threshold(const core::DetectorNetSpec& net, const DetectorDataset& val,
                           const std::vector<core::HeadMaps>& heads,
                           const std::vector<std::string>& categories) {
  double best = 0.3, best_f1 = -1;
  for (int k = 2; k <= 14; ++k) {
    const double t = 0.05 * k;
    const core::Json f = score(net, val, heads, categories, t).figures;
    const double tp = f["true_positives"].get<double>(), objects = f["objects"].get<double>();
    const double fp = f["false_positives"].get<double>();
    const double f1 = tp > 0 ? 2 * tp / (objects + tp + fp) : 0;
    if (f1 > best_f1) best_f1 = f1, best = t;
  }
  return best;
}

// [SECTION] checkpoints and the exported model

std::string file_sha256(const std::string& path) {
  auto bytes = core::read_text_file(path);
  return bytes ? core::sha256_hex(*bytes) : "";
}

core::Status write_model(TorchDetector& model, const TrainSpec& spec, const core::Json& manifest,
                         const core::Json& card_extra, uint64_t images_seen) {
  const core::DetectorNetSpec& net = model->net();
  if (auto ok = core::write_file_atomic(spec.out_dir + "/model.cfg", core::darknet_cfg(net)); !ok)
    return ok.error();
  if (auto ok = core::write_darknet_weights(spec.out_dir + "/model.weights", net,
                                            model->export_convs(), images_seen);
      !ok)
    return ok.error();
  core::Json card = card_extra;
  card["format"] = "cogddn-detector";
  card["version"] = 1;
  card["net"] = {{"input_px", net.input_px},
                 {"width", net.width},
                 {"classes", net.classes},
                 {"stride", net.stride()}};
  card["command"] = spec.command;
  card["seed"] = spec.seed;
  card["fingerprints"] = {
      {"dataset_labels_sha256", file_sha256(spec.dataset_dir + "/labels.jsonl")},
      {"dataset_scenes", manifest.value("scenes", "")},
      {"dataset_frames", manifest.value("frames", 0)},
      {"dataset_seed", manifest.value("seed", 0)},
      {"generator_version", manifest.value("generator_version", 0)},
      {"meshes", manifest.value("meshes", false)},
      {"image_px", manifest.value("image_px", 0)},
      {"category_table_sha256", manifest.value("category_table_sha256", "")},
      {"weights_sha256", file_sha256(spec.out_dir + "/model.weights")}};
  return core::write_file_atomic(spec.out_dir + "/model_card.json", card.dump(1) + "\n");
}

}  // namespace

// [SECTION] the loop

core::Result<core::Json> train_detector(const TrainSpec& spec) {
  if (spec.epochs < 1) return core::Error{"--epochs", "must be at least 1"};
  if (spec.batch < 2) return core::Error{"--batch", "must be at least 2 (batch norm)"};
  auto manifest = core::read_json_file(spec.dataset_dir + "/dataset.json");
  if (!manifest) return manifest.error();
  const core::CategoryTable& table = core::CategoryTable::builtin();
  std::vector<std::string> categories;
  for (const core::Category& c : table.all()) categories.push_back(c.name);

  torch::set_num_threads(spec.threads);
  torch::manual_seed(spec.seed);
  auto train = load_detector_dataset(spec.dataset_dir, "train", spec.max_frames);
  if (!train) return train.error();
  auto val = load_detector_dataset(spec.dataset_dir, "val", spec.val_frames);
  if (!val) return val.error();
  for (size_t i = 0; i < train->categories.size(); ++i)
    if (!train->categories[i].empty() &&
        (i >= categories.size() || categories[i] != train->categories[i]))
      return core::Error{spec.dataset_dir,
                         "its category " + std::to_string(i) + " is \"" + train->categories[i] +
                             "\", this build's table says otherwise: regenerate the dataset"};

  // The encoder halves the frame five times and the free-floor head spans the last grid.
  if (train->image_px % 32 != 0)
    return core::Error{spec.dataset_dir, "frames are " + std::to_string(train->image_px) +
                                             " px; the net needs a multiple of 32 (--size 192)"};
  TorchDetector model(core::make_detector_net(int(categories.size()), spec.width, train->image_px));
  torch::optim::Adam optimizer(model->parameters(),
                               torch::optim::AdamOptions(spec.learning_rate).weight_decay(1e-5));
  fs::create_directories(spec.out_dir);
  const std::string checkpoint = spec.out_dir + "/checkpoint.pt";
  const std::string optimizer_file = spec.out_dir + "/optimizer.pt";
  const std::string state_file = spec.out_dir + "/train_state.json";
  const std::string log_file = spec.out_dir + "/train_log.jsonl";
  int first_epoch = 0;
  uint64_t images_seen = 0;
  double wall_before = 0;
  if (spec.resume) {
    auto state = core::read_json_file(state_file);
    if (!state) return core::Error{state_file, "nothing to resume: " + state.error().what};
    torch::load(model, checkpoint);
    torch::load(optimizer, optimizer_file);
    first_epoch = state->at("epochs_done").get<int>();
    images_seen = state->at("images_seen").get<uint64_t>();
    wall_before = state->value("wall_s", 0.0);
    std::printf("resuming after epoch %d (%llu images seen)\n", first_epoch,
                (unsigned long long)images_seen);
  } else if (fs::exists(state_file)) {
    return core::Error{spec.out_dir, "already holds a training run: pass --resume or another -o"};
  } else {
    std::ofstream(log_file, std::ios::trunc);
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto wall_s = [&] {
    return wall_before +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const size_t n = train->frames.size();
  Validation last;
  for (int epoch = first_epoch; epoch < spec.epochs; ++epoch) {
    // The learning rate steps down tenfold for the last fifth of the epochs.
    const double lr =
        spec.learning_rate * (epoch >= spec.epochs * 4 / 5 && spec.epochs >= 5 ? 0.1 : 1);
    for (auto& group : optimizer.param_groups())
      static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    // The order and mirroring depend only on (seed, epoch), so a resumed run draws the same.
    std::mt19937_64 rng(core::derive_seed(spec.seed, uint64_t(epoch)));
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    double sum_heat = 0, sum_reg = 0, sum_free = 0;
    int batches = 0;
    for (size_t first = 0; first + size_t(spec.batch) <= n; first += size_t(spec.batch)) {
      std::vector<size_t> indices(order.begin() + long(first),
                                  order.begin() + long(first) + spec.batch);
      std::vector<bool> mirror(indices.size());
      for (size_t k = 0; k < mirror.size(); ++k) mirror[k] = spec.mirror && (rng() & 1);
      const Batch batch = make_batch(*train, model->net(), indices, mirror);
      const Losses l = detector_losses(model->forward(batch.images), batch);
      optimizer.zero_grad();
      l.total.backward();
      optimizer.step();
      sum_heat += l.heatmap.item<double>();
      sum_reg += l.regression.item<double>();
      sum_free += l.free.item<double>();
      ++batches;
      images_seen += uint64_t(spec.batch);
    }
    last = score(model->net(), *val, val_heads(model, *val), categories, core::kApScoreFloor);
    const double b = std::max(1, batches);
    const core::Json line = {{"epoch", epoch + 1},
                             {"images_seen", images_seen},
                             {"learning_rate", lr},
                             {"loss_heatmap", sum_heat / b},
                             {"loss_regression", sum_reg / b},
                             {"loss_free_m", sum_free / b},
                             {"val_mean_ap50", last.mean_ap50},
                             {"val_free_error_m", last.figures["free_space_error_by_distance_m"]},
                             {"wall_s", wall_s()}};
    std::ofstream(log_file, std::ios::app) << line.dump() << "\n";
    std::printf(
        "epoch %d/%d: loss heatmap %.3f regression %.3f free %.3f m; val mean AP50 %.3f; %.0f s\n",
        epoch + 1, spec.epochs, sum_heat / b, sum_reg / b, sum_free / b, last.mean_ap50, wall_s());
    std::fflush(stdout);
    torch::save(model, checkpoint);
    torch::save(optimizer, optimizer_file);
    const core::Json state = {
        {"epochs_done", epoch + 1}, {"images_seen", images_seen}, {"wall_s", wall_s()}};
    if (auto ok = core::write_file_atomic(state_file, state.dump(1) + "\n"); !ok) return ok.error();
  }
  const std::vector<core::HeadMaps> final_heads = val_heads(model, *val);
  last = score(model->net(), *val, final_heads, categories, core::kApScoreFloor);
  const double threshold = operating_threshold(model->net(), *val, final_heads, categories);
  const Validation at_threshold = score(model->net(), *val, final_heads, categories, threshold);

  const core::Json card_extra = {{"training",
                                  {{"epochs", spec.epochs},
                                   {"batch", spec.batch},
                                   {"learning_rate", spec.learning_rate},
                                   {"train_frames", n},
                                   {"mirror", spec.mirror},
                                   {"threads", spec.threads},
                                   {"images_seen", images_seen},
                                   {"wall_s", wall_s()}}},
                                 {"categories", categories},
                                 {"decode", {{"score_threshold", threshold}}},
                                 {"quality",
                                  {{"val_frames", val->frames.size()},
                                   {"val_at_threshold", at_threshold.figures},
                                   {"val_mean_ap50", last.mean_ap50},
                                   {"val", last.figures}}}};
  if (auto ok = write_model(model, spec, *manifest, card_extra, images_seen); !ok)
    return ok.error();
  return core::Json{{"val_mean_ap50", last.mean_ap50}, {"images_seen", images_seen}};
}

}  // namespace cogddn::train
