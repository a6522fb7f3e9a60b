#include "core/loop/episode_runner.h"

#include <chrono>
#include <map>

namespace cogddn::core {

const char* failure_reason_name(FailureReason r) {
  switch (r) {
    case FailureReason::None: return "";
    case FailureReason::NeverMatched: return "never matched";
    case FailureReason::WrongDone: return "wrong Done";
    case FailureReason::TimedOut: return "timed out";
    case FailureReason::Stuck: return "stuck";
    case FailureReason::AgentFailed: return "agent failed";
  }
  return "";
}

EpisodeEnd measure_end(const Oracle& oracle, const EpisodeSpec& spec, const Frame* frame, Vec2 position,
                       bool called_done, std::optional<PixelBox> selected_box, double path_length_m,
                       double shortest_length_m, double success_distance_m) {
  EpisodeEnd end;
  end.called_done = called_done;
  end.final_position = position;
  end.selected_box = selected_box;
  end.path_length_m = path_length_m;
  end.shortest_length_m = shortest_length_m;
  end.success_distance_m = success_distance_m;
  std::map<uint32_t, size_t> index;
  for (const GoalObject& g : oracle.objects_of(spec.goal_categories)) {
    index[g.instance_id] = end.goals.size();
    end.goals.push_back({g.object_id, g.center.xz(), 0, {0, 0, 0, 0}});
  }
  if (frame) {
    std::vector<PixelBox> boxes(end.goals.size(), PixelBox{frame->width, frame->height, 0, 0});
    for (int y = 0; y < frame->height; ++y)
      for (int x = 0; x < frame->width; ++x) {
        auto it = index.find(frame->ids[size_t(y) * frame->width + x]);
        if (it == index.end()) continue;
        GoalInView& g = end.goals[it->second];
        PixelBox& b = boxes[it->second];
        b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x + 1), std::max(b.y1, y + 1)};
        g.pixels++;
      }
    for (size_t i = 0; i < end.goals.size(); ++i)
      if (end.goals[i].pixels > 0) end.goals[i].box = boxes[i];
  }
  return end;
}

FailureReason classify_failure(const EpisodeOutcome& o) {
  if (o.score.navigation_success) return FailureReason::None;
  if (!o.records.empty() && !o.records.back().action && o.steps < o.spec.max_steps) return FailureReason::AgentFailed;
  if (o.end.called_done) return o.ever_matched ? FailureReason::WrongDone : FailureReason::NeverMatched;
  if (!o.ever_matched) return FailureReason::NeverMatched;
  // Out of steps: stuck if the last 20 steps went nowhere.
  const size_t n = o.records.size();
  if (n >= 20 && distance(o.records[n - 20].pose.position, o.records[n - 1].pose.position) < 0.5)
    return FailureReason::Stuck;
  return FailureReason::TimedOut;
}

EpisodeOutcome run_episode(Environment& env, Agent& agent, const Oracle& oracle, const EpisodeSpec& spec,
                           uint64_t episode_seed, const StepCallback& on_step) {
  const auto t_start = std::chrono::steady_clock::now();
  EpisodeOutcome out;
  out.spec = spec;
  env.reset(spec.start);
  agent.reset(spec.demand, episode_seed);
  const double success_m = env.agent_spec().success_distance_m;
  const double step_m = env.agent_spec().move_step_m;
  double path = 0;
  bool done = false;
  std::optional<PixelBox> selected;
  Observation obs;
  for (int step = 0; step <= spec.max_steps; ++step) {
    auto t0 = std::chrono::steady_clock::now();
    obs = env.observe();
    const double observe_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (step == spec.max_steps) break;  // the final observation is measured, not decided on
    StepRecord rec = agent.decide(obs);
    rec.timings.observe_ms = observe_ms;
    out.ever_matched = out.ever_matched || !rec.matched.empty();
    if (!rec.action) {
      rec.action_success = false;
      rec.action_message = "the agent produced no action";
      if (on_step) on_step(rec);  // traces keep the step that says why (e.g. a model that failed)
      out.records.push_back(std::move(rec));
      break;
    }
    t0 = std::chrono::steady_clock::now();
    const ActResult r = env.act(*rec.action);
    rec.timings.act_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    rec.action_success = r.success;
    rec.action_message = r.message;
    agent.observe_result(rec, r);
    ++out.steps;
    if (*rec.action == Action::MoveAhead && r.success) path += step_m;
    const bool keep_going = !on_step || on_step(rec);
    if (*rec.action == Action::Done) {
      done = true;
      selected = rec.selected_box;
    }
    out.records.push_back(std::move(rec));
    if (done) break;  // Done changes nothing: `obs` is already the final view
    if (!keep_going) {
      obs = env.observe();
      break;
    }
  }
  const double shortest = oracle.geodesic_to_goal(spec.start.position, spec.goal_categories, success_m).value_or(-1);
  out.end = measure_end(oracle, spec, obs.frame.get(), obs.pose.position, done, selected, path, shortest, success_m);
  out.score = score_episode(out.end);
  out.failure = classify_failure(out);
  out.experiences = agent.take_experiences();
  out.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  return out;
}

}  // namespace cogddn::core
