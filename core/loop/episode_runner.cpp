#include "core/loop/episode_runner.h"

#include "core/common/clock.h"
#include "core/loop/episode_stepper.h"

namespace cogddn::core {

const char* failure_reason_name(FailureReason r) {
  switch (r) {
    case FailureReason::None:
      return "";
    case FailureReason::NeverMatched:
      return "never matched";
    case FailureReason::WrongDone:
      return "wrong Done";
    case FailureReason::TimedOut:
      return "timed out";
    case FailureReason::Stuck:
      return "stuck";
    case FailureReason::AgentFailed:
      return "agent failed";
  }
  return "";
}

FailureReason classify_failure(const EpisodeOutcome& o) {
  if (o.score.navigation_success) return FailureReason::None;
  if (!o.records.empty() && !o.records.back().action && o.steps < o.spec.max_steps)
    return FailureReason::AgentFailed;
  if (o.end.called_done)
    return o.ever_matched ? FailureReason::WrongDone : FailureReason::NeverMatched;
  if (!o.ever_matched) return FailureReason::NeverMatched;
  // Out of steps: stuck if the last 20 steps went nowhere.
  const size_t n = o.records.size();
  if (n >= 20 && distance(o.records[n - 20].pose.position, o.records[n - 1].pose.position) < 0.5)
    return FailureReason::Stuck;
  return FailureReason::TimedOut;
}

EpisodeOutcome run_episode(Environment& env, Agent& agent, const Oracle& oracle,
                           const EpisodeSpec& spec, uint64_t episode_seed,
                           const StepCallback& on_step) {
  const auto t_start = SteadyClock::now();
  EpisodeOutcome out;
  out.spec = spec;
  EpisodeStepper stepper(env, agent, spec, episode_seed);
  stepper.reset();
  const std::vector<GoalObject> goals = oracle.objects_of(spec.goal_categories);
  GoalTrail trail(goals);
  while (!stepper.over()) {
    // The frame the step decides on, before stepping replaces it.
    const std::shared_ptr<const Frame> frame = stepper.current().frame;
    StepResult step = stepper.step();
    trail.observe(frame.get(), step.record);
    // Traces keep the step that says why no action came (e.g. a model that failed).
    const bool keep_going = !on_step || on_step(step.record);
    out.records.push_back(std::move(step.record));
    if (!keep_going) break;
  }
  const EpisodeProgress& progress = stepper.progress();
  const double success_m = env.agent_spec().success_distance_m;
  const double shortest =
      oracle.geodesic_to_goal(spec.start.position, spec.goal_categories, success_m).value_or(-1);
  const Observation& last = stepper.current();
  out.steps = progress.steps;
  out.ever_matched = progress.ever_matched;
  out.end = measure_end(oracle, spec, last.frame.get(), last.pose.position, progress, shortest,
                        success_m);
  out.score = score_episode(out.end);
  out.failure = classify_failure(out);
  const StepRecord* done_record =
      out.end.called_done && !out.records.empty() ? &out.records.back() : nullptr;
  if (done_record) out.done = done_choice(*done_record, spec.goal_categories);
  out.cause = failure_cause(failure_reason_name(out.failure), trail, done_record,
                            spec.goal_categories, out.score.nearest_goal_m);
  out.goal_seen_step = trail.first_seen_step();
  agent.observe_outcome(episode_feedback(out.end.called_done, out.score.navigation_success,
                                         done_record, last.frame.get(), goals));
  out.experiences = agent.take_experiences();
  out.wall_ms = ms_since(t_start);
  return out;
}

}  // namespace cogddn::core
