#include "core/perception/learned_detector.h"

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

#include "core/catalog/category_table.h"

namespace cogddn::core {

namespace fs = std::filesystem;

namespace {

constexpr const char* kOnnxOutputs[] = {"heatmap", "regression", "free"};

// A user's network is run once on a grey image: each output must exist and have the
// contract's size, so a wrong model fails at load time with what differs.
Status check_onnx_outputs(const DetectorModel& model) {
  const std::string path = model.dir + "/model.onnx";
  try {
    cv::dnn::Net net = cv::dnn::readNetFromONNX(model.onnx);
    const int px = model.net.input_px, dims[4] = {1, 3, px, px};
    net.setInput(cv::Mat(4, dims, CV_32F, cv::Scalar(0.5)));
    std::vector<cv::Mat> outs;
    const std::vector<std::string> names(std::begin(kOnnxOutputs), std::end(kOnnxOutputs));
    for (const std::string& name : names)
      if (net.getLayerId(name) < 0)
        return Error{path, "has no output named \"" + name +
                               "\" (the contract: heatmap, regression, free; docs/perception.md)"};
    net.forward(outs, names);
    const size_t grid = size_t(model.net.grid()) * size_t(model.net.grid());
    const size_t want[3] = {size_t(model.net.classes) * grid, size_t(kRegressionChannels) * grid,
                            size_t(kFreeBins)};
    for (size_t k = 0; k < 3; ++k)
      if (outs[k].total() != want[k])
        return Error{path, std::string("output \"") + kOnnxOutputs[k] + "\" holds " +
                               std::to_string(outs[k].total()) + " values, the card's net needs " +
                               std::to_string(want[k])};
  } catch (const cv::Exception& e) {
    return Error{path, std::string("OpenCV cannot run it: ") + e.what()};
  }
  return Ok{};
}

}  // namespace

Result<std::shared_ptr<const DetectorModel>> load_detector_model(const std::string& dir) {
  if (!fs::is_directory(dir))
    return Error{dir,
                 "is not a folder (a detector model folder holds model_card.json and either "
                 "model.cfg with model.weights, or model.onnx)"};
  auto model = std::make_shared<DetectorModel>();
  model->dir = dir;
  const std::string card_path = dir + "/model_card.json";
  auto card = read_json_file(card_path);
  if (!card) return card.error();
  model->card = std::move(card).value();
  try {
    if (model->card.value("format", "") != "cogddn-detector")
      return Error{card_path, "format is not \"cogddn-detector\""};
    const Json& net = model->card.at("net");
    const int classes = net.at("classes").get<int>();
    const int input_px = net.at("input_px").get<int>();
    if (input_px < 32 || input_px % 32 != 0)
      return Error{card_path,
                   "net.input_px must be a multiple of 32, got " + std::to_string(input_px)};
    model->net = make_detector_net(classes, net.value("width", 12), input_px);
    if (model->card.contains("categories")) {
      for (const Json& c : model->card["categories"])
        model->categories.push_back(c.get<std::string>());
    } else {
      for (const Category& c : CategoryTable::builtin().all()) model->categories.push_back(c.name);
    }
    if (int(model->categories.size()) != classes)
      return Error{card_path, std::to_string(model->categories.size()) + " categories for " +
                                  std::to_string(classes) + " heatmap channels"};
    if (model->card.contains("decode"))
      model->score_threshold = model->card["decode"].value("score_threshold", 0.3);
  } catch (const std::exception& e) {
    return Error{card_path, e.what()};
  }
  if (fs::exists(dir + "/model.onnx")) {
    auto onnx = read_text_file(dir + "/model.onnx");
    if (!onnx) return onnx.error();
    model->onnx.assign(onnx->begin(), onnx->end());
    if (auto ok = check_onnx_outputs(*model); !ok) return ok.error();
    return std::shared_ptr<const DetectorModel>(std::move(model));
  }
  auto cfg = read_text_file(dir + "/model.cfg");
  if (!cfg) return cfg.error();
  auto weights = read_text_file(dir + "/model.weights");
  if (!weights) return weights.error();
  // The weight file must fit the card's net exactly (read_darknet_weights checks the sizes).
  if (auto convs = read_darknet_weights(dir + "/model.weights", model->net); !convs)
    return convs.error();
  model->cfg.assign(cfg->begin(), cfg->end());
  model->weights.assign(weights->begin(), weights->end());
  return std::shared_ptr<const DetectorModel>(std::move(model));
}

std::string builtin_detector_dir() {
  return assets_dir() + "/perception/detector";
}

std::vector<std::string> fingerprint_differences(const DetectorModel& model,
                                                 const RuntimeFingerprints& runtime) {
  std::vector<std::string> out;
  if (!model.card.contains("fingerprints"))
    return {"the model card records no fingerprints: what it was trained on cannot be checked"};
  const Json fp = model.card["fingerprints"];
  const int trained_version = fp.value("generator_version", 0);
  if (trained_version != runtime.generator_version)
    out.push_back("generator version: trained on houses of version " +
                  std::to_string(trained_version) + ", running version " +
                  std::to_string(runtime.generator_version));
  const std::string trained_table = fp.value("category_table_sha256", "");
  if (trained_table != runtime.category_table_sha256)
    out.push_back("category table: trained with SHA-256 " + trained_table.substr(0, 12) +
                  "..., running " + runtime.category_table_sha256.substr(0, 12) + "...");
  return out;
}

struct LearnedDetector::Net {
  cv::dnn::Net dnn;
  std::vector<std::string> outputs;  // heatmap, regression, free layer names
};

LearnedDetector::LearnedDetector(std::shared_ptr<const DetectorModel> model)
    : model_(std::move(model)), net_(std::make_unique<Net>()) {
  if (!model_->onnx.empty()) {
    net_->dnn = cv::dnn::readNetFromONNX(model_->onnx);
    net_->outputs.assign(std::begin(kOnnxOutputs), std::end(kOnnxOutputs));
  } else {
    net_->dnn = cv::dnn::readNetFromDarknet(model_->cfg, model_->weights);
    // OpenCV's Darknet importer names a convolution's layer "conv_<index>".
    for (int layer :
         {model_->net.heatmap_layer, model_->net.regression_layer, model_->net.free_layer})
      net_->outputs.push_back("conv_" + std::to_string(layer));
  }
  net_->dnn.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net_->dnn.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
}

LearnedDetector::~LearnedDetector() = default;
LearnedDetector::LearnedDetector(LearnedDetector&&) noexcept = default;
LearnedDetector& LearnedDetector::operator=(LearnedDetector&&) noexcept = default;

HeadMaps LearnedDetector::run_blob(const std::vector<float>& blob) const {
  const int px = model_->net.input_px;
  const int dims[4] = {1, 3, px, px};
  cv::Mat input(4, dims, CV_32F, const_cast<float*>(blob.data()));
  net_->dnn.setInput(input);
  std::vector<cv::Mat> outs;
  net_->dnn.forward(outs, net_->outputs);
  auto values = [](const cv::Mat& m) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    const float* p = c.ptr<float>();
    return std::vector<float>(p, p + c.total());
  };
  return {values(outs[0]), values(outs[1]), values(outs[2])};
}

HeadMaps LearnedDetector::run(const Frame& frame) const {
  const int px = model_->net.input_px;
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.rgb.data()));
  cv::Mat sized = rgb;
  if (frame.width != px || frame.height != px)
    cv::resize(rgb, sized, cv::Size(px, px), 0, 0, cv::INTER_AREA);
  std::vector<float> blob(size_t(3) * px * px);
  const size_t plane = size_t(px) * px;
  for (int y = 0; y < px; ++y) {
    const uint8_t* row = sized.ptr<uint8_t>(y);
    for (int x = 0; x < px; ++x)
      for (int c = 0; c < 3; ++c) blob[c * plane + size_t(y) * px + x] = row[3 * x + c] / 255.0f;
  }
  return run_blob(blob);
}

DecodedFrame LearnedDetector::detect(const Frame& frame, double horizon_deg,
                                     double score_threshold) const {
  const HeadMaps maps = run(frame);
  DecodeOptions options;
  options.score_threshold = score_threshold < 0 ? model_->score_threshold : score_threshold;
  options.frame_width = frame.width;
  options.frame_height = frame.height;
  const NetCamera camera{model_->net.input_px, frame.fov_deg, horizon_deg};
  return decode_heads(model_->net, camera, maps.view(), model_->categories, options);
}

}  // namespace cogddn::core
