// Why a failed episode failed, beyond its kind: what the evaluator saw of the goal objects
// along the way (their pixels in every frame: privileged, never shown to the agent) set
// beside the agent's own records. The causes say what a correction could address: a goal
// never in view is an exploration failure, one in view but never detected a perception
// failure, a Done at the wrong distance a stopping failure.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/env/oracle.h"
#include "core/loop/agent.h"
#include "core/loop/step_record.h"

namespace cogddn::core {

// A goal counts as in view from this many pixels (the size below which detection is rare).
inline constexpr long kGoalSeenPixels = 50;

// What an episode showed of its goals, accumulated step by step.
class GoalTrail {
 public:
  explicit GoalTrail(std::vector<GoalObject> goals) : goals_(std::move(goals)) {}
  // Step `record` decided on `frame` (the full frame, ids included).
  void observe(const Frame* frame, const StepRecord& record);

  int first_seen_step() const { return first_seen_; }          // -1: never in view
  int first_detected_step() const { return first_detected_; }  // a goal's own box detected
  int first_targeted_step() const { return first_targeted_; }  // ... and matched to the demand
  double closest_m() const { return closest_m_; }              // nearest to a goal centre
  // The box selected with Done covered a goal object in view.
  bool done_on_goal() const { return done_on_goal_; }

 private:
  std::vector<GoalObject> goals_;
  int first_seen_ = -1, first_detected_ = -1, first_targeted_ = -1;
  double closest_m_ = 1e9;
  bool done_on_goal_ = false;
};

// How far (horizontally) a goal whose box the Done's `selected` box covers is from
// `position`, on the frame the Done saw; nullopt when the box covers no goal. Privileged: the
// analytic process learns from it after the episode, the agent never sees it.
std::optional<double> done_goal_distance_m(const Frame& frame, const std::vector<GoalObject>& goals,
                                           const PixelBox& selected, Vec2 position);

// How an episode ended, for the analytic process: `done` is the Done's record (nullptr when
// none) and `after` the frame after it, which shows what the Done saw (a Done does not move).
EpisodeFeedback episode_feedback(bool called_done, bool succeeded, const StepRecord* done,
                                 const Frame* after, const std::vector<GoalObject>& goals);

// What the agent stopped at: the detection whose box it selected with Done.
struct DoneChoice {
  std::string category;     // "" when no detection had the selected box
  double estimated_m = -1;  // the agent's distance to it; -1 when unknown
  double score = 1;         // the detector's confidence in it
  bool goal_category = false;
};
DoneChoice done_choice(const StepRecord& done_record, const std::vector<std::string>& goals);

// The cause of a failure of kind `failure` (failure_reason_name) as one of a fixed set of
// phrases (the rows of the summary's causes table); "" for a success.
std::string failure_cause(const std::string& failure, const GoalTrail& trail,
                          const StepRecord* done_record, const std::vector<std::string>& goals,
                          double final_nearest_goal_m);

}  // namespace cogddn::core
