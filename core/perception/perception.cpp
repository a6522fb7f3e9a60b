#include "core/perception/perception.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "core/perception/box_fit.h"
#include "core/perception/camera_frame.h"
#include "core/perception/point_cloud.h"

namespace cogddn::core {

namespace {

bool is_detectable(InstanceKind kind) {
  return kind == InstanceKind::Object || kind == InstanceKind::Door || kind == InstanceKind::Window;
}

const PerceptionSpec& checked(const PerceptionSpec& spec) {
  if (Status s = validate(spec); !s) throw std::invalid_argument(s.error().message());
  return spec;
}

}  // namespace

std::vector<Detection> oracle_detections(const Observation& obs) {
  if (!obs.frame) return {};
  std::vector<const InstanceLabel*> labels;
  for (const InstanceLabel& label : obs.labels)
    if (is_detectable(label.kind) && label.id != 0) labels.push_back(&label);
  std::sort(labels.begin(), labels.end(),
            [](const InstanceLabel* a, const InstanceLabel* b) { return a->id < b->id; });
  labels.erase(
      std::unique(labels.begin(), labels.end(),
                  [](const InstanceLabel* a, const InstanceLabel* b) { return a->id == b->id; }),
      labels.end());
  std::vector<uint32_t> ids;
  ids.reserve(labels.size());
  for (const InstanceLabel* label : labels) ids.push_back(label->id);

  std::vector<Detection> detections;
  for (InstanceCloud& cloud : instance_clouds(*obs.frame, obs.pose.horizon_deg, ids)) {
    if (cloud.points.empty()) continue;  // no depth anywhere on it: nowhere to put a box
    const auto label = std::lower_bound(ids.begin(), ids.end(), cloud.id) - ids.begin();
    Detection d;
    d.instance_id = cloud.id;
    d.category = labels[size_t(label)]->category;
    d.box = cloud.box;
    d.pixels = cloud.pixels;
    d.box3d = fit_instance_box(cloud.points);
    d.distance_m = horizontal_distance_m(d.box3d.center);
    d.bearing_deg = bearing_deg_of(d.box3d.center);
    detections.push_back(std::move(d));
  }
  return detections;
}

Result<std::shared_ptr<const DetectorModel>> shared_detector_model(const std::string& dir) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const DetectorModel>> loaded;
  const std::string key = dir.empty() ? builtin_detector_dir() : dir;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded.find(key); it != loaded.end()) return it->second;
  auto model = load_detector_model(key);
  if (!model) return model.error();
  loaded[key] = model.value();
  return model.value();
}

Perception::Perception(PerceptionSpec spec, const CategoryTable& table)
    : spec_(checked(spec)), noise_(spec_, table) {
  if (spec_.mode != PerceptionSpec::Mode::Learned) return;
  auto model = shared_detector_model(spec_.detector_dir);
  if (!model) throw std::invalid_argument(model.error().message());
  learned_ = std::make_shared<LearnedDetector>(model.value());
}

Result<Perception> Perception::create(PerceptionSpec spec, const CategoryTable& table) {
  if (Status s = validate(spec); !s) return s.error();
  if (spec.mode == PerceptionSpec::Mode::Learned)
    if (auto model = shared_detector_model(spec.detector_dir); !model)
      return model.error().within("perception.detector");
  return Perception(spec, table);
}

std::vector<Detection> Perception::detect(const Observation& obs, uint64_t frame_key) const {
  return perceive(obs, frame_key).detections;
}

namespace {

// rgbd: the detector's box placed at the median depth of the middle half of the box (the
// object's own pixels dominate there), seen through the box centre; the network's size and
// yaw are kept. Without depth in the box, the network's 3D stays.
void place_by_depth(Detection& d, const Frame& frame, const LevelRays& rays) {
  const int w = d.box.x1 - d.box.x0, h = d.box.y1 - d.box.y0;
  std::vector<float> depths;
  for (int v = d.box.y0 + h / 4; v < d.box.y1 - h / 4; ++v)
    for (int u = d.box.x0 + w / 4; u < d.box.x1 - w / 4; ++u) {
      const float z = frame.depth_m[size_t(v) * frame.width + u];
      if (std::isfinite(z) && z > 0) depths.push_back(z);
    }
  if (depths.empty()) return;
  std::nth_element(depths.begin(), depths.begin() + long(depths.size() / 2), depths.end());
  const double z = depths[depths.size() / 2];
  const int u = std::clamp((d.box.x0 + d.box.x1) / 2, 0, frame.width - 1);
  const int v = std::clamp((d.box.y0 + d.box.y1) / 2, 0, frame.height - 1);
  d.box3d.center = rays.point(u, v, z);
  d.distance_m = horizontal_distance_m(d.box3d.center);
  d.bearing_deg = bearing_deg_of(d.box3d.center);
}

// The network's free floor as the profile the reasoners read; the corridor ahead is the
// nearest of the bins within 10 degrees of straight ahead, projected on the heading.
FreeSpaceProfile profile_of(const std::vector<float>& free_m, double half_hfov_deg) {
  FreeSpaceProfile p;
  p.free_m = free_m;
  const int bins = int(free_m.size());
  p.ahead_clear_m = float(kFreeMaxM);
  for (int b = 0; b < bins; ++b) {
    const double bearing = -half_hfov_deg + (b + 0.5) * 2 * half_hfov_deg / bins;
    p.bearing_deg.push_back(float(bearing));
    if (std::abs(bearing) <= 10.0 + 1e-9)
      p.ahead_clear_m =
          std::min(p.ahead_clear_m, float(free_m[size_t(b)] * std::cos(deg_to_rad(bearing))));
  }
  return p;
}

}  // namespace

Percept Perception::perceive(const Observation& obs, uint64_t frame_key) const {
  return perceive(obs, frame_key, frame_key);
}

Percept Perception::perceive(const Observation& obs, uint64_t frame_key,
                             uint64_t sequence_key) const {
  Percept out;
  if (spec_.mode != PerceptionSpec::Mode::Learned) {
    std::vector<Detection> exact = oracle_detections(obs);
    if (spec_.mode == PerceptionSpec::Mode::Oracle || !obs.frame)
      out.detections = std::move(exact);
    else
      out.detections = noise_.apply(std::move(exact), *obs.frame, obs.pose.horizon_deg, frame_key,
                                    sequence_key, obs.step);
    return out;
  }
  if (!obs.frame || obs.frame->rgb.empty()) return out;
  const Frame& frame = *obs.frame;
  DecodedFrame decoded = learned_->detect(frame, obs.pose.horizon_deg);
  const LevelRays rays(frame, obs.pose.horizon_deg);
  const bool depth = spec_.modality == PerceptionSpec::Modality::Rgbd &&
                     frame.depth_m.size() == frame.pixel_count();
  if (depth)
    for (Detection& d : decoded.detections) place_by_depth(d, frame, rays);
  else
    out.free_space = profile_of(decoded.free_m, rays.half_hfov_deg());
  out.detections = std::move(decoded.detections);
  return out;
}

}  // namespace cogddn::core
