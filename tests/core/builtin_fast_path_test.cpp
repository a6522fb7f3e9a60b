// The builtin reasoner's fast path: when retrieved experiences decide an exploit step.
#include <gtest/gtest.h>

#include "core/reason/builtin/builtin_reasoner.h"
#include "core/runtime/agent_factory.h"

namespace cogddn::core {
namespace {

KbMatch experience(int64_t id, Action first, double distance) {
  auto e = std::make_shared<KbEntry>();
  e->id = id;
  e->decision = {first};
  e->reasoning = "experience " + std::to_string(id);
  return {e, distance};
}

struct ExploitCase {
  Observation obs;
  std::vector<Detection> detections;
  FreeSpaceProfile free_space{{3, 3, 3, 3, 3}, {-36, -18, 0, 18, 36}, 3};
  ShortTermMemory memory;
  std::vector<Match> matched;
  TargetEstimate target{"Mug", 0, 3.0, 0.8, true, PixelBox{140, 120, 160, 140}, 0};

  Thought run(const std::vector<KbMatch>& examples) {
    auto matcher = shared_matcher("");
    EXPECT_TRUE(matcher.ok());
    BuiltinReasoner reasoner(*matcher);
    const View view{obs, detections, free_space};
    return reasoner.exploit(
        {"I want a hot drink", view, matched, target, memory, false, nullptr, examples, true});
  }
};

TEST(BuiltinFastPath, OneCloseExperienceDecides) {
  ExploitCase c;
  const Thought t = c.run({experience(1, Action::RotateLeft, 0.1)});
  ASSERT_TRUE(t.kb_entry);
  EXPECT_EQ(*t.kb_entry, 1);
  EXPECT_EQ(t.decision, std::vector<Action>{Action::RotateLeft});
}

TEST(BuiltinFastPath, CloseExperiencesThatDisagreeLeaveItToTheGeometry) {
  ExploitCase c;
  // The nearest says turn, the other close ones say go on: no clear lesson, so the geometric
  // policy decides (the mug is straight ahead and the floor is clear: MoveAhead).
  const Thought t =
      c.run({experience(1, Action::RotateLeft, 0.1), experience(2, Action::MoveAhead, 0.2),
             experience(3, Action::MoveAhead, 0.25), experience(4, Action::RotateLeft, 0.3)});
  EXPECT_FALSE(t.kb_entry);
  EXPECT_EQ(t.decision, std::vector<Action>{Action::MoveAhead});
}

TEST(BuiltinFastPath, AMajorityOfCloseExperiencesDecides) {
  ExploitCase c;
  const Thought t =
      c.run({experience(1, Action::RotateLeft, 0.1), experience(2, Action::RotateLeft, 0.2),
             experience(3, Action::MoveAhead, 0.25), experience(4, Action::RotateLeft, 0.3),
             experience(5, Action::MoveAhead, 2.0)});
  ASSERT_TRUE(t.kb_entry);
  EXPECT_EQ(t.decision, std::vector<Action>{Action::RotateLeft});
}

TEST(BuiltinFastPath, DistantExperiencesNeverDecide) {
  ExploitCase c;
  const Thought t = c.run({experience(1, Action::RotateLeft, 1.5)});
  EXPECT_FALSE(t.kb_entry);
  EXPECT_EQ(t.decision, std::vector<Action>{Action::MoveAhead});
}

}  // namespace
}  // namespace cogddn::core
