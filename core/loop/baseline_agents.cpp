#include "core/loop/baseline_agents.h"

#include <algorithm>
#include <map>

namespace cogddn::core {

void RandomAgent::reset(const std::string&, uint64_t episode_seed) {
  seed_ = episode_seed;
  rng_ = Rng(episode_seed ^ 0x52414E44ull);
}

StepRecord RandomAgent::decide(const Observation& obs) {
  StepRecord rec = record_of(obs);
  rec.process = StepProcess::Baseline;
  rec.memory_mode = "none";
  // Perception runs only at Done: the random walk itself looks at nothing.
  rec.modality = perception_.spec().mode == PerceptionSpec::Mode::Oracle
                     ? "exact detections at Done"
                 : perception_.spec().mode == PerceptionSpec::Mode::Learned
                     ? perception_input_name(perception_.spec()) + " detections at Done"
                     : "detections at Done";
  const Action a = kAllActions[rng_.below(kAllActions.size())];
  rec.action = a;
  if (a == Action::Done && obs.frame) {
    rec.detections = perception_.detect(obs, derive_seed(seed_, uint64_t(obs.step)));
    if (!rec.detections.empty())
      rec.selected_box = rec.detections[rng_.below(rec.detections.size())].box;
  }
  rec.thought.decision = {a};
  rec.thought.reasoning = "A uniformly random action.";
  return rec;
}

std::optional<PixelBox> largest_goal_box(const Frame& frame, const std::vector<GoalObject>& goals) {
  std::map<uint32_t, PixelBox> boxes;
  std::map<uint32_t, long> counts;
  for (const GoalObject& g : goals) boxes[g.instance_id] = {frame.width, frame.height, 0, 0};
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const uint32_t id = frame.ids[size_t(y) * frame.width + x];
      auto it = boxes.find(id);
      if (it == boxes.end()) continue;
      PixelBox& b = it->second;
      b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x + 1), std::max(b.y1, y + 1)};
      counts[id]++;
    }
  std::optional<PixelBox> best;
  long best_n = 0;
  for (auto& [id, n] : counts)
    if (n > best_n) best = boxes[id], best_n = n;
  return best;
}

void OracleAgent::reset(const std::string&, uint64_t) {
  plan_.clear();
  planned_ = false;
  replans_ = 0;
}

StepRecord OracleAgent::decide(const Observation& obs) {
  StepRecord rec = record_of(obs);
  rec.process = StepProcess::Baseline;
  rec.memory_mode = "oracle";
  rec.modality = "privileged (house and object positions)";
  if (!planned_) {
    const auto plan = oracle_->expert_plan(obs.pose, goals_);
    plan_.assign(plan.begin(), plan.end());
    planned_ = true;
    rec.thought.reasoning = plan.empty() ? "No goal object is reachable from here."
                                         : "The shortest executable plan to a goal object has " +
                                               std::to_string(plan.size()) + " actions.";
  }
  Action a = Action::Done;
  if (!plan_.empty()) a = plan_.front(), plan_.pop_front();
  if (a == Action::Done && obs.frame)
    rec.selected_box = largest_goal_box(*obs.frame, oracle_->objects_of(goals_));
  rec.action = a;
  rec.thought.decision = {a};
  return rec;
}

void OracleAgent::observe_result(const StepRecord&, const ActResult& result) {
  // A failed move means the plan and the world disagree: plan again from here (bounded).
  if (!result.success && replans_ < 3) {
    planned_ = false;
    ++replans_;
  }
}

}  // namespace cogddn::core
