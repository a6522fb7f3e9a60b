// The one step loop. An EpisodeStepper drives one episode of an Environment with an Agent:
// each step() decides on the current observation (the agent, or a person's action), acts,
// tells the agent what happened and observes the next view. core::run_episode (the CLI's
// `run`, evaluations, replay) and core::Session (the studios, the HTTP API) both take
// their steps here, so a step means the same thing everywhere.
#pragma once

#include <optional>
#include <string>

#include "core/env/environment.h"
#include "core/env/oracle.h"
#include "core/eval/episode.h"
#include "core/eval/metrics.h"
#include "core/loop/agent.h"
#include "core/loop/step_record.h"

namespace cogddn::core {

// Who chooses the next action: the agent (no manual action) or a person.
struct StepChoice {
  std::optional<Action> manual;
  std::optional<PixelBox> selected_box;  // with a manual Done
};

// How an episode stands: what the metrics need besides the final view.
struct EpisodeProgress {
  int steps = 0;  // actions executed
  double path_length_m = 0;
  bool called_done = false;
  std::optional<PixelBox> selected_box;  // chosen at Done
  bool ever_matched = false;             // some decision matched an object to the demand
  bool agent_failed = false;             // the agent could decide no action
};

// What one step did.
struct StepResult {
  enum class Kind {
    Acted,     // the record's action was executed and the next view observed
    NoAction,  // the agent decided no action (a failed model call): the episode ends
    Over,      // the episode had already ended: nothing happened
  } kind = Kind::Acted;
  StepRecord record;  // Acted and NoAction: the decision on the observation, and its result
  std::string error;  // NoAction and Over: why no action was taken
  bool acted() const { return kind == Kind::Acted; }
};

class EpisodeStepper {
 public:
  // Drives `env` and `agent` (both outlive the stepper) through episode `spec`.
  EpisodeStepper(Environment& env, Agent& agent, const EpisodeSpec& spec, uint64_t episode_seed);

  // Resets the environment and the agent and observes observation 0.
  void reset();
  // Decides on the current observation, acts and observes the next one (after Done the
  // view stays the final one: Done changes nothing).
  StepResult step(const StepChoice& choice = {});

  // The observation the next step decides on (after Done, the final view, numbered as the
  // observation after the last action).
  const Observation& current() const { return current_; }
  // Done was called, the agent could not decide, or the step limit is reached.
  bool over() const;
  const EpisodeProgress& progress() const { return progress_; }
  const EpisodeSpec& spec() const { return spec_; }

 private:
  void observe();
  StepRecord decide(const StepChoice& choice);

  Environment& env_;
  Agent& agent_;
  const EpisodeSpec spec_;
  const uint64_t seed_;
  Observation current_;
  double current_observe_ms_ = 0;
  EpisodeProgress progress_;
};

// A goal object's pixels in a frame and their tight box ({0, 0, 0, 0} when it has none).
struct GoalPixels {
  long pixels = 0;
  PixelBox box{0, 0, 0, 0};
};
// Every goal's pixels in `frame`, in one pass over its id buffer (goals in order).
std::vector<GoalPixels> goal_pixels(const Frame& frame, const std::vector<GoalObject>& goals);

// The metrics' view of an episode as it stands: goal objects with their pixels in `frame`.
EpisodeEnd measure_end(const Oracle& oracle, const EpisodeSpec& spec, const Frame* frame,
                       Vec2 position, const EpisodeProgress& progress, double shortest_length_m,
                       double success_distance_m);

}  // namespace cogddn::core
