#include "sim/perception_data/perception_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "core/common/rng.h"
#include "core/perception/detection_metrics.h"
#include "core/perception/perception.h"
#include "core/perception/perception_rates.h"
#include "sim/perception_data/frame_labels.h"

namespace cogddn::sim {

core::Result<core::Json> evaluate_perception(const PerceptionEvalSpec& spec) {
  if (spec.modes.empty()) return core::Error{"modes", "name at least one perception mode"};
  std::vector<std::optional<core::Perception>> modes;
  std::vector<std::optional<core::LearnedDetector>> detectors;
  for (const EvalMode& m : spec.modes) {
    modes.emplace_back();
    detectors.emplace_back();
    if (m.detector) {
      detectors.back().emplace(m.detector);
      continue;
    }
    auto made = core::Perception::create(m.spec);
    if (!made) return made.error().within(m.name);
    modes.back().emplace(std::move(made).value());
  }
  std::vector<core::DetectionTally> tallies, operating;
  for (size_t m = 0; m < modes.size(); ++m) {
    tallies.emplace_back(spec.min_pixels);
    operating.emplace_back(spec.min_pixels);
  }
  long frames = 0;
  std::set<std::string> houses;
  auto walked = walk_frames(
      spec.frames,
      [&](const core::Observation& obs, uint64_t, const std::string& ref,
          int walk) -> core::Status {
        const FrameLabels truth = label_frame(obs);
        for (size_t m = 0; m < modes.size(); ++m) {
          const uint64_t key = core::derive_seed(spec.frames.seed, uint64_t(frames));
          // a walk is one sequence: noisy's misses persist along it as along an episode
          const uint64_t sequence = core::derive_seed(spec.frames.seed, 1u << 31 | uint64_t(walk));
          if (detectors[m]) {
            // AP from every detection down to a low score; recall, false positives and 3D
            // errors at the model's operating point, the detections the agent acts on.
            core::DecodedFrame d =
                detectors[m]->detect(*obs.frame, obs.pose.horizon_deg, core::kApScoreFloor);
            const double threshold = detectors[m]->model().score_threshold;
            std::vector<core::Detection> kept;
            for (const core::Detection& det : d.detections)
              if (det.score >= threshold) kept.push_back(det);
            tallies[m].add_frame(truth.objects, std::move(d.detections), truth.free_floor_m,
                                 d.free_m, walk);
            operating[m].add_frame(truth.objects, std::move(kept), truth.free_floor_m, d.free_m,
                                   walk);
            continue;
          }
          // Both built-in modes take free space from exact depth, as the labels do: no error.
          tallies[m].add_frame(truth.objects, modes[m]->perceive(obs, key, sequence).detections,
                               truth.free_floor_m, {}, walk);
        }
        houses.insert(ref);
        ++frames;
        return core::Ok{};
      });
  if (!walked) return walked.error();
  core::Json out = {
      {"frames", frames},
      {"houses", houses.size()},
      {"scenes", spec.scenes.empty() ? "gen:" + std::to_string(spec.frames.first_seed) + "-" +
                                           std::to_string(spec.frames.last_seed)
                                     : spec.scenes},
      {"seed", spec.frames.seed},
      {"image_px", spec.frames.image_px},
      {"min_pixels", spec.min_pixels},
      {"modes", core::Json::object()}};
  for (size_t m = 0; m < modes.size(); ++m) {
    core::Json figures = tallies[m].json();
    if (detectors[m]) {
      core::Json all = std::move(figures);
      figures = operating[m].json();
      for (const char* key : {"mean_ap50", "categories", "ap50"}) figures[key] = all[key];
      figures["score_threshold"] = detectors[m]->model().score_threshold;
    } else if (spec.modes[m].spec.mode == core::PerceptionSpec::Mode::Noisy) {
      figures["rates"] = core::perception_rates_to_json(spec.modes[m].spec);
    }
    out["modes"][spec.modes[m].name] = std::move(figures);
  }
  out["mean_ap50"] = out["modes"][spec.modes.front().name]["mean_ap50"];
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
    const core::Json& runs = m["consecutive_misses"];
    md += "\n\n2D IoU of true positives (median): " + num(m["true_positive_iou_median"], "%.3f") +
          ". An object missed in one frame of a walk is missed in the next " +
          pct(runs["miss_after_miss"]) + " % of the time (misses overall " +
          pct(runs["miss_rate"]) + " %, " + std::to_string(runs["pairs"].get<long>()) +
          " pairs of consecutive frames).";
    md += "\n\nFree-space error (median): ";
    for (const core::Json& b : m["free_space_error_by_distance_m"])
      md += range(b) + " m " + num(b["median_m"], "%.3f") + " m; ";
    md += "\n";
  }
  return md;
}

}  // namespace cogddn::sim
