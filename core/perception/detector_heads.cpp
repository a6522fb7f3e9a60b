#include "core/perception/detector_heads.h"

#include <algorithm>
#include <cmath>

#include "core/perception/box_fit.h"

namespace cogddn::core {

namespace {

float sigmoid(float x) {
  return 1.0f / (1.0f + std::exp(-x));
}

// Level camera frame -> camera frame (undo the pitch) and back.
Vec3 level_to_camera(Vec3 p, double horizon_deg) {
  const double t = deg_to_rad(horizon_deg), c = std::cos(t), s = std::sin(t);
  return {p.x, p.y * c + p.z * s, -p.y * s + p.z * c};
}
Vec3 camera_to_level(Vec3 p, double horizon_deg) {
  const double t = deg_to_rad(horizon_deg), c = std::cos(t), s = std::sin(t);
  return {p.x, p.y * c - p.z * s, p.y * s + p.z * c};
}

}  // namespace

double NetCamera::focal_px() const {
  return (input_px / 2.0) / std::tan(deg_to_rad(fov_deg) / 2.0);
}

HeadTargets encode_targets(const DetectorNetSpec& net, const NetCamera& camera,
                           const std::vector<ObjectTarget>& objects,
                           const std::vector<float>& free_floor_m) {
  const int g = net.grid(), cells = g * g;
  const double stride = net.stride(), f = camera.focal_px(), half = camera.input_px / 2.0;
  HeadTargets t;
  t.heatmap.assign(size_t(net.classes) * cells, 0.0f);
  t.regression.assign(size_t(kRegressionChannels) * cells, 0.0f);
  t.mask.assign(size_t(cells), 0.0f);
  t.free.assign(kFreeBins, 1.0f);
  for (size_t b = 0; b < free_floor_m.size() && b < size_t(kFreeBins); ++b)
    t.free[b] = float(std::clamp(free_floor_m[b] / kFreeMaxM, 0.0, 1.0));

  // The largest object writes its centre cell last, so it owns a shared cell.
  std::vector<const ObjectTarget*> order;
  for (const ObjectTarget& o : objects)
    if (o.pixels >= kMinTrainPixels && !o.box.empty() && o.category >= 0 &&
        o.category < net.classes)
      order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const ObjectTarget* a, const ObjectTarget* b) {
    return a->box.area() < b->box.area();
  });

  for (const ObjectTarget* o : order) {
    const double cx = (o->box.x0 + o->box.x1) / 2.0 / stride;
    const double cy = (o->box.y0 + o->box.y1) / 2.0 / stride;
    const double w = (o->box.x1 - o->box.x0) / stride, h = (o->box.y1 - o->box.y0) / stride;
    const int ix = std::clamp(int(cx), 0, g - 1), iy = std::clamp(int(cy), 0, g - 1);
    // Gaussian around the centre cell; its spread follows the box (CenterNet's idea).
    const double sx = std::max(0.4, w / 6.0), sy = std::max(0.4, h / 6.0);
    float* heat = t.heatmap.data() + size_t(o->category) * cells;
    const int rx = int(std::ceil(3 * sx)), ry = int(std::ceil(3 * sy));
    for (int y = std::max(0, iy - ry); y <= std::min(g - 1, iy + ry); ++y)
      for (int x = std::max(0, ix - rx); x <= std::min(g - 1, ix + rx); ++x) {
        const double dx = x - ix, dy = y - iy;
        const float v = float(std::exp(-(dx * dx / (2 * sx * sx) + dy * dy / (2 * sy * sy))));
        heat[y * g + x] = std::max(heat[y * g + x], v);
      }

    const Vec3 cam = level_to_camera(o->box3d.center, camera.horizon_deg);
    const double z = std::max(0.05, cam.z);
    const double u = f * cam.x / z + half, v = -f * cam.y / z + half;
    const float values[kRegressionChannels] = {
        float(std::log(std::max(w, 0.05))),
        float(std::log(std::max(h, 0.05))),
        float(cx - ix),
        float(cy - iy),
        float(std::log(z)),
        float(u / stride - cx),
        float(v / stride - cy),
        float(std::log(std::max(o->box3d.size.x, 0.01))),
        float(std::log(std::max(o->box3d.size.y, 0.01))),
        float(std::log(std::max(o->box3d.size.z, 0.01))),
        float(std::sin(deg_to_rad(4 * o->box3d.yaw_deg))),
        float(std::cos(deg_to_rad(4 * o->box3d.yaw_deg))),
    };
    const size_t cell = size_t(iy) * g + ix;
    if (t.mask[cell] == 0) ++t.objects;
    t.mask[cell] = 1;
    for (int c = 0; c < kRegressionChannels; ++c)
      t.regression[size_t(c) * cells + cell] = values[c];
  }
  return t;
}

DecodedFrame decode_heads(const DetectorNetSpec& net, const NetCamera& camera,
                          const HeadOutputs& heads, const std::vector<std::string>& categories,
                          const DecodeOptions& options) {
  const int g = net.grid(), cells = g * g;
  const double stride = net.stride(), f = camera.focal_px(), half = camera.input_px / 2.0;
  DecodedFrame out;
  for (int b = 0; b < kFreeBins; ++b)
    out.free_m.push_back(float(sigmoid(heads.free[b]) * kFreeMaxM));

  // Peaks: cells no weaker than their 8 neighbours in the same channel (CenterNet's max-pool
  // suppression), above the threshold. Compared as logits: sigmoid is monotonic.
  const float threshold_logit =
      float(std::log(options.score_threshold / (1.0 - options.score_threshold)));
  struct Peak {
    float logit;
    int category, cell;
  };
  std::vector<Peak> peaks;
  const int classes = std::min<int>(net.classes, int(categories.size()));
  for (int c = 0; c < classes; ++c) {
    const float* heat = heads.heatmap + size_t(c) * cells;
    for (int y = 0; y < g; ++y)
      for (int x = 0; x < g; ++x) {
        const float v = heat[y * g + x];
        if (v < threshold_logit) continue;
        bool peak = true;
        for (int ny = std::max(0, y - 1); peak && ny <= std::min(g - 1, y + 1); ++ny)
          for (int nx = std::max(0, x - 1); nx <= std::min(g - 1, x + 1); ++nx)
            if (heat[ny * g + nx] > v) {
              peak = false;
              break;
            }
        if (peak) peaks.push_back({v, c, y * g + x});
      }
  }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.logit != b.logit ? a.logit > b.logit : a.cell < b.cell;
  });

  const double sx = double(options.frame_width) / camera.input_px;
  const double sy = double(options.frame_height) / camera.input_px;
  for (const Peak& p : peaks) {
    if (int(out.detections.size()) >= options.max_detections) break;
    auto reg = [&](int channel) {
      return double(heads.regression[size_t(channel) * cells + p.cell]);
    };
    const int ix = p.cell % g, iy = p.cell / g;
    const double cx = ix + reg(kRegOffsetX), cy = iy + reg(kRegOffsetY);
    const double w = std::exp(std::clamp(reg(kRegLogWidth), -4.0, 4.0));
    const double h = std::exp(std::clamp(reg(kRegLogHeight), -4.0, 4.0));
    Detection d;
    d.category = categories[size_t(p.category)];
    d.score = sigmoid(p.logit);
    d.box = {std::clamp(int(std::lround((cx - w / 2) * stride * sx)), 0, options.frame_width),
             std::clamp(int(std::lround((cy - h / 2) * stride * sy)), 0, options.frame_height),
             std::clamp(int(std::lround((cx + w / 2) * stride * sx)), 0, options.frame_width),
             std::clamp(int(std::lround((cy + h / 2) * stride * sy)), 0, options.frame_height)};
    if (d.box.empty()) continue;
    bool overlapped = false;
    for (const Detection& kept : out.detections)
      if (iou(kept.box, d.box) > options.cross_category_iou) overlapped = true;
    if (overlapped) continue;
    d.pixels = d.box.area();

    const double z = std::exp(std::clamp(reg(kRegLogDepth), -3.0, 3.0));
    const double u = (cx + reg(kRegProjectedDx)) * stride, v = (cy + reg(kRegProjectedDy)) * stride;
    const Vec3 cam{(u - half) * z / f, -(v - half) * z / f, z};
    Box3 box;
    box.center = camera_to_level(cam, camera.horizon_deg);
    box.size = {std::exp(std::clamp(reg(kRegLogSizeX), -5.0, 2.5)),
                std::exp(std::clamp(reg(kRegLogSizeY), -5.0, 2.5)),
                std::exp(std::clamp(reg(kRegLogSizeZ), -5.0, 2.5))};
    box.yaw_deg = rad_to_deg(std::atan2(reg(kRegSin4Yaw), reg(kRegCos4Yaw))) / 4;
    d.box3d = canonical_box(box);
    d.distance_m = horizontal_distance_m(d.box3d.center);
    d.bearing_deg = bearing_deg_of(d.box3d.center);
    out.detections.push_back(std::move(d));
  }
  return out;
}

}  // namespace cogddn::core
