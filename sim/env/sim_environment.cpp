#include "sim/env/sim_environment.h"

#include <limits>

#include "sim/nav/motion.h"

namespace cogddn::sim {

SimEnvironment::SimEnvironment(std::shared_ptr<const House> house,
                               std::shared_ptr<const Occupancy> occupancy,
                               std::unique_ptr<Renderer> renderer, core::AgentSpec agent)
    : house_(std::move(house)),
      occupancy_(std::move(occupancy)),
      renderer_(std::move(renderer)),
      agent_(agent) {}

void SimEnvironment::reset(const core::Pose& start) {
  pose_ = start;
  step_ = 0;
  last_success_ = true;
  cached_.reset();
}

core::ActResult SimEnvironment::act(core::Action action) {
  const MotionResult m = apply_action(*occupancy_, agent_, pose_, action);
  if (!(m.pose == pose_)) cached_.reset();
  pose_ = m.pose;
  ++step_;
  last_success_ = m.success;
  if (cached_) cached_->step = step_, cached_->last_action_success = last_success_;
  return {m.success, m.message, m.pose};
}

core::Observation SimEnvironment::observe() {
  if (cached_) return *cached_;
  core::Observation obs;
  obs.step = step_;
  obs.pose = pose_;
  obs.camera_height_m = renderer_->camera().camera_height_m;
  obs.last_action_success = last_success_;
  auto frame = renderer_->render(pose_);
  if (frame) {
    obs.labels = renderer_->labels(*frame);
    obs.frame = std::make_shared<const core::Frame>(std::move(frame).value());
  } else {
    // A lost GL context must not take the run down: the agent sees an empty frame and the
    // trace says why.
    core::Frame empty;
    empty.width = renderer_->camera().width;
    empty.height = renderer_->camera().height;
    empty.fov_deg = renderer_->camera().fov_deg;
    empty.rgb.assign(empty.pixel_count() * 3, 0);
    empty.depth_m.assign(empty.pixel_count(), std::numeric_limits<float>::infinity());
    empty.ids.assign(empty.pixel_count(), 0);
    obs.frame = std::make_shared<const core::Frame>(std::move(empty));
  }
  cached_ = obs;
  return obs;
}

}  // namespace cogddn::sim
