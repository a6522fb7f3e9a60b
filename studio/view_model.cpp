#include "studio/view_model.h"

#include <algorithm>
#include <chrono>

#include "studio/instance_pick.h"

namespace cogddn::studio {

namespace {

constexpr double kKbCheckIntervalMs = 500;

bool ready(const std::future<core::CommandResult>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

ViewModel::ViewModel(StudioOptions options)
    : options_(std::move(options)),
      host_(RunHostSpec{options_.factory, options_.kb, options_.parts_hook}) {
  if (options_.kb) {
    kb_browser_ = std::make_unique<KbBrowser>(*options_.kb, options_.kb_page_size);
    kb_editor_ = std::make_unique<KbEditor>(*options_.kb);
    kb_browser_->refresh();
  }
}

// The RunHost member closes the run off this thread; commands still queued are cancelled.
ViewModel::~ViewModel() = default;

core::Session* ViewModel::session() const {
  const LoadedRun* r = host_.run();
  return r && !host_.loading() ? r->session.get() : nullptr;
}

// [Frame] ------------------------------------------------------------------------------

void ViewModel::tick(double now_ms) {
  if (host_.poll()) on_run_loaded();
  if (now_ms >= next_kb_check_ms_ && options_.kb) {
    next_kb_check_ms_ = now_ms + kKbCheckIntervalMs;
    check_kb();
  }
  core::Session* s = session();
  if (!s) return;

  bool reset_done = false;
  for (size_t i = 0; i < pending_.size();) {
    if (!ready(pending_[i].result)) {
      ++i;
      continue;
    }
    const core::CommandKind kind = pending_[i].kind;
    const core::CommandResult result = pending_[i].result.get();
    pending_.erase(pending_.begin() + long(i));
    if (kind == core::CommandKind::Reset) reset_done = true;
    on_result(kind, result);
  }
  sync_steps(reset_done);
  if (reset_done) shown_step_ = -1;  // step k is a different record after a reset
  status_ = s->status();

  if (playing_ && status_.state == core::RunState::Finished && pending_.empty()) playing_ = false;
  if (playing_) {
    if (speed_ >= kMaxSpeed) {
      if (!run_in_flight_ && pending_.empty()) {
        run_in_flight_ = true;
        submit(core::Command::run());
      }
    } else if (pending_.empty() && now_ms >= next_step_ms_) {
      next_step_ms_ = now_ms + 1000.0 / speed_;
      submit(core::Command::agent_step());
    }
  }
  refresh_selection();
}

void ViewModel::on_result(core::CommandKind kind, const core::CommandResult& result) {
  if (kind == core::CommandKind::Run) run_in_flight_ = false;
  using Kind = core::CommandResult::Kind;
  switch (result.kind) {
    case Kind::Ok:
      if (kind == core::CommandKind::Reset) notice_ = {"back at step 0", false};
      break;
    case Kind::Finished:
      playing_ = false;
      notice_ = {result.message, false};
      break;
    case Kind::Cancelled:
      break;
    case Kind::Invalid:
    case Kind::Failed:
      playing_ = false;
      notice_ = {std::string(core::command_kind_name(kind)) + ": " + result.message, true};
      break;
  }
}

void ViewModel::on_run_loaded() {
  ++run_generation_;
  pending_.clear();
  playing_ = false;
  run_in_flight_ = false;
  picked_box_.reset();
  selected_record_.reset();
  previous_record_.reset();
  shown_step_ = -1;
  selected_ = 0;
  following_ = true;
  follow_newest_ = false;
  steps_.clear();
  if (const LoadedRun* r = host_.run(); r && host_.error().empty()) {
    notice_ = {"run ready: " + r->spec.house + ", \"" + r->spec.demand + "\"", false};
    sync_steps(true);
    status_ = r->session->status();
    refresh_selection();
  } else {
    notice_ = {host_.error(), true};
  }
}

void ViewModel::sync_steps(bool full) {
  core::Session* s = session();
  if (!s) return;
  const int count = s->record_count();
  if (full || count < int(steps_.size())) steps_.clear();
  // The newest known record was undecided and may have been decided since.
  const int first = std::max(0, int(steps_.size()) - 1);
  if (count == int(steps_.size()) && !steps_.empty() && steps_.back().decided) return;
  const std::vector<core::StepRecord> fresh = s->records(first, count);
  if (fresh.empty()) return;
  steps_.resize(size_t(first));
  for (const core::StepRecord& r : fresh)
    steps_.push_back({r.process, r.pose, r.action.has_value(), r.action_success});
  ++steps_version_;
}

std::string ViewModel::window_title() const {
  std::string title = "CogDDN Studio";
  if (loading()) return title + " - loading";
  const LoadedRun* r = run();
  if (!r) return title;
  return title + " - " + house_ref(r->setup) + " - step " + std::to_string(selected_) + " of " +
         std::to_string(status_.steps) + " shown";
}

// [Commands] ---------------------------------------------------------------------------

void ViewModel::submit(core::Command command) {
  core::Session* s = session();
  if (!s) return;
  ++command_counts_[size_t(command.kind)];
  pending_.push_back({command.kind, s->submit(command)});
}

void ViewModel::start_run() {
  pause();
  if (!host_.load(setup_)) {
    notice_ = {"a run is still loading", true};
    return;
  }
  pending_.clear();
  notice_ = {"loading " + house_ref(setup_) + " ...", false};
}

void ViewModel::step_agent() {
  if (!session()) return;
  pause();
  following_ = true;
  follow_newest_ = false;
  submit(core::Command::agent_step());
}

void ViewModel::play() {
  if (!session() || status_.state == core::RunState::Finished) return;
  playing_ = true;
  following_ = true;
  follow_newest_ = false;
  next_step_ms_ = 0;
}

void ViewModel::pause() {
  playing_ = false;
  if (run_in_flight_) submit(core::Command::pause());
}

void ViewModel::set_speed(float steps_per_s) {
  const float before = speed_;
  speed_ = std::clamp(steps_per_s, kMinSpeed, kMaxSpeed);
  // Leaving "max" stops the Run command; paced steps take over on the next tick.
  if (before >= kMaxSpeed && speed_ < kMaxSpeed && run_in_flight_) submit(core::Command::pause());
}

void ViewModel::reset() {
  if (!session()) return;
  pause();
  picked_box_.reset();
  following_ = true;
  follow_newest_ = false;
  submit(core::Command::reset());
}

void ViewModel::run_steps(int n) {
  if (!session() || n <= 0) return;
  playing_ = false;
  following_ = true;
  follow_newest_ = false;
  run_in_flight_ = true;
  submit(core::Command::run(n));
}

// [Selection] --------------------------------------------------------------------------

int ViewModel::follow_target() const {
  const int latest = latest_step();
  if (latest <= 0) return 0;
  // After manual control, or once scrubbed to the end, the person wants to see where the
  // agent is now; after a decision, the frame it was made on, with its detections and thought.
  if (follow_newest_) return latest;
  return steps_[size_t(latest - 1)].process == core::StepProcess::Manual ? latest : latest - 1;
}

void ViewModel::scrub(int step) {
  if (steps_.empty()) return;
  selected_ = std::clamp(step, 0, latest_step());
  following_ = selected_ >= latest_step();
  follow_newest_ = following_;
  refresh_selection();
}

void ViewModel::follow_latest() {
  following_ = true;
  follow_newest_ = false;
  refresh_selection();
}

std::optional<core::StepRecord> ViewModel::scrub_record(int step) {
  core::Session* s = session();
  if (!s) return std::nullopt;
  ++command_counts_[size_t(core::CommandKind::Scrub)];
  core::CommandResult r = s->submit(core::Command::scrub(step)).get();  // answered at once
  return r.ok() ? std::move(r.record) : std::nullopt;
}

void ViewModel::refresh_selection() {
  if (steps_.empty()) return;
  if (following_) selected_ = follow_target();
  selected_ = std::clamp(selected_, 0, latest_step());
  if (shown_step_ == selected_ && shown_version_ == steps_version_) return;
  // Only records from the selected one on can have changed; skip the read when neither did.
  const bool stale = shown_step_ != selected_ || !selected_record_ || !selected_record_->action;
  if (!stale) {
    shown_version_ = steps_version_;
    return;
  }
  selected_record_ = scrub_record(selected_);
  shown_step_ = selected_;
  shown_version_ = steps_version_;
  thought_is_previous_ = selected_record_ && !selected_record_->action && selected_ > 0;
  previous_record_ = thought_is_previous_ ? scrub_record(selected_ - 1) : std::nullopt;
}

sim::TopdownOverlay ViewModel::topdown_overlay() const {
  sim::TopdownOverlay o;
  const LoadedRun* r = run();
  if (!r) return o;
  o.goal_objects = r->goal_objects;
  for (int i = 0; i <= selected_ && i < int(steps_.size()); ++i)
    o.trajectory.push_back(steps_[size_t(i)].pose.position);
  if (selected_ < int(steps_.size())) o.agent = steps_[size_t(selected_)].pose;
  return o;
}

// [Manual control] ---------------------------------------------------------------------

bool ViewModel::can_act() const {
  return session() && status_.state != core::RunState::Finished;
}

void ViewModel::act(core::Action action) {
  if (!can_act()) return;
  pause();
  following_ = true;
  follow_newest_ = false;
  std::optional<core::PixelBox> box;
  if (action == core::Action::Done) box = picked_box_;
  submit(core::Command::act(action, box));
  picked_box_.reset();
}

void ViewModel::pick_box_at(int x, int y) {
  if (!selected_record_ || !selected_record_->frame || selected_ != latest_step()) {
    notice_ = {"pick Done's object on the newest step (" + std::to_string(latest_step()) + ")",
               true};
    return;
  }
  picked_box_ = object_box_at(*selected_record_->frame, selected_record_->labels, x, y);
  notice_ = picked_box_
                ? Notice{"Done will select " + describe_pixel(*selected_record_->frame,
                                                              selected_record_->labels, x, y),
                         false}
                : Notice{"no object there (walls, floors and doors cannot be selected)", true};
}

// [Knowledge base] ---------------------------------------------------------------------

bool ViewModel::open_kb_entry(int64_t id) {
  if (!kb_editor_) return false;
  if (kb_editor_->dirty() && kb_editor_->loaded() && kb_editor_->loaded()->id != id) {
    notice_ = {"save or discard the changes to entry " + std::to_string(kb_editor_->loaded()->id) +
                   " first",
               true};
    return false;
  }
  if (auto opened = kb_editor_->open(id); !opened) {
    notice_ = {opened.error().message(), true};
    return false;
  }
  return true;
}

void ViewModel::check_kb() {
  if (!options_.kb) return;
  auto version = options_.kb->data_version();
  const uint64_t local = options_.kb->local_commits();
  if (!version) return;  // busy: next time
  if (*version == kb_data_version_ && local == kb_local_commits_) return;
  kb_data_version_ = *version;
  kb_local_commits_ = local;
  kb_browser_->refresh();
  kb_editor_->check_for_changes();
}

}  // namespace cogddn::studio
