// What learned perception changes around the detector itself: the stepper withholds depth and
// the renderer's ids from agents that perceive from RGB, tracks are associated without
// instance ids, and the explored-space map grows from a free-floor profile.
#include <gtest/gtest.h>

#include <tuple>

#include "core/eval/episode.h"
#include "core/loop/agent.h"
#include "core/loop/episode_stepper.h"
#include "core/loop/exploration_map.h"
#include "core/perception/track_association.h"
#include "tests/core/fake_environment.h"

namespace cogddn::core {
namespace {

// Keeps the observations it is handed, turning left each step.
class ProbeAgent : public Agent {
 public:
  explicit ProbeAgent(ObservationAccess access) : access_(access) {}
  std::string name() const override { return "probe"; }
  void reset(const std::string&, uint64_t) override {}
  StepRecord decide(const Observation& obs) override {
    seen.push_back(obs);
    StepRecord rec = record_of(obs);
    rec.action = Action::RotateLeft;
    return rec;
  }
  void observe_result(const StepRecord&, const ActResult&) override {}
  void observe_manual(const Observation& obs, Action, const ActResult&) override {
    seen.push_back(obs);
  }
  ObservationAccess access() const override { return access_; }
  std::vector<Observation> seen;

 private:
  ObservationAccess access_;
};

test::SyntheticScene scene_with_a_mug() {
  test::SyntheticScene scene;
  scene.boxes.push_back({7, InstanceKind::Object, "Mug", {0.2, 0.8, 2.0}, {0.3, 0.3, 0.3}, 0});
  return scene;
}

TEST(ObservationAccess, AnRgbAgentReceivesNoDepthAndNoInstanceIds) {
  PerceptionSpec rgb;
  rgb.mode = PerceptionSpec::Mode::Learned;
  PerceptionSpec rgbd = rgb;
  rgbd.modality = PerceptionSpec::Modality::Rgbd;
  PerceptionSpec noisy;
  for (const auto& [spec, depth, ids] :
       {std::tuple{rgb, false, false}, std::tuple{rgbd, true, false},
        std::tuple{noisy, true, true}}) {
    test::FakeEnvironment env(scene_with_a_mug());
    ProbeAgent agent(access_for(spec));
    EpisodeSpec episode;
    episode.max_steps = 3;
    EpisodeStepper stepper(env, agent, episode, 1);
    stepper.reset();
    // The environment's own observation has everything; the agent's only what it may read.
    ASSERT_FALSE(stepper.current().frame->depth_m.empty());
    ASSERT_FALSE(stepper.current().labels.empty());
    stepper.step();
    StepChoice by_hand;
    by_hand.manual = Action::RotateRight;
    stepper.step(by_hand);
    ASSERT_EQ(agent.seen.size(), 2u);
    for (const Observation& obs : agent.seen) {
      ASSERT_TRUE(obs.frame);
      EXPECT_EQ(obs.frame->rgb.size(), obs.frame->pixel_count() * 3);
      EXPECT_EQ(obs.frame->depth_m.empty(), !depth) << perception_input_name(spec);
      EXPECT_EQ(obs.frame->ids.empty(), !ids) << perception_input_name(spec);
      EXPECT_EQ(obs.labels.empty(), !ids) << perception_input_name(spec);
    }
  }
}

Detection seen_at(const std::string& category, Vec3 level) {
  Detection d;
  d.category = category;
  d.box3d.center = level;
  d.distance_m = horizontal_distance_m(level);
  return d;
}

TEST(DetectionTracker, KeepsAnObjectsIdAcrossFramesAndTurnsAndSeparatesOthers) {
  DetectionTracker tracker;
  const Pose start{{0, 0}, 0, 0};
  // Two mugs a metre apart and a chair.
  std::vector<Detection> first = {seen_at("Mug", {0, -0.8, 2}), seen_at("Mug", {1, -0.8, 2}),
                                  seen_at("Chair", {0.05, -1, 2})};
  tracker.assign(first, start, 1.5);
  EXPECT_EQ(first[0].instance_id, 1u);
  EXPECT_EQ(first[1].instance_id, 2u);
  EXPECT_EQ(first[2].instance_id, 3u);

  // A step closer with a little depth error: the same ids.
  const Pose closer{{0, 0.25}, 0, 0};
  std::vector<Detection> second = {seen_at("Mug", {1.05, -0.8, 1.85}),
                                   seen_at("Mug", {0, -0.8, 1.7})};
  tracker.assign(second, closer, 1.5);
  EXPECT_EQ(second[0].instance_id, 2u);
  EXPECT_EQ(second[1].instance_id, 1u);

  // Turned 90 degrees right (yaw 90 faces +x): the first mug, world (0, 2), is now on the left.
  const Pose turned{{0, 0.25}, 90, 0};
  std::vector<Detection> third = {seen_at("Mug", {-1.75, -0.8, 0})};
  tracker.assign(third, turned, 1.5);
  EXPECT_EQ(third[0].instance_id, 1u);

  // Something far from every mug is a new mug.
  std::vector<Detection> fourth = {seen_at("Mug", {0, -0.8, 6})};
  tracker.assign(fourth, start, 1.5);
  EXPECT_EQ(fourth[0].instance_id, 4u);
  EXPECT_EQ(tracker.tracks(), 4u);
  tracker.reset();
  std::vector<Detection> again = {seen_at("Mug", {0, -0.8, 2})};
  tracker.assign(again, start, 1.5);
  EXPECT_EQ(again[0].instance_id, 1u);
}

TEST(ExplorationMap, AFreeFloorProfileMarksFreeRaysAndTheirEnds) {
  ExplorationMap map({0, 0});
  FreeSpaceProfile p;
  p.bearing_deg = {-30, 0, 30};
  p.free_m = {5.0f, 2.0f, 1.0f};  // the left bin sees nothing within the cap
  map.integrate_profile(p, Pose{{0, 0}, 0, 0});
  EXPECT_EQ(map.at({0, 1.0}), ExplorationMap::Free);
  EXPECT_EQ(map.at({0, 2.0}), ExplorationMap::Obstacle);
  EXPECT_EQ(map.at({0, 2.6}), ExplorationMap::Unknown);
  // Right of the heading (bearing +30, yaw 0 faces +z, +x is right).
  EXPECT_EQ(map.at({0.5 * 0.5, 0.866 * 0.5}), ExplorationMap::Free);
  EXPECT_EQ(map.at({0.5, 0.866}), ExplorationMap::Obstacle);
  // The capped bin is free out to the map's range and ends in no obstacle.
  EXPECT_EQ(map.at({-0.5 * 3.5, 0.866 * 3.5}), ExplorationMap::Free);
  EXPECT_EQ(map.at({-0.5 * 5, 0.866 * 5}), ExplorationMap::Unknown);
}

}  // namespace
}  // namespace cogddn::core
