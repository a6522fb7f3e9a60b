// The learned detector at run time: a model folder written by `cogddn perception train`
// (model.cfg and model.weights in Darknet's format, model_card.json), or a user's model.onnx
// with a model_card.json (the contract of onnx_export.h, docs/perception.md), run through
// OpenCV's dnn module on the RGB image alone; no libtorch, no depth, no instance ids. The heads
// decode to detections with scores, 3D boxes in the level camera frame and the free floor ahead
// (detector_heads.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/env/frame.h"
#include "core/perception/detector_heads.h"
#include "core/perception/detector_net.h"

namespace cogddn::core {

// What a model folder holds, read once and shared (immutable); each LearnedDetector built
// from it owns its own OpenCV network, so detectors on different threads do not share one.
// OpenCV's own thread count is process-wide (cv::setNumThreads): callers that run one
// detector per thread set it to 1.
struct DetectorModel {
  std::string dir;
  Json card;
  DetectorNetSpec net;
  std::vector<std::string> categories;      // heatmap channel -> category
  double score_threshold = 0.3;             // the card's operating point
  std::vector<unsigned char> cfg, weights;  // Darknet's files
  std::vector<unsigned char> onnx;          // or model.onnx (then cfg and weights are empty)
};

// Reads and checks a model folder; errors name the file and what is wrong (a missing file, a
// card of another format, weights that do not fit the card's net, an ONNX model whose
// outputs are not the contract's).
Result<std::shared_ptr<const DetectorModel>> load_detector_model(const std::string& dir);

// The model shipped in assets/ (assets/perception/detector).
std::string builtin_detector_dir();

// What a model was trained on against what this build runs on: one line per fingerprint that
// differs ("generator version: trained on 2, running 3"); empty when all match.
struct RuntimeFingerprints {
  int generator_version = 0;
  std::string category_table_sha256;
};
std::vector<std::string> fingerprint_differences(const DetectorModel& model,
                                                 const RuntimeFingerprints& runtime);

// The raw head outputs of one frame, planar float (as HeadOutputs points into).
struct HeadMaps {
  std::vector<float> heatmap, regression, free;
  HeadOutputs view() const { return {heatmap.data(), regression.data(), free.data()}; }
};

class LearnedDetector {
 public:
  explicit LearnedDetector(std::shared_ptr<const DetectorModel> model);
  ~LearnedDetector();
  LearnedDetector(LearnedDetector&&) noexcept;
  LearnedDetector& operator=(LearnedDetector&&) noexcept;

  // The net on an RGB image (resized to the net's input when it differs).
  HeadMaps run(const Frame& frame) const;
  // The net on a blob already in the net's layout: [1, 3, input, input] RGB in [0, 1].
  HeadMaps run_blob(const std::vector<float>& blob) const;
  // Detections (at or above `score_threshold`; < 0 = the card's) and free floor of a frame
  // seen at `horizon_deg`, boxes in the frame's pixels.
  DecodedFrame detect(const Frame& frame, double horizon_deg, double score_threshold = -1) const;

  const DetectorModel& model() const { return *model_; }

 private:
  struct Net;
  std::shared_ptr<const DetectorModel> model_;
  std::unique_ptr<Net> net_;
};

}  // namespace cogddn::core
