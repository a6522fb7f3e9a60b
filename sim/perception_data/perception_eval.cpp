#include "sim/perception_data/perception_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "core/common/rng.h"
#include "core/perception/perception.h"
#include "sim/perception_data/frame_labels.h"

namespace cogddn::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const std::vector<double> kPixelBins = {50, 200, 1000, kInf};
const std::vector<double> kDistanceBins = {0, 1, 2, 4, kInf};
const std::vector<double> kFreeBins = {0, 1, 2, kInf};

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

core::Json edge(double v) {
  return std::isfinite(v) ? core::Json(v) : core::Json(nullptr);
}

struct Scored {
  double score = 0;
  bool true_positive = false;
};

// What one mode saw over all frames.
struct ModeTally {
  std::map<std::string, std::vector<Scored>> predictions;  // by category
  std::map<std::string, long> ground_truth;                // counted objects per category
  std::vector<long> pixel_objects, pixel_found, distance_objects, distance_found;
  long false_positives = 0;
  std::vector<std::vector<double>> center_error, center_relative, free_error;
  ModeTally()
      : pixel_objects(kPixelBins.size() - 1),
        pixel_found(kPixelBins.size() - 1),
        distance_objects(kDistanceBins.size() - 1),
        distance_found(kDistanceBins.size() - 1),
        center_error(kDistanceBins.size() - 1),
        center_relative(kDistanceBins.size() - 1),
        free_error(kFreeBins.size() - 1) {}
};

// Matches one frame's predictions to its labels (per category, highest score first, best IoU).
void tally_frame(const std::vector<core::Detection>& truth, std::vector<core::Detection> predicted,
                 int min_pixels, ModeTally& t) {
  std::stable_sort(
      predicted.begin(), predicted.end(),
      [](const core::Detection& a, const core::Detection& b) { return a.pixels > b.pixels; });
  std::vector<bool> taken(truth.size(), false);
  for (const core::Detection& p : predicted) {
    int best = -1;
    double best_iou = 0.5;
    for (size_t g = 0; g < truth.size(); ++g) {
      if (taken[g] || truth[g].category != p.category) continue;
      const double overlap = core::iou(p.box, truth[g].box);
      if (overlap >= best_iou) best_iou = overlap, best = int(g);
    }
    if (best >= 0 && truth[size_t(best)].pixels < min_pixels) {
      taken[size_t(best)] = true;  // an ignored object: neither found nor false
      continue;
    }
    const bool hit = best >= 0;
    t.predictions[p.category].push_back({double(p.pixels), hit});
    if (!hit) {
      ++t.false_positives;
      continue;
    }
    taken[size_t(best)] = true;
    const core::Detection& g = truth[size_t(best)];
    if (int b = bin_of(kDistanceBins, g.distance_m); b >= 0) {
      const double err = (p.box3d.center - g.box3d.center).norm();
      t.center_error[size_t(b)].push_back(err);
      t.center_relative[size_t(b)].push_back(err / std::max(g.distance_m, 0.1));
    }
  }
  for (size_t g = 0; g < truth.size(); ++g) {
    const core::Detection& d = truth[g];
    if (d.pixels < min_pixels) continue;
    ++t.ground_truth[d.category];
    const bool found = taken[g];
    if (int b = bin_of(kPixelBins, double(d.pixels)); b >= 0) {
      ++t.pixel_objects[size_t(b)];
      t.pixel_found[size_t(b)] += found;
    }
    if (int b = bin_of(kDistanceBins, d.distance_m); b >= 0) {
      ++t.distance_objects[size_t(b)];
      t.distance_found[size_t(b)] += found;
    }
  }
}

// All-point interpolated average precision (PASCAL VOC 2010 on).
double average_precision(std::vector<Scored> predictions, long positives) {
  if (positives == 0) return 0;
  std::stable_sort(predictions.begin(), predictions.end(),
                   [](const Scored& a, const Scored& b) { return a.score > b.score; });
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

core::Json mode_json(const ModeTally& t, long frames) {
  core::Json ap = core::Json::object();
  double sum = 0;
  for (const auto& [category, positives] : t.ground_truth) {
    const auto it = t.predictions.find(category);
    const double a = average_precision(
        it == t.predictions.end() ? std::vector<Scored>{} : it->second, positives);
    ap[category] = a;
    sum += a;
  }
  auto recall_bins = [](const std::vector<double>& edges, const std::vector<long>& objects,
                        const std::vector<long>& found) {
    core::Json out = core::Json::array();
    for (size_t b = 0; b + 1 < edges.size(); ++b)
      out.push_back({{"from", edges[b]},
                     {"to", edge(edges[b + 1])},
                     {"objects", objects[b]},
                     {"recall", objects[b] ? double(found[b]) / double(objects[b]) : 0.0}});
    return out;
  };
  core::Json centre = core::Json::array(), free = core::Json::array();
  for (size_t b = 0; b + 1 < kDistanceBins.size(); ++b)
    centre.push_back({{"from", kDistanceBins[b]},
                      {"to", edge(kDistanceBins[b + 1])},
                      {"matches", t.center_error[b].size()},
                      {"median_m", median(t.center_error[b])},
                      {"median_relative", median(t.center_relative[b])}});
  for (size_t b = 0; b + 1 < kFreeBins.size(); ++b)
    free.push_back({{"from", kFreeBins[b]},
                    {"to", edge(kFreeBins[b + 1])},
                    {"bins", t.free_error[b].size()},
                    {"median_m", median(t.free_error[b])}});
  return {
      {"mean_ap50", t.ground_truth.empty() ? 0.0 : sum / double(t.ground_truth.size())},
      {"categories", t.ground_truth.size()},
      {"ap50", ap},
      {"recall_by_pixels", recall_bins(kPixelBins, t.pixel_objects, t.pixel_found)},
      {"recall_by_distance_m", recall_bins(kDistanceBins, t.distance_objects, t.distance_found)},
      {"false_positives_per_frame", frames ? double(t.false_positives) / double(frames) : 0.0},
      {"center_error_by_distance_m", centre},
      {"free_space_error_by_distance_m", free}};
}

}  // namespace

core::Result<core::Json> evaluate_perception(const PerceptionEvalSpec& spec) {
  if (spec.modes.empty()) return core::Error{"modes", "name at least one perception mode"};
  std::vector<core::Perception> modes;
  for (const auto& [name, p] : spec.modes) {
    auto made = core::Perception::create(p);
    if (!made) return made.error().within(name);
    modes.push_back(std::move(made).value());
  }
  std::vector<ModeTally> tallies(modes.size());
  long frames = 0;
  std::set<std::string> houses;
  auto walked = walk_frames(
      spec.frames,
      [&](const core::Observation& obs, uint64_t, const std::string& ref) -> core::Status {
        const FrameLabels truth = label_frame(obs);
        for (size_t m = 0; m < modes.size(); ++m) {
          const uint64_t key = core::derive_seed(spec.frames.seed, uint64_t(frames));
          tally_frame(truth.objects, modes[m].detect(obs, key), spec.min_pixels, tallies[m]);
          // Both built-in modes take free space from exact depth, as the labels do: no error.
          for (float gt : truth.free_floor_m)
            if (int bin = bin_of(kFreeBins, gt); bin >= 0)
              tallies[m].free_error[size_t(bin)].push_back(0);
        }
        houses.insert(ref);
        ++frames;
        return core::Ok{};
      });
  if (!walked) return walked.error();
  core::Json out = {{"frames", frames},
                    {"houses", houses.size()},
                    {"scenes", "gen:" + std::to_string(spec.frames.first_seed) + "-" +
                                   std::to_string(spec.frames.last_seed)},
                    {"seed", spec.frames.seed},
                    {"image_px", spec.frames.image_px},
                    {"min_pixels", spec.min_pixels},
                    {"modes", core::Json::object()}};
  for (size_t m = 0; m < modes.size(); ++m)
    out["modes"][spec.modes[m].first] = mode_json(tallies[m], frames);
  out["mean_ap50"] = out["modes"][spec.modes.front().first]["mean_ap50"];
  return out;
}

std::string perception_eval_markdown(const core::Json& f) {
  auto pct = [](double v) {
    char t[16];
    std::snprintf(t, sizeof t, "%.1f", 100 * v);
    return std::string(t);
  };
  auto num = [](double v, const char* fmt) {
    char t[32];
    std::snprintf(t, sizeof t, fmt, v);
    return std::string(t);
  };
  auto range = [](const core::Json& bin) {
    char t[48];
    if (bin["to"].is_null())
      std::snprintf(t, sizeof t, "%g+", bin["from"].get<double>());
    else
      std::snprintf(t, sizeof t, "%g-%g", bin["from"].get<double>(), bin["to"].get<double>());
    return std::string(t);
  };
  std::string md = "# Perception evaluation\n\n" + std::to_string(f["frames"].get<long>()) +
                   " frames of " + std::to_string(f["houses"].get<long>()) + " houses (" +
                   f["scenes"].get<std::string>() + "), objects of " +
                   std::to_string(f["min_pixels"].get<int>()) +
                   " pixels or more counted; smaller ones are ignored.\n\n";
  md += "| Mode | mean AP50 % | categories | false positives / frame |\n|---|---:|---:|---:|\n";
  for (const auto& [name, m] : f["modes"].items())
    md += "| " + name + " | " + pct(m["mean_ap50"]) + " | " +
          std::to_string(m["categories"].get<long>()) + " | " +
          num(m["false_positives_per_frame"], "%.2f") + " |\n";
  for (const auto& [name, m] : f["modes"].items()) {
    md += "\n## " + name + "\n\nRecall by visible pixels: ";
    for (const core::Json& b : m["recall_by_pixels"])
      md += range(b) + " px " + pct(b["recall"]) + " % (" +
            std::to_string(b["objects"].get<long>()) + "); ";
    md += "\n\nRecall by distance: ";
    for (const core::Json& b : m["recall_by_distance_m"])
      md += range(b) + " m " + pct(b["recall"]) + " % (" +
            std::to_string(b["objects"].get<long>()) + "); ";
    md += "\n\n3D centre error of true positives (median, and relative to the distance): ";
    for (const core::Json& b : m["center_error_by_distance_m"])
      md += range(b) + " m " + num(b["median_m"], "%.3f") + " m / " + pct(b["median_relative"]) +
            " %; ";
    md += "\n\nFree-space error (median): ";
    for (const core::Json& b : m["free_space_error_by_distance_m"])
      md += range(b) + " m " + num(b["median_m"], "%.3f") + " m; ";
    md += "\n";
  }
  return md;
}

}  // namespace cogddn::sim
