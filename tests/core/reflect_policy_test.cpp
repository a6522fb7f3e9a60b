// The builtin analytic process's correction of an exploration that stayed in one spot.
#include <gtest/gtest.h>

#include "core/reason/builtin/reflect_policy.h"

namespace cogddn::core {
namespace {

// Exploring, facing a wall (yaw 0): every bin of the view is blocked within 0.4 m.
struct StuckExploring {
  Observation obs;
  std::vector<Detection> detections;
  FreeSpaceProfile wall{{0.4f, 0.4f, 0.4f, 0.4f, 0.4f}, {-36, -18, 0, 18, 36}, 0.4f};
  ShortTermMemory memory;
  Hindrance hindrance{HindranceKind::NoProgress, "I stayed within 50 cm for 12 steps"};
  Thought failed;
  std::vector<Match> matched;
  std::optional<TargetEstimate> target;

  Thought reflect(const std::vector<SeenOpening>* seen_here) {
    const View view{obs, detections, wall};
    return reflect_plan({"I am thirsty", hindrance, view, failed, KbProcess::Explore, matched,
                         target, view, memory, nullptr, seen_here});
  }
};

TEST(ReflectPolicy, NoProgressLeavesByTheMostOpenWaySeenWhileHere) {
  StuckExploring c;
  // A look around here saw 3 m of floor to the left (world yaw 270) and 1.5 m behind.
  const std::vector<SeenOpening> seen{{0, 0.4}, {90, 0.6}, {180, 1.5}, {270, 3.0}};
  const Thought t = c.reflect(&seen);
  const std::vector<Action> left_then_out{
      Action::RotateLeft, Action::RotateLeft, Action::RotateLeft, Action::MoveAhead,
      Action::MoveAhead,  Action::MoveAhead,  Action::MoveAhead};
  EXPECT_EQ(t.decision, left_then_out);
  EXPECT_NE(t.reasoning.find("open for 3.0 m"), std::string::npos) << t.reasoning;
}

TEST(ReflectPolicy, NoProgressWithNothingOpenSeenTurnsAround) {
  StuckExploring c;
  const std::vector<SeenOpening> closed{{0, 0.4}, {90, 0.6}, {180, 0.9}};
  const std::vector<SeenOpening>* none = nullptr;
  for (const std::vector<SeenOpening>* seen : {&closed, none}) {
    const Thought t = c.reflect(seen);
    ASSERT_GE(t.decision.size(), 7u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(t.decision[size_t(i)], Action::RotateRight);
    EXPECT_NE(t.reasoning.find("turn around"), std::string::npos) << t.reasoning;
  }
}

}  // namespace
}  // namespace cogddn::core
