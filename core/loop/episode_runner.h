// Runs one episode to Done or the step limit through the one step loop (EpisodeStepper),
// yielding a StepRecord per step, and scores it with the Oracle (only the scoring sees it;
// the agent never does).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/env/environment.h"
#include "core/env/oracle.h"
#include "core/eval/episode.h"
#include "core/eval/metrics.h"
#include "core/loop/agent.h"
#include "core/loop/episode_stepper.h"
#include "core/loop/failure_cause.h"

namespace cogddn::core {

// Why an episode failed, as result files report it ("" on success).
enum class FailureReason { None, NeverMatched, WrongDone, TimedOut, Stuck, AgentFailed };
const char* failure_reason_name(FailureReason r);

struct EpisodeOutcome {
  EpisodeSpec spec;
  std::vector<StepRecord> records;
  EpisodeEnd end;  // what the metrics saw
  EpisodeScore score;
  FailureReason failure = FailureReason::None;
  std::string cause;               // failure_cause: "" on success
  int goal_seen_step = -1;         // the first step a goal object was in view (-1: never)
  std::optional<DoneChoice> done;  // what the agent stopped at, when it called Done
  int steps = 0;                   // actions executed
  bool ever_matched = false;
  double wall_ms = 0;
  std::vector<KbEntry> experiences;  // written by the agent, for the merge
};

// Called after every step with the record (its action executed), and once with the last
// record when the agent could decide no action (a failed model call); return false to stop.
using StepCallback = std::function<bool(const StepRecord&)>;

// Runs `spec` in `env` with `agent` (reset here). The oracle scores it at the end.
EpisodeOutcome run_episode(Environment& env, Agent& agent, const Oracle& oracle,
                           const EpisodeSpec& spec, uint64_t episode_seed,
                           const StepCallback& on_step = nullptr);

// Decides why a finished, unsuccessful episode failed.
FailureReason classify_failure(const EpisodeOutcome& outcome);

}  // namespace cogddn::core
