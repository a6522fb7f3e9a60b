#include "sim/perception_data/frame_labels.h"

#include "core/catalog/category_table.h"
#include "core/perception/free_space.h"
#include "core/perception/perception.h"

namespace cogddn::sim {

FrameLabels label_frame(const core::Observation& obs) {
  FrameLabels out;
  if (!obs.frame) return out;
  out.objects = core::oracle_detections(obs);
  const core::FreeSpaceProfile free = core::free_space_profile(
      *obs.frame, obs.pose.horizon_deg, obs.camera_height_m, kFreeFloorBins, kFreeFloorMaxM);
  out.free_floor_m = free.free_m;
  out.free_bearing_deg = free.bearing_deg;
  return out;
}

core::Json frame_labels_to_json(const FrameLabels& labels) {
  const core::CategoryTable& table = core::CategoryTable::builtin();
  core::Json objects = core::Json::array();
  for (const core::Detection& d : labels.objects) {
    const core::Category* cat = table.find(d.category);
    const core::Box3& b = d.box3d;
    objects.push_back({{"category", d.category},
                       {"category_index", cat ? cat->index : -1},
                       {"box", {d.box.x0, d.box.y0, d.box.x1, d.box.y1}},
                       {"pixels", d.pixels},
                       {"center_m", {b.center.x, b.center.y, b.center.z}},
                       {"size_m", {b.size.x, b.size.y, b.size.z}},
                       {"yaw_deg", b.yaw_deg},
                       {"distance_m", d.distance_m},
                       {"bearing_deg", d.bearing_deg}});
  }
  return {{"objects", objects},
          {"free_floor_m", labels.free_floor_m},
          {"free_bearing_deg", labels.free_bearing_deg}};
}

}  // namespace cogddn::sim
