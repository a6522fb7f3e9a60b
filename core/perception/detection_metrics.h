// How well a detector does against a frame's labels, tallied over frames: AP at 2D IoU 0.5
// per category and their mean (objects of `min_pixels` or more count; smaller ones are
// ignored: neither a miss nor, when matched, a false positive), recall by visible pixels and
// by distance, false positives per frame, the 3D centre error of true positives by distance,
// and the free-floor error by distance. Detections rank by score, then by pixels (oracle and
// noisy have no scores). Used by `cogddn perception eval` and by training's validation.
#pragma once

#include <memory>
#include <vector>

#include "core/common/json_view.h"
#include "core/env/frame.h"
#include "core/perception/detection.h"

namespace cogddn::core {

// A scored detector reports down to this score when measured: AP sees the whole
// precision-recall curve.
inline constexpr double kApScoreFloor = 0.05;

// One frame's predictions matched to its labels as the tally counts them: highest score
// first, each to the unmatched label of its category with the best 2D IoU of 0.5 or more.
struct FrameMatch {
  std::vector<int> label_of;   // per prediction: its label, -1 none (a false positive)
  std::vector<double> iou_of;  // per prediction: the IoU with that label (0 for none)
  std::vector<bool> found;     // per label: some prediction matched it
};
FrameMatch match_frame(const std::vector<Detection>& truth,
                       const std::vector<Detection>& predicted);

// What the studios draw when asked to compare a step's detections with the truth: every
// prediction a true positive (with its IoU) or a false positive, every labelled object of
// `min_pixels` or more that no prediction found a miss. Matches to smaller objects are
// neither (as in AP).
struct TruthItem {
  enum class Kind { TruePositive, FalsePositive, Miss } kind = Kind::Miss;
  std::string category;
  PixelBox box;
  double iou = 0;      // true positives
  int detection = -1;  // the prediction's index (true and false positives)
  long pixels = 0;     // the labelled object's visible pixels (true positives and misses)
};
std::vector<TruthItem> truth_items(const std::vector<Detection>& truth,
                                   const std::vector<Detection>& predicted, int min_pixels = 50);
// The same for a step: the truth is the exact detections of its frame and labels.
std::vector<TruthItem> step_truth_items(const Frame& frame,
                                        const std::vector<InstanceLabel>& labels, const Pose& pose,
                                        const std::vector<Detection>& predicted,
                                        int min_pixels = 50);
const char* truth_kind_name(TruthItem::Kind k);  // "true_positive", "false_positive", "miss"
// What the overlays write on an item's box: "TP Mug IoU 0.78", "FP Cup", "miss Bowl".
std::string truth_label(const TruthItem& item);

class DetectionTally {
 public:
  explicit DetectionTally(int min_pixels = 50);
  ~DetectionTally();
  DetectionTally(DetectionTally&&) noexcept;
  DetectionTally& operator=(DetectionTally&&) noexcept;

  // One frame: its labelled objects (their instance ids), what the detector reported, and
  // the free floor per bearing bin (true and predicted, the same bins; empty when not
  // predicted). Frames of one `sequence` (>= 0) passed one after another are consecutive
  // steps: an object counted in both tells whether misses persist.
  void add_frame(const std::vector<Detection>& truth, std::vector<Detection> predicted,
                 const std::vector<float>& free_truth_m, const std::vector<float>& free_predicted_m,
                 long sequence = -1);

  int frames() const;
  // {"mean_ap50", "categories", "ap50": {category: ap}, "recall_by_pixels": [{"from", "to",
  //  "objects", "recall"}], "recall_by_distance_m": [...], "false_positives_per_frame", "objects",
  //  "true_positives", "false_positives", "true_positive_iou_median", "consecutive_misses":
  //  {"pairs", "miss_rate", "miss_after_miss"}, "center_error_by_distance_m": [{"from", "to",
  //  "matches", "median_m", "median_relative"}], "free_space_error_by_distance_m": [{"from", "to",
  //  "bins", "median_m"}]}
  Json json() const;

  struct Counts;  // opaque

 private:
  std::unique_ptr<Counts> counts_;
};

}  // namespace cogddn::core
