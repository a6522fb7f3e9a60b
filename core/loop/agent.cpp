#include "core/loop/agent.h"

namespace cogddn::core {

Observation restrict_observation(const Observation& obs, ObservationAccess access) {
  if (access.depth && access.instance_ids) return obs;
  Observation out = obs;
  if (!access.instance_ids) out.labels.clear();
  if (obs.frame) {
    auto frame = std::make_shared<Frame>();
    frame->width = obs.frame->width;
    frame->height = obs.frame->height;
    frame->fov_deg = obs.frame->fov_deg;
    frame->rgb = obs.frame->rgb;
    if (access.depth) frame->depth_m = obs.frame->depth_m;
    if (access.instance_ids) frame->ids = obs.frame->ids;
    out.frame = std::move(frame);
  }
  return out;
}

ObservationAccess access_for(const PerceptionSpec& perception) {
  if (perception.mode != PerceptionSpec::Mode::Learned) return {};
  return {perception.modality == PerceptionSpec::Modality::Rgbd, false};
}

}  // namespace cogddn::core
