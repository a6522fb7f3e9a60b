#include "core/perception/track_association.h"

#include <algorithm>
#include <tuple>

#include "core/perception/camera_frame.h"

namespace cogddn::core {

void DetectionTracker::reset() {
  tracks_.clear();
  next_id_ = 1;
}

void DetectionTracker::assign(std::vector<Detection>& detections, const Pose& pose,
                              double camera_height_m) {
  struct Pair {
    double distance_m;
    size_t detection, track;
  };
  std::vector<Vec3> world;
  std::vector<Pair> pairs;
  for (size_t d = 0; d < detections.size(); ++d) {
    world.push_back(level_to_world(detections[d].box3d.center, pose, camera_height_m));
    const double gate = gate_.base_m + gate_.per_metre * detections[d].distance_m;
    for (size_t t = 0; t < tracks_.size(); ++t) {
      if (tracks_[t].category != detections[d].category) continue;
      const double dist = (tracks_[t].world - world[d]).norm();
      if (dist <= gate) pairs.push_back({dist, d, t});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.distance_m != b.distance_m
               ? a.distance_m < b.distance_m
               : std::tie(a.detection, a.track) < std::tie(b.detection, b.track);
  });
  std::vector<bool> detection_done(detections.size(), false), track_done(tracks_.size(), false);
  for (const Pair& p : pairs) {
    if (detection_done[p.detection] || track_done[p.track]) continue;
    detection_done[p.detection] = track_done[p.track] = true;
    Track& t = tracks_[p.track];
    t.world = t.world + (world[p.detection] - t.world) * gate_.position_smoothing;
    detections[p.detection].instance_id = t.id;
  }
  for (size_t d = 0; d < detections.size(); ++d) {
    if (detection_done[d]) continue;
    tracks_.push_back({next_id_, detections[d].category, world[d]});
    detections[d].instance_id = next_id_++;
  }
}

}  // namespace cogddn::core
