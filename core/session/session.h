// A Session owns one run: its environment, agent, oracle (for metrics only) and records.
// It is thread-safe: commands from any thread are applied in order on the session's own
// worker thread, so a slow decision never blocks the caller (wait on the future, or be
// told through the listener). Reads (status, records, frames, scrubbing) never wait for a
// decision and never call a reasoner.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/env/environment.h"
#include "core/env/oracle.h"
#include "core/eval/episode.h"
#include "core/eval/metrics.h"
#include "core/loop/agent.h"
#include "core/loop/episode_stepper.h"
#include "core/loop/step_record.h"
#include "core/session/command.h"

namespace cogddn::core {

enum class RunState { Ready, Running, Paused, Finished };
const char* run_state_name(RunState s);

struct SessionStatus {
  RunState state = RunState::Ready;
  bool busy = false;  // a command is being applied
  int steps = 0;      // actions executed so far; the current observation is step `steps`
  Pose pose;
  bool called_done = false;
  double path_length_m = 0;
  double shortest_length_m = -1;  // from the start (the oracle's geodesic)
  double nearest_goal_m = 0;
  EpisodeScore score;  // as if the episode ended now
  std::string last_error;
};

// How a command went. `kind` lets the HTTP layer pick a status code.
struct CommandResult {
  enum class Kind { Ok, Invalid, Finished, Cancelled, Failed } kind = Kind::Ok;
  std::string message;
  std::vector<int> steps;  // records this command completed
  SessionStatus status;
  std::optional<StepRecord> record;  // Scrub
  bool ok() const { return kind == Kind::Ok; }
};

struct SessionEvent {
  enum class Kind { Step, CommandDone, EpisodeEnded } kind = Kind::Step;
  int step = 0;
};

struct SessionParts {
  std::unique_ptr<Environment> env;
  std::unique_ptr<Agent> agent;
  std::shared_ptr<const Oracle> oracle;  // metrics only; may be null (no metrics)
  EpisodeSpec spec;
  uint64_t seed = 0;
  // Receives the knowledge-base entries the agent wrote when an episode ends or resets.
  std::function<void(std::vector<KbEntry>)> experience_sink;
};

class Session {
 public:
  explicit Session(SessionParts parts);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Queues a command; Pause and Scrub take effect at once, the others in order.
  std::future<CommandResult> submit(Command command);
  CommandResult execute(Command command) { return submit(std::move(command)).get(); }
  // Called on the worker thread after each step and each command.
  void set_listener(std::function<void(const SessionEvent&)> listener);

  SessionStatus status() const;
  // Records 0..steps: record n holds observation n and, once decided, its action.
  int record_count() const;
  std::optional<StepRecord> record(int n) const;
  std::vector<StepRecord> records(int from, int to) const;  // [from, to), clamped
  std::shared_ptr<const Frame> frame(int n) const;
  const EpisodeSpec& spec() const { return stepper_.spec(); }
  // The trajectory so far (poses of observations 0..steps).
  std::vector<Pose> trajectory() const;

 private:
  void worker();
  CommandResult apply(const Command& c);
  void start_episode();  // reset env and agent, record observation 0
  StepResult step_once(const StepChoice& choice);
  void finish_if_over();
  // How the Done went, for the analytic process (needs the oracle).
  EpisodeFeedback done_feedback() const;
  // Gives the knowledge-base entries the agent wrote so far to the sink (episode end, reset).
  void hand_over_experiences();
  SessionStatus status_locked() const;
  void notify(SessionEvent e);

  std::unique_ptr<Environment> env_;
  std::unique_ptr<Agent> agent_;
  std::shared_ptr<const Oracle> oracle_;
  std::function<void(std::vector<KbEntry>)> sink_;
  EpisodeStepper stepper_;  // worker thread only, but for its constant spec()

  mutable std::mutex mu_;  // guards everything below
  std::vector<StepRecord> records_;
  RunState state_ = RunState::Ready;
  bool busy_ = false;
  EpisodeProgress progress_;  // the stepper's, as of the last completed step
  double shortest_m_ = -1;
  std::string last_error_;
  std::function<void(const SessionEvent&)> listener_;

  std::mutex queue_mu_;
  std::condition_variable queue_cv_;
  std::deque<std::pair<Command, std::promise<CommandResult>>> queue_;
  std::atomic<bool> pause_{false};
  std::atomic<bool> stop_{false};
  std::thread worker_;
};

}  // namespace cogddn::core
