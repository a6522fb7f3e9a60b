// The causes of failures: a goal's pixels in a frame, the agent's detection of it, its match
// and the box it stopped at decide which cause an episode gets.
#include "core/loop/failure_cause.h"

#include <gtest/gtest.h>

namespace cogddn::core {
namespace {

constexpr uint32_t kMugId = 7;

// A 40x40 frame whose goal (a Mug, id 7) covers `box`, or nothing when `box` is empty.
std::shared_ptr<Frame> frame_with_goal(PixelBox box) {
  auto f = std::make_shared<Frame>();
  f->width = f->height = 40;
  f->ids.assign(f->pixel_count(), 0);
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) f->ids[size_t(y * 40 + x)] = kMugId;
  return f;
}

GoalTrail mug_trail() {
  GoalObject g;
  g.object_id = "Mug|1";
  g.category = "Mug";
  g.center = {2, 0.9, 0};
  g.instance_id = kMugId;
  return GoalTrail({g});
}

StepRecord step_with(int step, std::vector<Detection> dets, bool matched) {
  StepRecord r;
  r.step = step;
  r.detections = std::move(dets);
  if (matched && !r.detections.empty()) r.matched = {{0, r.detections[0].category, 0.9}};
  return r;
}

Detection detection(const std::string& category, PixelBox box, double distance_m) {
  Detection d;
  d.category = category;
  d.box = box;
  d.distance_m = distance_m;
  d.score = 0.6;
  return d;
}

const std::vector<std::string> kGoals = {"Mug"};
const PixelBox kMugBox{10, 10, 20, 20};  // 100 pixels: in view

TEST(FailureCause, SeparatesCoverageFromPerceptionFromMatching) {
  GoalTrail never = mug_trail();
  never.observe(frame_with_goal({0, 0, 0, 0}).get(), step_with(0, {}, false));
  EXPECT_EQ(failure_cause("never matched", never, nullptr, kGoals, 3.0), "goal never in view");

  GoalTrail tiny = mug_trail();  // 25 pixels: below kGoalSeenPixels
  tiny.observe(frame_with_goal({0, 0, 5, 5}).get(), step_with(0, {}, false));
  EXPECT_EQ(tiny.first_seen_step(), -1);

  GoalTrail missed = mug_trail();
  missed.observe(frame_with_goal(kMugBox).get(), step_with(3, {}, false));
  EXPECT_EQ(missed.first_seen_step(), 3);
  EXPECT_EQ(failure_cause("never matched", missed, nullptr, kGoals, 3.0),
            "goal in view, never detected");

  // A Mug detected elsewhere in the frame is not the goal's detection.
  GoalTrail elsewhere = mug_trail();
  elsewhere.observe(frame_with_goal(kMugBox).get(),
                    step_with(1, {detection("Mug", {25, 25, 35, 35}, 2)}, true));
  EXPECT_EQ(elsewhere.first_detected_step(), -1);

  GoalTrail unmatched = mug_trail();
  unmatched.observe(frame_with_goal(kMugBox).get(),
                    step_with(2, {detection("Mug", {11, 10, 20, 21}, 2)}, false));
  EXPECT_EQ(unmatched.first_detected_step(), 2);
  EXPECT_EQ(failure_cause("timed out", unmatched, nullptr, kGoals, 3.0),
            "goal detected, never matched");

  GoalTrail targeted = mug_trail();
  targeted.observe(frame_with_goal(kMugBox).get(),
                   step_with(4, {detection("Mug", kMugBox, 2)}, true));
  EXPECT_EQ(targeted.first_targeted_step(), 4);
  EXPECT_EQ(failure_cause("timed out", targeted, nullptr, kGoals, 3.0),
            "goal targeted, not reached");
  EXPECT_EQ(failure_cause("stuck", targeted, nullptr, kGoals, 3.0),
            "stuck after targeting the goal");
  EXPECT_EQ(failure_cause("", targeted, nullptr, kGoals, 1.0), "");
}

TEST(FailureCause, SaysWhatAWrongDoneStoppedAt) {
  auto done_on = [](Detection d, const std::shared_ptr<Frame>& frame, GoalTrail& trail) {
    StepRecord r = step_with(9, {d}, true);
    r.action = Action::Done;
    r.selected_box = d.box;
    trail.observe(frame.get(), r);
    return r;
  };
  GoalTrail a = mug_trail();
  const StepRecord cup = done_on(detection("Cup", kMugBox, 1.2), frame_with_goal(kMugBox), a);
  EXPECT_EQ(failure_cause("wrong Done", a, &cup, kGoals, 1.2), "Done at a non-goal category");
  const DoneChoice c = done_choice(cup, kGoals);
  EXPECT_EQ(c.category, "Cup");
  EXPECT_DOUBLE_EQ(c.estimated_m, 1.2);
  EXPECT_DOUBLE_EQ(c.score, 0.6);
  EXPECT_FALSE(c.goal_category);

  GoalTrail b = mug_trail();  // a "Mug" where no mug is
  const StepRecord phantom =
      done_on(detection("Mug", {25, 25, 35, 35}, 1.0), frame_with_goal(kMugBox), b);
  EXPECT_EQ(failure_cause("wrong Done", b, &phantom, kGoals, 2.5),
            "Done at a goal-category false detection");

  GoalTrail far = mug_trail();
  const StepRecord early = done_on(detection("Mug", kMugBox, 1.3), frame_with_goal(kMugBox), far);
  EXPECT_TRUE(far.done_on_goal());
  EXPECT_EQ(failure_cause("wrong Done", far, &early, kGoals, 2.1), "Done too far from the goal");
}

TEST(FailureCause, TheTrueDistanceOfTheGoalADoneSelected) {
  // What the analytic process learns calibrated reach from: only a box over a goal counts.
  GoalTrail trail = mug_trail();
  const std::vector<GoalObject> goals = {GoalObject{"Mug|1", "Mug", {2, 0.9, 0}, {}, kMugId}};
  const auto frame = frame_with_goal(kMugBox);
  const std::optional<double> d = done_goal_distance_m(*frame, goals, {11, 10, 20, 21}, {0, 0});
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(*d, 2.0);
  EXPECT_FALSE(done_goal_distance_m(*frame, goals, {25, 25, 35, 35}, {0, 0}));
  EXPECT_FALSE(done_goal_distance_m(*frame_with_goal({0, 0, 0, 0}), goals, kMugBox, {0, 0}));
}

}  // namespace
}  // namespace cogddn::core
