#include "core/perception/detection_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include "core/perception/perception.h"

namespace cogddn::core {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<double> kPixelBins = {50, 200, 1000, kInf};
const std::vector<double> kDistanceBins = {0, 1, 2, 4, kInf};
const std::vector<double> kFreeDistanceBins = {0, 1, 2, kInf};

// The bin of `v` among consecutive edges; -1 outside.
int bin_of(const std::vector<double>& edges, double v) {
  for (size_t b = 0; b + 1 < edges.size(); ++b)
    if (v >= edges[b] && v < edges[b + 1]) return int(b);
  return -1;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Json edge(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

struct Scored {
  double score = 0, pixels = 0;
  bool true_positive = false;
};

// What one mode saw over all frames.
}  // namespace

struct DetectionTally::Counts {
  int min_pixels = 50;
  int frames = 0;
  std::map<std::string, std::vector<Scored>> predictions;  // by category
  std::map<std::string, long> ground_truth;                // counted objects per category
  std::vector<long> pixel_objects, pixel_found, distance_objects, distance_found;
  long false_positives = 0;
  std::vector<std::vector<double>> center_error, center_relative, free_error;
  std::vector<double> true_positive_iou;
  // misses of one object in consecutive frames of a sequence
  long sequence = -1;
  std::map<uint32_t, bool> missed_before;  // the previous frame's counted objects
  long pairs = 0, missed_first = 0, missed_both = 0;
  Counts()
      : pixel_objects(kPixelBins.size() - 1),
        pixel_found(kPixelBins.size() - 1),
        distance_objects(kDistanceBins.size() - 1),
        distance_found(kDistanceBins.size() - 1),
        center_error(kDistanceBins.size() - 1),
        center_relative(kDistanceBins.size() - 1),
        free_error(kFreeDistanceBins.size() - 1) {}
};

namespace {

// Highest score first, then the most pixels (oracle and noisy have no scores).
std::vector<size_t> score_order(const std::vector<Detection>& predicted) {
  std::vector<size_t> order(predicted.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const Detection &x = predicted[a], &y = predicted[b];
    return x.score != y.score ? x.score > y.score : x.pixels > y.pixels;
  });
  return order;
}

// Tallies one frame's predictions against its labels (match_frame).
void tally_frame(const std::vector<Detection>& truth, const std::vector<Detection>& predicted,
                 int min_pixels, long sequence, DetectionTally::Counts& t) {
  const FrameMatch fm = match_frame(truth, predicted);
  std::vector<bool> taken(truth.size(), false);
  for (size_t i : score_order(predicted)) {
    const Detection& p = predicted[i];
    const int best = fm.label_of[i];
    if (best >= 0 && truth[size_t(best)].pixels < min_pixels) continue;  // an ignored object
    const bool hit = best >= 0;
    t.predictions[p.category].push_back({p.score, double(p.pixels), hit});
    if (!hit) {
      ++t.false_positives;
      continue;
    }
    taken[size_t(best)] = true;
    t.true_positive_iou.push_back(fm.iou_of[i]);
    const Detection& g = truth[size_t(best)];
    if (int b = bin_of(kDistanceBins, g.distance_m); b >= 0) {
      const double err = (p.box3d.center - g.box3d.center).norm();
      t.center_error[size_t(b)].push_back(err);
      t.center_relative[size_t(b)].push_back(err / std::max(g.distance_m, 0.1));
    }
  }
  std::map<uint32_t, bool> missed_now;
  for (size_t g = 0; g < truth.size(); ++g) {
    const Detection& d = truth[g];
    if (d.pixels < min_pixels) continue;
    ++t.ground_truth[d.category];
    const bool found = taken[g];
    if (sequence >= 0) {
      missed_now[d.instance_id] = !found;
      if (auto it = t.missed_before.find(d.instance_id);
          sequence == t.sequence && it != t.missed_before.end()) {
        ++t.pairs;
        t.missed_first += it->second;
        t.missed_both += it->second && !found;
      }
    }
    if (int b = bin_of(kPixelBins, double(d.pixels)); b >= 0) {
      ++t.pixel_objects[size_t(b)];
      t.pixel_found[size_t(b)] += found;
    }
    if (int b = bin_of(kDistanceBins, d.distance_m); b >= 0) {
      ++t.distance_objects[size_t(b)];
      t.distance_found[size_t(b)] += found;
    }
  }
  t.sequence = sequence;
  t.missed_before = std::move(missed_now);
}

// All-point interpolated average precision (PASCAL VOC 2010 on).
double average_precision(std::vector<Scored> predictions, long positives) {
  if (positives == 0) return 0;
  std::stable_sort(predictions.begin(), predictions.end(), [](const Scored& a, const Scored& b) {
    return a.score != b.score ? a.score > b.score : a.pixels > b.pixels;
  });
  std::vector<double> precision, recall;
  long tp = 0, fp = 0;
  for (const Scored& s : predictions) {
    (s.true_positive ? tp : fp)++;
    precision.push_back(double(tp) / double(tp + fp));
    recall.push_back(double(tp) / double(positives));
  }
  for (size_t i = precision.size(); i-- > 1;)
    precision[i - 1] = std::max(precision[i - 1], precision[i]);
  double ap = 0, last_recall = 0;
  for (size_t i = 0; i < precision.size(); ++i) {
    ap += (recall[i] - last_recall) * precision[i];
    last_recall = recall[i];
  }
  return ap;
}

Json counts_json(const DetectionTally::Counts& t, long frames) {
  Json ap = Json::object();
  double sum = 0;
  long objects = 0, found = 0;
  for (size_t b = 0; b < t.pixel_objects.size(); ++b)
    objects += t.pixel_objects[b], found += t.pixel_found[b];
  for (const auto& [category, positives] : t.ground_truth) {
    const auto it = t.predictions.find(category);
    const double a = average_precision(
        it == t.predictions.end() ? std::vector<Scored>{} : it->second, positives);
    ap[category] = a;
    sum += a;
  }
  auto recall_bins = [](const std::vector<double>& edges, const std::vector<long>& objects,
                        const std::vector<long>& found) {
    Json out = Json::array();
    for (size_t b = 0; b + 1 < edges.size(); ++b)
      out.push_back({{"from", edges[b]},
                     {"to", edge(edges[b + 1])},
                     {"objects", objects[b]},
                     {"recall", objects[b] ? double(found[b]) / double(objects[b]) : 0.0}});
    return out;
  };
  Json centre = Json::array(), free = Json::array();
  for (size_t b = 0; b + 1 < kDistanceBins.size(); ++b)
    centre.push_back({{"from", kDistanceBins[b]},
                      {"to", edge(kDistanceBins[b + 1])},
                      {"matches", t.center_error[b].size()},
                      {"median_m", median(t.center_error[b])},
                      {"median_relative", median(t.center_relative[b])}});
  for (size_t b = 0; b + 1 < kFreeDistanceBins.size(); ++b)
    free.push_back({{"from", kFreeDistanceBins[b]},
                    {"to", edge(kFreeDistanceBins[b + 1])},
                    {"bins", t.free_error[b].size()},
                    {"median_m", median(t.free_error[b])}});
  return {
      {"mean_ap50", t.ground_truth.empty() ? 0.0 : sum / double(t.ground_truth.size())},
      {"categories", t.ground_truth.size()},
      {"ap50", ap},
      {"recall_by_pixels", recall_bins(kPixelBins, t.pixel_objects, t.pixel_found)},
      {"recall_by_distance_m", recall_bins(kDistanceBins, t.distance_objects, t.distance_found)},
      {"false_positives_per_frame", frames ? double(t.false_positives) / double(frames) : 0.0},
      {"objects", objects},
      {"true_positives", found},
      {"false_positives", t.false_positives},
      {"true_positive_iou_median", median(t.true_positive_iou)},
      {"consecutive_misses",
       {{"pairs", t.pairs},
        {"miss_rate", t.pairs ? double(t.missed_first) / double(t.pairs) : 0.0},
        {"miss_after_miss",
         t.missed_first ? double(t.missed_both) / double(t.missed_first) : 0.0}}},
      {"center_error_by_distance_m", centre},
      {"free_space_error_by_distance_m", free}};
}

}  // namespace

FrameMatch match_frame(const std::vector<Detection>& truth,
                       const std::vector<Detection>& predicted) {
  FrameMatch m;
  m.label_of.assign(predicted.size(), -1);
  m.iou_of.assign(predicted.size(), 0.0);
  m.found.assign(truth.size(), false);
  for (size_t i : score_order(predicted)) {
    const Detection& p = predicted[i];
    int best = -1;
    double best_iou = 0.5;
    for (size_t g = 0; g < truth.size(); ++g) {
      if (m.found[g] || truth[g].category != p.category) continue;
      const double overlap = iou(p.box, truth[g].box);
      if (overlap >= best_iou) best_iou = overlap, best = int(g);
    }
    if (best < 0) continue;
    m.found[size_t(best)] = true;
    m.label_of[i] = best;
    m.iou_of[i] = best_iou;
  }
  return m;
}

std::vector<TruthItem> truth_items(const std::vector<Detection>& truth,
                                   const std::vector<Detection>& predicted, int min_pixels) {
  const FrameMatch m = match_frame(truth, predicted);
  std::vector<TruthItem> out;
  for (size_t i = 0; i < predicted.size(); ++i) {
    const int g = m.label_of[i];
    if (g >= 0 && truth[size_t(g)].pixels < min_pixels) continue;
    TruthItem item;
    item.kind = g >= 0 ? TruthItem::Kind::TruePositive : TruthItem::Kind::FalsePositive;
    item.category = predicted[i].category;
    item.box = predicted[i].box;
    item.iou = m.iou_of[i];
    item.detection = int(i);
    if (g >= 0) item.pixels = truth[size_t(g)].pixels;
    out.push_back(std::move(item));
  }
  for (size_t g = 0; g < truth.size(); ++g) {
    if (m.found[g] || truth[g].pixels < min_pixels) continue;
    TruthItem item;
    item.category = truth[g].category;
    item.box = truth[g].box;
    item.pixels = truth[g].pixels;
    out.push_back(std::move(item));
  }
  return out;
}

std::vector<TruthItem> step_truth_items(const Frame& frame,
                                        const std::vector<InstanceLabel>& labels, const Pose& pose,
                                        const std::vector<Detection>& predicted, int min_pixels) {
  Observation obs;
  obs.pose = pose;
  obs.frame = std::shared_ptr<const Frame>(&frame, [](const Frame*) {});  // borrowed
  obs.labels = labels;
  return truth_items(oracle_detections(obs), predicted, min_pixels);
}

std::string truth_label(const TruthItem& item) {
  char text[96];
  if (item.kind == TruthItem::Kind::TruePositive)
    std::snprintf(text, sizeof text, "TP %s IoU %.2f", item.category.c_str(), item.iou);
  else
    std::snprintf(text, sizeof text, "%s %s", item.kind == TruthItem::Kind::Miss ? "miss" : "FP",
                  item.category.c_str());
  return text;
}

const char* truth_kind_name(TruthItem::Kind k) {
  switch (k) {
    case TruthItem::Kind::TruePositive:
      return "true_positive";
    case TruthItem::Kind::FalsePositive:
      return "false_positive";
    case TruthItem::Kind::Miss:
      return "miss";
  }
  return "miss";
}

DetectionTally::DetectionTally(int min_pixels) : counts_(std::make_unique<Counts>()) {
  counts_->min_pixels = min_pixels;
}
DetectionTally::~DetectionTally() = default;
DetectionTally::DetectionTally(DetectionTally&&) noexcept = default;
DetectionTally& DetectionTally::operator=(DetectionTally&&) noexcept = default;

void DetectionTally::add_frame(const std::vector<Detection>& truth,
                               std::vector<Detection> predicted,
                               const std::vector<float>& free_truth_m,
                               const std::vector<float>& free_predicted_m, long sequence) {
  tally_frame(truth, std::move(predicted), counts_->min_pixels, sequence, *counts_);
  for (size_t b = 0; b < free_truth_m.size(); ++b) {
    const int bin = bin_of(kFreeDistanceBins, free_truth_m[b]);
    if (bin < 0) continue;
    // Without a prediction the free floor is the truth itself (modes that read exact depth).
    const double predicted_m = b < free_predicted_m.size() ? free_predicted_m[b] : free_truth_m[b];
    counts_->free_error[size_t(bin)].push_back(std::abs(predicted_m - free_truth_m[b]));
  }
  ++counts_->frames;
}

int DetectionTally::frames() const {
  return counts_->frames;
}

Json DetectionTally::json() const {
  return counts_json(*counts_, counts_->frames);
}

}  // namespace cogddn::core
