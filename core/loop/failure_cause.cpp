#include "core/loop/failure_cause.h"

#include <algorithm>

#include "core/loop/episode_stepper.h"

namespace cogddn::core {

namespace {

bool is_goal(const std::string& category, const std::vector<std::string>& goals) {
  return std::find(goals.begin(), goals.end(), category) != goals.end();
}

// A detection is of a goal when its box covers a visible goal's box (IoU 0.3: the learned
// detector's boxes are loose; a category alone would count a false positive).
constexpr double kSameObjectIou = 0.3;

// The box (the one selected with Done) covers this goal in view.
bool covers(const PixelBox& box, const GoalPixels& goal) {
  return goal.pixels > 0 && iou(box, goal.box) >= kSameObjectIou;
}

}  // namespace

void GoalTrail::observe(const Frame* frame, const StepRecord& record) {
  for (const GoalObject& g : goals_)
    closest_m_ = std::min(closest_m_, distance(record.pose.position, g.center.xz()));
  if (!frame || goals_.empty()) return;
  const std::vector<GoalPixels> in_view = goal_pixels(*frame, goals_);
  bool seen = false, detected = false, targeted = false;
  for (size_t i = 0; i < goals_.size(); ++i) {
    if (in_view[i].pixels < kGoalSeenPixels) continue;
    seen = true;
    for (size_t d = 0; d < record.detections.size(); ++d) {
      const Detection& det = record.detections[d];
      if (det.category != goals_[i].category || iou(det.box, in_view[i].box) < kSameObjectIou)
        continue;
      detected = true;
      for (const Match& m : record.matched) targeted = targeted || m.detection == d;
    }
  }
  if (record.action == Action::Done && record.selected_box)
    for (size_t i = 0; i < goals_.size(); ++i)
      done_on_goal_ = done_on_goal_ || covers(*record.selected_box, in_view[i]);
  if (seen && first_seen_ < 0) first_seen_ = record.step;
  if (detected && first_detected_ < 0) first_detected_ = record.step;
  if (targeted && first_targeted_ < 0) first_targeted_ = record.step;
}

std::optional<double> done_goal_distance_m(const Frame& frame, const std::vector<GoalObject>& goals,
                                           const PixelBox& selected, Vec2 position) {
  const std::vector<GoalPixels> in_view = goal_pixels(frame, goals);
  std::optional<double> out;
  for (size_t i = 0; i < goals.size(); ++i)
    if (covers(selected, in_view[i])) {
      const double d = distance(position, goals[i].center.xz());
      out = out ? std::min(*out, d) : d;
    }
  return out;
}

EpisodeFeedback episode_feedback(bool called_done, bool succeeded, const StepRecord* done,
                                 const Frame* after, const std::vector<GoalObject>& goals) {
  EpisodeFeedback f{called_done, succeeded, std::nullopt};
  if (called_done && done && done->selected_box && after)
    f.goal_distance_m =
        done_goal_distance_m(*after, goals, *done->selected_box, done->pose.position);
  return f;
}

DoneChoice done_choice(const StepRecord& rec, const std::vector<std::string>& goals) {
  DoneChoice c;
  const Detection* pick = nullptr;
  if (rec.selected_box)
    for (const Detection& d : rec.detections)
      if (d.box == *rec.selected_box) pick = &d;
  if (!pick && !rec.matched.empty() && rec.matched.front().detection < rec.detections.size())
    pick = &rec.detections[rec.matched.front().detection];
  if (!pick) return c;
  c.category = pick->category;
  c.estimated_m = pick->distance_m;
  c.score = pick->score;
  c.goal_category = is_goal(pick->category, goals);
  return c;
}

std::string failure_cause(const std::string& failure, const GoalTrail& trail,
                          const StepRecord* done_record, const std::vector<std::string>& goals,
                          double final_nearest_goal_m) {
  if (failure.empty()) return "";
  if (failure == "agent failed") return "no action decided";
  // Before the agent ever held a goal as its target, the failure is upstream of stopping.
  auto upstream = [&]() -> std::string {
    if (trail.first_seen_step() < 0) return "goal never in view";
    if (trail.first_detected_step() < 0) return "goal in view, never detected";
    if (trail.first_targeted_step() < 0) return "goal detected, never matched";
    return "";
  };
  if (failure == "wrong Done") {
    if (!done_record) return "Done at an unknown object";
    if (!done_choice(*done_record, goals).goal_category) return "Done at a non-goal category";
    if (!trail.done_on_goal()) return "Done at a goal-category false detection";
    return final_nearest_goal_m > 1.5 ? "Done too far from the goal"
                                      : "Done with the goal out of view";
  }
  if (const std::string u = upstream(); !u.empty()) return u;
  if (failure == "stuck") return "stuck after targeting the goal";
  if (failure == "never matched") return "goal detected, never matched";
  return "goal targeted, not reached";
}

}  // namespace cogddn::core
