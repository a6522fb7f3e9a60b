// A small world in code for decision-loop and session tests: boxes on an open floor drawn
// by the synthetic ray-caster, motion that stops at boxes and at hidden walls (obstacles
// depth cannot see, to script blocked moves), and a fence around the arena.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/env/environment.h"
#include "tests/core/synthetic_frames.h"

namespace cogddn::test {

struct HiddenWall {
  core::Vec2 a, b;  // a segment the body cannot cross; never drawn
};

class FakeEnvironment : public core::Environment {
 public:
  FakeEnvironment(SyntheticScene scene, double arena_half_m = 6.0, int image_px = 120)
      : scene_(std::move(scene)), arena_(arena_half_m), px_(image_px) {}

  std::vector<HiddenWall> hidden;
  int observe_calls = 0;

  void reset(const core::Pose& start) override {
    pose_ = start;
    step_ = 0;
    last_ok_ = true;
  }

  core::ActResult act(core::Action a) override {
    core::ActResult r;
    ++step_;
    switch (a) {
      case core::Action::MoveAhead: {
        const core::Vec2 next = pose_.position + core::heading(pose_.yaw_deg) * spec_.move_step_m;
        if (blocked(pose_.position, next)) {
          r.success = false;
          r.message = "MoveAhead blocked";
        } else {
          pose_.position = next;
        }
        break;
      }
      case core::Action::RotateLeft:
        pose_.yaw_deg = core::wrap_yaw(pose_.yaw_deg - 30);
        break;
      case core::Action::RotateRight:
        pose_.yaw_deg = core::wrap_yaw(pose_.yaw_deg + 30);
        break;
      case core::Action::LookUp:
        if (pose_.horizon_deg - 30 < spec_.min_horizon_deg)
          r.success = false;
        else
          pose_.horizon_deg -= 30;
        break;
      case core::Action::LookDown:
        if (pose_.horizon_deg + 30 > spec_.max_horizon_deg)
          r.success = false;
        else
          pose_.horizon_deg += 30;
        break;
      case core::Action::Done:
        break;
    }
    last_ok_ = r.success;
    r.pose = pose_;
    return r;
  }

  core::Observation observe() override {
    ++observe_calls;
    SyntheticCamera cam;
    cam.pose = pose_;
    cam.width = cam.height = px_;
    core::Observation obs = render_observation(scene_, cam);
    obs.step = step_;
    obs.pose = pose_;
    obs.last_action_success = last_ok_;
    return obs;
  }

  const core::AgentSpec& agent_spec() const override { return spec_; }
  const core::Pose& pose() const { return pose_; }

 private:
  static double seg_dist(core::Vec2 p, core::Vec2 a, core::Vec2 b) {
    const core::Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.dot(ab), 1e-12), 0.0, 1.0);
    return core::distance(p, a + ab * t);
  }

  bool blocked(core::Vec2 from, core::Vec2 to) const {
    const double r = spec_.body_radius_m;
    for (int i = 1; i <= 5; ++i) {
      const core::Vec2 p = from + (to - from) * (i / 5.0);
      if (std::abs(p.x) > arena_ - r || std::abs(p.z) > arena_ - r) return true;
      for (const HiddenWall& w : hidden)
        if (seg_dist(p, w.a, w.b) < r) return true;
      for (const SceneBox& b : scene_.boxes) {
        // the body against the box's footprint, in the box frame
        const double yaw = core::deg_to_rad(b.yaw_deg);
        const core::Vec2 d = p - b.center.xz();
        const double lx = d.x * std::cos(yaw) - d.z * std::sin(yaw);
        const double lz = d.x * std::sin(yaw) + d.z * std::cos(yaw);
        const double ex = std::max(std::abs(lx) - b.size.x / 2, 0.0);
        const double ez = std::max(std::abs(lz) - b.size.z / 2, 0.0);
        if (std::hypot(ex, ez) < r) return true;
      }
    }
    return false;
  }

  SyntheticScene scene_;
  double arena_;
  int px_;
  core::AgentSpec spec_;
  core::Pose pose_;
  int step_ = 0;
  bool last_ok_ = true;
};

}  // namespace cogddn::test
