#include "core/session/session.h"

#include "core/loop/failure_cause.h"

#include <algorithm>

namespace cogddn::core {

namespace {

template <class T>
T& checked(const std::unique_ptr<T>& p) {
  if (!p) throw std::invalid_argument("Session needs an environment and an agent");
  return *p;
}

}  // namespace

const char* command_kind_name(CommandKind k) {
  switch (k) {
    case CommandKind::Reset:
      return "reset";
    case CommandKind::StepAction:
      return "step-action";
    case CommandKind::StepAgent:
      return "step-agent";
    case CommandKind::Run:
      return "run";
    case CommandKind::Pause:
      return "pause";
    case CommandKind::Scrub:
      return "scrub";
  }
  return "?";
}

const char* run_state_name(RunState s) {
  switch (s) {
    case RunState::Ready:
      return "ready";
    case RunState::Running:
      return "running";
    case RunState::Paused:
      return "paused";
    case RunState::Finished:
      return "finished";
  }
  return "?";
}

Session::Session(SessionParts parts)
    : env_(std::move(parts.env)),
      agent_(std::move(parts.agent)),
      oracle_(std::move(parts.oracle)),
      sink_(std::move(parts.experience_sink)),
      stepper_(checked(env_), checked(agent_), parts.spec, parts.seed) {
  if (oracle_)
    shortest_m_ = oracle_
                      ->geodesic_to_goal(spec().start.position, spec().goal_categories,
                                         env_->agent_spec().success_distance_m)
                      .value_or(-1);
  start_episode();
  worker_ = std::thread([this] { worker(); });
}

Session::~Session() {
  {
    // Under the queue's lock: a worker between its check and its wait would miss the wakeup.
    std::lock_guard<std::mutex> lock(queue_mu_);
    stop_ = true;
  }
  pause_ = true;
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  // Whatever the agent learnt in an unfinished episode is still worth keeping.
  hand_over_experiences();
  std::lock_guard<std::mutex> lock(queue_mu_);
  for (auto& [cmd, promise] : queue_) {
    CommandResult r;
    r.kind = CommandResult::Kind::Cancelled;
    r.message = "the run was closed";
    promise.set_value(std::move(r));
  }
}

std::future<CommandResult> Session::submit(Command command) {
  std::promise<CommandResult> promise;
  auto future = promise.get_future();
  if (command.kind == CommandKind::Scrub) {
    CommandResult r;
    std::lock_guard<std::mutex> lock(mu_);
    if (command.step < 0 || command.step >= int(records_.size())) {
      r.kind = CommandResult::Kind::Invalid;
      r.message = "no step " + std::to_string(command.step) + " (the run has steps 0.." +
                  std::to_string(int(records_.size()) - 1) + ")";
    } else {
      r.record = records_[size_t(command.step)];
    }
    r.status = status_locked();
    promise.set_value(std::move(r));
    return future;
  }
  if (command.kind == CommandKind::Pause) pause_ = true;
  {
    std::lock_guard<std::mutex> lock(queue_mu_);
    queue_.emplace_back(std::move(command), std::move(promise));
  }
  queue_cv_.notify_one();
  return future;
}

void Session::set_listener(std::function<void(const SessionEvent&)> listener) {
  std::lock_guard<std::mutex> lock(mu_);
  listener_ = std::move(listener);
}

void Session::notify(SessionEvent e) {
  std::function<void(const SessionEvent&)> l;
  {
    std::lock_guard<std::mutex> lock(mu_);
    l = listener_;
  }
  if (l) l(e);
}

void Session::worker() {
  while (true) {
    std::pair<Command, std::promise<CommandResult>> item;
    {
      std::unique_lock<std::mutex> lock(queue_mu_);
      queue_cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      busy_ = true;
    }
    CommandResult r = apply(item.first);
    {
      std::lock_guard<std::mutex> lock(mu_);
      busy_ = false;
      if (!r.ok()) last_error_ = r.message;
      r.status = status_locked();
    }
    item.second.set_value(std::move(r));
    notify({SessionEvent::Kind::CommandDone, 0});
  }
}

void Session::start_episode() {
  stepper_.reset();
  std::lock_guard<std::mutex> lock(mu_);
  records_.clear();
  state_ = RunState::Ready;
  progress_ = stepper_.progress();
  last_error_.clear();
  pause_ = false;
  records_.push_back(record_of(stepper_.current()));
}

StepResult Session::step_once(const StepChoice& choice) {
  int n;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (state_ == RunState::Finished) {
      StepResult over;
      over.kind = progress_.agent_failed ? StepResult::Kind::NoAction : StepResult::Kind::Over;
      over.error = progress_.called_done ? "the episode has ended with Done"
                                         : "the episode has reached its step limit";
      return over;
    }
    n = int(records_.size()) - 1;
  }
  StepResult r = stepper_.step(choice);
  if (r.kind == StepResult::Kind::Over) return r;
  {
    std::lock_guard<std::mutex> lock(mu_);
    progress_ = stepper_.progress();
    records_[size_t(n)] = std::move(r.record);
    if (r.kind == StepResult::Kind::NoAction) {
      state_ = RunState::Finished;  // the record says why; no observation follows it
      return r;
    }
    records_.push_back(record_of(stepper_.current()));
  }
  r.record = {};
  finish_if_over();
  notify({SessionEvent::Kind::Step, n});
  return r;
}

void Session::hand_over_experiences() {
  if (!sink_) return;
  auto entries = agent_->take_experiences();
  if (!entries.empty()) sink_(std::move(entries));
}

EpisodeFeedback Session::done_feedback() const {
  const bool succeeded = status().score.navigation_success;
  std::lock_guard<std::mutex> lock(mu_);
  // The last record is the observation after Done, the one before it the Done itself.
  const StepRecord* done = records_.size() >= 2 ? &records_[records_.size() - 2] : nullptr;
  const Frame* after = records_.empty() ? nullptr : records_.back().frame.get();
  return episode_feedback(true, succeeded, done, after,
                          oracle_->objects_of(spec().goal_categories));
}

void Session::finish_if_over() {
  bool ended = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (state_ != RunState::Finished && stepper_.over()) {
      state_ = RunState::Finished;
      ended = true;
    }
  }
  if (ended) {
    // The analytic process learns how a Done went (stop entries) when the run can score it.
    if (oracle_ && progress_.called_done) agent_->observe_outcome(done_feedback());
    hand_over_experiences();
    notify({SessionEvent::Kind::EpisodeEnded, 0});
  }
}

CommandResult Session::apply(const Command& c) {
  CommandResult r;
  auto done_steps = [&](int before) {
    std::lock_guard<std::mutex> lock(mu_);
    for (int i = before; i + 1 < int(records_.size()); ++i) r.steps.push_back(i);
  };
  auto fail = [&](const StepResult& step) {
    r.kind = step.kind == StepResult::Kind::NoAction ? CommandResult::Kind::Failed
                                                     : CommandResult::Kind::Finished;
    r.message = step.error;
  };
  const int before = record_count() - 1;
  switch (c.kind) {
    case CommandKind::Reset:
      hand_over_experiences();
      start_episode();
      break;
    case CommandKind::StepAction:
      if (!c.action) {
        r.kind = CommandResult::Kind::Invalid;
        r.message = "a manual step needs an action (" + action_list() + ")";
      } else if (const StepResult step = step_once({c.action, c.selected_box}); !step.acted()) {
        r.kind = CommandResult::Kind::Finished;
        r.message = step.error;
      }
      break;
    case CommandKind::StepAgent:
      if (const StepResult step = step_once({}); !step.acted()) fail(step);
      break;
    case CommandKind::Run: {
      pause_ = false;
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (state_ != RunState::Finished) state_ = RunState::Running;
      }
      int taken = 0;
      std::string error;
      while (!pause_ && !stop_ && (c.max_steps <= 0 || taken < c.max_steps)) {
        const StepResult step = step_once({});
        if (!step.acted()) {
          error = step.error;
          break;
        }
        ++taken;
      }
      std::lock_guard<std::mutex> lock(mu_);
      if (state_ == RunState::Running) state_ = pause_ ? RunState::Paused : RunState::Ready;
      if (taken == 0 && !error.empty()) {
        r.kind = CommandResult::Kind::Finished;
        r.message = error;
      }
      break;
    }
    case CommandKind::Pause: {
      pause_ = false;
      std::lock_guard<std::mutex> lock(mu_);
      if (state_ == RunState::Running || state_ == RunState::Ready) state_ = RunState::Paused;
      break;
    }
    case CommandKind::Scrub:
      break;  // answered in submit()
  }
  done_steps(before);
  return r;
}

SessionStatus Session::status_locked() const {
  SessionStatus s;
  s.state = state_;
  s.busy = busy_;
  s.steps = int(records_.size()) - 1;
  s.pose = records_.back().pose;
  s.called_done = progress_.called_done;
  s.path_length_m = progress_.path_length_m;
  s.shortest_length_m = shortest_m_;
  s.last_error = last_error_;
  if (oracle_) {
    const EpisodeEnd end =
        measure_end(*oracle_, spec(), records_.back().frame.get(), s.pose.position, progress_,
                    shortest_m_, env_->agent_spec().success_distance_m);
    s.score = score_episode(end);
    s.nearest_goal_m = s.score.nearest_goal_m;
  }
  return s;
}

SessionStatus Session::status() const {
  std::lock_guard<std::mutex> lock(mu_);
  return status_locked();
}

int Session::record_count() const {
  std::lock_guard<std::mutex> lock(mu_);
  return int(records_.size());
}

std::optional<StepRecord> Session::record(int n) const {
  std::lock_guard<std::mutex> lock(mu_);
  if (n < 0 || n >= int(records_.size())) return std::nullopt;
  return records_[size_t(n)];
}

std::vector<StepRecord> Session::records(int from, int to) const {
  std::lock_guard<std::mutex> lock(mu_);
  from = std::clamp(from, 0, int(records_.size()));
  to = std::clamp(to, from, int(records_.size()));
  return {records_.begin() + from, records_.begin() + to};
}

std::shared_ptr<const Frame> Session::frame(int n) const {
  std::lock_guard<std::mutex> lock(mu_);
  if (n < 0 || n >= int(records_.size())) return nullptr;
  return records_[size_t(n)].frame;
}

std::vector<Pose> Session::trajectory() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<Pose> out;
  for (const StepRecord& r : records_) out.push_back(r.pose);
  return out;
}

}  // namespace cogddn::core
