#include "studio/instance_pick.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cogddn::studio {

namespace {

const core::InstanceLabel* label_of(const std::vector<core::InstanceLabel>& labels, uint32_t id) {
  for (const core::InstanceLabel& l : labels)
    if (l.id == id) return &l;
  return nullptr;
}

bool inside(const core::Frame& f, int x, int y) {
  return x >= 0 && y >= 0 && x < f.width && y < f.height && f.ids.size() == f.pixel_count();
}

}  // namespace

std::optional<core::PixelBox> object_box_at(const core::Frame& frame,
                                            const std::vector<core::InstanceLabel>& labels, int x,
                                            int y) {
  if (!inside(frame, x, y)) return std::nullopt;
  const uint32_t id = frame.ids[size_t(y) * frame.width + x];
  const core::InstanceLabel* label = label_of(labels, id);
  if (id == 0 || !label || label->kind != core::InstanceKind::Object) return std::nullopt;
  core::PixelBox box{frame.width, frame.height, 0, 0};
  for (int row = 0; row < frame.height; ++row)
    for (int col = 0; col < frame.width; ++col)
      if (frame.ids[size_t(row) * frame.width + col] == id) {
        box.x0 = std::min(box.x0, col);
        box.y0 = std::min(box.y0, row);
        box.x1 = std::max(box.x1, col + 1);
        box.y1 = std::max(box.y1, row + 1);
      }
  return box;
}

std::string describe_pixel(const core::Frame& frame, const std::vector<core::InstanceLabel>& labels,
                           int x, int y) {
  if (!inside(frame, x, y)) return "";
  const size_t i = size_t(y) * frame.width + x;
  const core::InstanceLabel* label = label_of(labels, frame.ids[i]);
  std::string what = label ? label->category : "nothing";
  if (label && !label->object_id.empty()) what += " (" + label->object_id + ")";
  if (i < frame.depth_m.size() && std::isfinite(frame.depth_m[i])) {
    char depth[32];
    std::snprintf(depth, sizeof depth, ", %.2f m", frame.depth_m[i]);
    what += depth;
  }
  return what;
}

}  // namespace cogddn::studio
