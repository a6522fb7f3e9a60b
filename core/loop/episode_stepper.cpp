#include "core/loop/episode_stepper.h"

#include <algorithm>
#include <map>

#include "core/common/clock.h"

namespace cogddn::core {

EpisodeStepper::EpisodeStepper(Environment& env, Agent& agent, const EpisodeSpec& spec,
                               uint64_t episode_seed)
    : env_(env), agent_(agent), spec_(spec), seed_(episode_seed) {}

void EpisodeStepper::reset() {
  env_.reset(spec_.start);
  agent_.reset(spec_.demand, seed_);
  progress_ = {};
  observe();
}

void EpisodeStepper::observe() {
  const auto t0 = SteadyClock::now();
  current_ = env_.observe();
  current_observe_ms_ = ms_since(t0);
}

bool EpisodeStepper::over() const {
  return progress_.called_done || progress_.agent_failed || progress_.steps >= spec_.max_steps;
}

StepRecord EpisodeStepper::decide(const StepChoice& choice) {
  if (!choice.manual) return agent_.decide(restrict_observation(current_, agent_.access()));
  StepRecord rec = record_of(current_);
  rec.process = StepProcess::Manual;
  rec.action = choice.manual;
  rec.thought.decision = {*choice.manual};
  rec.thought.reasoning = "Chosen by hand.";
  if (*choice.manual == Action::Done) rec.selected_box = choice.selected_box;
  return rec;
}

StepResult EpisodeStepper::step(const StepChoice& choice) {
  StepResult out;
  if (over()) {
    out.kind = StepResult::Kind::Over;
    out.error = progress_.called_done    ? "the episode has ended with Done"
                : progress_.agent_failed ? "the agent could not decide"
                                         : "the episode has reached its step limit";
    return out;
  }
  StepRecord rec = decide(choice);
  rec.timings.observe_ms = current_observe_ms_;
  progress_.ever_matched = progress_.ever_matched || !rec.matched.empty();
  if (!rec.action) {
    rec.action_success = false;
    rec.action_message = "the agent produced no action";
    progress_.agent_failed = true;
    out.kind = StepResult::Kind::NoAction;
    out.error = "the agent could not decide: " +
                (rec.thought.reasoning.empty() ? rec.thought.description : rec.thought.reasoning);
    out.record = std::move(rec);
    return out;
  }
  const auto t0 = SteadyClock::now();
  const ActResult result = env_.act(*rec.action);
  rec.timings.act_ms = ms_since(t0);
  rec.action_success = result.success;
  rec.action_message = result.message;
  if (choice.manual)
    agent_.observe_manual(restrict_observation(current_, agent_.access()), *choice.manual, result);
  else
    agent_.observe_result(rec, result);
  ++progress_.steps;
  if (*rec.action == Action::MoveAhead && result.success)
    progress_.path_length_m += env_.agent_spec().move_step_m;
  if (*rec.action == Action::Done) {
    progress_.called_done = true;
    progress_.selected_box = rec.selected_box;
    current_.step = progress_.steps;  // the same view, now the observation after Done
  } else {
    observe();
  }
  out.record = std::move(rec);
  return out;
}

std::vector<GoalPixels> goal_pixels(const Frame& frame, const std::vector<GoalObject>& goals) {
  std::map<uint32_t, size_t> index;
  for (size_t i = 0; i < goals.size(); ++i) index.emplace(goals[i].instance_id, i);
  std::vector<GoalPixels> out(goals.size());
  std::vector<PixelBox> boxes(goals.size(), PixelBox{frame.width, frame.height, 0, 0});
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const uint32_t id = frame.ids[size_t(y) * size_t(frame.width) + size_t(x)];
      if (id == 0) continue;
      auto it = index.find(id);
      if (it == index.end()) continue;
      PixelBox& b = boxes[it->second];
      b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x + 1), std::max(b.y1, y + 1)};
      ++out[it->second].pixels;
    }
  for (size_t i = 0; i < goals.size(); ++i)
    if (out[i].pixels > 0) out[i].box = boxes[i];
  return out;
}

EpisodeEnd measure_end(const Oracle& oracle, const EpisodeSpec& spec, const Frame* frame,
                       Vec2 position, const EpisodeProgress& progress, double shortest_length_m,
                       double success_distance_m) {
  EpisodeEnd end;
  end.called_done = progress.called_done;
  end.final_position = position;
  end.selected_box = progress.selected_box;
  end.path_length_m = progress.path_length_m;
  end.shortest_length_m = shortest_length_m;
  end.success_distance_m = success_distance_m;
  const std::vector<GoalObject> goals = oracle.objects_of(spec.goal_categories);
  for (const GoalObject& g : goals)
    end.goals.push_back({g.object_id, g.center.xz(), 0, {0, 0, 0, 0}});
  if (!frame) return end;
  const std::vector<GoalPixels> seen = goal_pixels(*frame, goals);
  for (size_t i = 0; i < goals.size(); ++i) {
    end.goals[i].pixels = seen[i].pixels;
    end.goals[i].box = seen[i].box;
  }
  return end;
}

}  // namespace cogddn::core
