#include "core/session/session.h"

#include <algorithm>
#include <chrono>

#include "core/loop/episode_runner.h"

namespace cogddn::core {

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
      spec_(std::move(parts.spec)),
      seed_(parts.seed),
      sink_(std::move(parts.experience_sink)) {
  if (!env_ || !agent_) throw std::invalid_argument("Session needs an environment and an agent");
  if (oracle_)
    shortest_m_ = oracle_
                      ->geodesic_to_goal(spec_.start.position, spec_.goal_categories,
                                         env_->agent_spec().success_distance_m)
                      .value_or(-1);
  start_episode();
  worker_ = std::thread([this] { worker(); });
}

Session::~Session() {
  stop_ = true;
  pause_ = true;
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  // Whatever the agent learnt in an unfinished episode is still worth keeping.
  if (sink_) {
    auto entries = agent_->take_experiences();
    if (!entries.empty()) sink_(std::move(entries));
  }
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
  env_->reset(spec_.start);
  agent_->reset(spec_.demand, seed_);
  std::lock_guard<std::mutex> lock(mu_);
  records_.clear();
  state_ = RunState::Ready;
  called_done_ = false;
  path_m_ = 0;
  selected_.reset();
  last_error_.clear();
  pause_ = false;
  StepRecord first;
  current_ = env_->observe();
  first.step = 0;
  first.pose = current_.pose;
  first.frame = current_.frame;
  first.labels = current_.labels;
  records_.push_back(std::move(first));
}

bool Session::step_once(std::optional<Action> manual, std::optional<PixelBox> box,
                        std::string& error) {
  int n;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (state_ == RunState::Finished) {
      error = called_done_ ? "the episode has ended with Done"
                           : "the episode has reached its step limit";
      return false;
    }
    n = int(records_.size()) - 1;
  }
  const Observation obs = current_;
  StepRecord rec;
  if (manual) {
    rec = record_of(obs);
    rec.step = n;
    rec.process = StepProcess::Manual;
    rec.action = manual;
    rec.thought.decision = {*manual};
    rec.thought.reasoning = "Chosen by hand.";
    if (*manual == Action::Done) rec.selected_box = box;
  } else {
    rec = agent_->decide(obs);
    if (!rec.action) {
      error = "the agent could not decide: " +
              (rec.thought.reasoning.empty() ? rec.thought.description : rec.thought.reasoning);
      std::lock_guard<std::mutex> lock(mu_);
      records_[size_t(n)] = std::move(rec);
      state_ = RunState::Finished;
      return false;
    }
  }
  rec.timings.observe_ms = current_observe_ms_;
  auto t0 = std::chrono::steady_clock::now();
  const ActResult r = env_->act(*rec.action);
  rec.timings.act_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  rec.action_success = r.success;
  rec.action_message = r.message;
  if (manual)
    agent_->observe_manual(obs, *manual, r);
  else
    agent_->observe_result(rec, r);

  StepRecord next;
  t0 = std::chrono::steady_clock::now();
  if (*rec.action != Action::Done) current_ = env_->observe();
  current_observe_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  next.step = n + 1;
  next.pose = current_.pose;
  next.frame = current_.frame;
  next.labels = current_.labels;
  next.last_action_success = current_.last_action_success;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (*rec.action == Action::MoveAhead && r.success) path_m_ += env_->agent_spec().move_step_m;
    if (*rec.action == Action::Done) called_done_ = true, selected_ = rec.selected_box;
    records_[size_t(n)] = std::move(rec);
    records_.push_back(std::move(next));
  }
  finish_if_over();
  notify({SessionEvent::Kind::Step, n});
  return true;
}

void Session::finish_if_over() {
  bool ended = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (state_ != RunState::Finished &&
        (called_done_ || int(records_.size()) - 1 >= spec_.max_steps)) {
      state_ = RunState::Finished;
      ended = true;
    }
  }
  if (ended) {
    if (sink_) {
      auto entries = agent_->take_experiences();
      if (!entries.empty()) sink_(std::move(entries));
    }
    notify({SessionEvent::Kind::EpisodeEnded, 0});
  }
}

CommandResult Session::apply(const Command& c) {
  CommandResult r;
  std::string error;
  auto done_steps = [&](int before) {
    std::lock_guard<std::mutex> lock(mu_);
    for (int i = before; i + 1 < int(records_.size()); ++i) r.steps.push_back(i);
  };
  const int before = record_count() - 1;
  switch (c.kind) {
    case CommandKind::Reset:
      if (sink_) {
        auto entries = agent_->take_experiences();
        if (!entries.empty()) sink_(std::move(entries));
      }
      start_episode();
      break;
    case CommandKind::StepAction:
      if (!c.action) {
        r.kind = CommandResult::Kind::Invalid;
        r.message = "a manual step needs an action (" + action_list() + ")";
      } else if (!step_once(c.action, c.selected_box, error)) {
        r.kind = CommandResult::Kind::Finished;
        r.message = error;
      }
      break;
    case CommandKind::StepAgent:
      if (!step_once(std::nullopt, std::nullopt, error)) {
        std::lock_guard<std::mutex> lock(mu_);
        r.kind =
            records_.back().action || called_done_ || int(records_.size()) - 1 >= spec_.max_steps
                ? CommandResult::Kind::Finished
                : CommandResult::Kind::Failed;
        r.message = error;
      }
      break;
    case CommandKind::Run: {
      pause_ = false;
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (state_ != RunState::Finished) state_ = RunState::Running;
      }
      int taken = 0;
      while (!pause_ && !stop_ && (c.max_steps <= 0 || taken < c.max_steps)) {
        if (!step_once(std::nullopt, std::nullopt, error)) break;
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
  s.called_done = called_done_;
  s.path_length_m = path_m_;
  s.shortest_length_m = shortest_m_;
  s.last_error = last_error_;
  if (oracle_) {
    const EpisodeEnd end =
        measure_end(*oracle_, spec_, records_.back().frame.get(), s.pose.position, called_done_,
                    selected_, path_m_, shortest_m_, env_->agent_spec().success_distance_m);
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
