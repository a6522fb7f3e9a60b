// The studio's state, without GL or ImGui: the run and the commands issued to its Session,
// the step on screen (following the run, or scrubbed back), play / pause / speed, manual
// control, the panels' switches and layout, and the knowledge-base browser and editor.
// Panels draw from it and call it; tests drive it without a window.
//
// Sections: [Frame] [Run] [Commands] [Selection] [Manual control] [Panels] [Knowledge base]
//
// Threading: call everything from one thread (the UI's). Decisions run on the Session's
// worker thread and loading on a helper thread; tick() collects their results without
// waiting, so a frame never blocks on a reasoner.
#pragma once

#include <array>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/kb/store.h"
#include "core/session/session.h"
#include "sim/env/run_factory.h"
#include "sim/render/topdown.h"
#include "studio/kb_browser.h"
#include "studio/kb_editor.h"
#include "studio/layout.h"
#include "studio/run_host.h"
#include "studio/run_setup.h"

namespace cogddn::studio {

struct StudioOptions {
  std::shared_ptr<sim::RunFactory> factory;
  std::shared_ptr<core::KbStore> kb;  // may be null: the knowledge-base panel says how to open one
  PartsHook parts_hook;               // optional, see run_host.h
  int kb_page_size = 25;
};

enum class FrameView { Rgb, Depth, Ids };

struct EgoPanelState {
  FrameView view = FrameView::Rgb;
  bool boxes = true;   // detection boxes with categories and distances
  bool labels = true;  // the category text on the boxes
  bool truth = false;  // detections against the frame's exact ones: TP, FP, miss
};

struct ThoughtPanelState {
  bool raw_exchanges = false;  // the prompts and replies behind D, R, S
};

// Play speeds in decisions per second; kMaxSpeed runs as fast as the session can (one
// Run command instead of paced single decisions).
inline constexpr float kMinSpeed = 0.25f;
inline constexpr float kMaxSpeed = 20.f;

// A line for the status bar: what the last command or load did.
struct Notice {
  std::string text;
  bool error = false;
};

// One recorded step as the timeline needs it.
struct StepSummary {
  core::StepProcess process = core::StepProcess::None;
  core::Pose pose;
  bool decided = false;  // has an action (the newest observation has none yet)
  bool success = true;   // the action worked
};

class ViewModel {
 public:
  explicit ViewModel(StudioOptions options);
  ~ViewModel();
  ViewModel(const ViewModel&) = delete;
  ViewModel& operator=(const ViewModel&) = delete;

  // [Frame] ----------------------------------------------------------------------------
  // Collects a finished load and finished commands, refreshes what is shown, issues the
  // next decision while playing, and notices knowledge-base changes made elsewhere.
  // `now_ms` is a monotonic clock in milliseconds (tests pass their own).
  void tick(double now_ms);

  // [Run] ------------------------------------------------------------------------------
  RunSetup& setup() { return setup_; }
  const RunSetup& setup() const { return setup_; }
  // Builds a run from setup() in the background; the current run closes first.
  void start_run();
  bool loading() const { return host_.loading(); }
  const LoadedRun* run() const { return host_.run(); }
  // Why the last load failed; "" when it worked.
  const std::string& run_error() const { return host_.error(); }
  // Changes with every run that loads (for caches keyed on the run).
  uint64_t run_generation() const { return run_generation_; }
  // The session's status as of the last tick.
  const core::SessionStatus& status() const { return status_; }
  const ExperienceLog& experiences() const { return host_.experiences(); }
  // For the window's title bar (and UI tests, which read it through the X server):
  // "CogDDN Studio - gen:3 - step 2 of 5 shown", "... - loading", or the bare name.
  std::string window_title() const;

  // [Commands] -------------------------------------------------------------------------
  // One agent decision (the reasoner runs on the session's thread).
  void step_agent();
  // Decisions at the chosen speed until the episode ends or pause().
  void play();
  void pause();
  bool playing() const { return playing_; }
  float speed() const { return speed_; }
  void set_speed(float steps_per_s);
  // Back to step 0 of the same episode.
  void reset();
  // `n` decisions in one Run command, as fast as the session goes.
  void run_steps(int n);
  // A command is in flight.
  bool busy() const { return !pending_.empty(); }
  // How many commands of a kind this view model issued to its sessions.
  int commands_issued(core::CommandKind kind) const { return command_counts_[size_t(kind)]; }
  const Notice& notice() const { return notice_; }

  // [Selection] ------------------------------------------------------------------------
  // The newest observation of the run.
  int latest_step() const { return int(steps_.size()) - 1; }
  int selected_step() const { return selected_; }
  // The selection moves with the run: to the newest decision, or to the newest observation
  // after manual control or once the user scrubbed to it.
  bool following() const { return following_; }
  // Shows recorded step n (through Command::scrub: never calls a reasoner). Scrubbing to
  // the newest step follows the run from there.
  void scrub(int step);
  void step_back() { scrub(selected_ - 1); }
  void step_forward() { scrub(selected_ + 1); }
  void follow_latest();
  const core::StepRecord* selected_record() const {
    return selected_record_ ? &*selected_record_ : nullptr;
  }
  // The decision the chain-of-thought panel explains: the selected step's, or, when the
  // selected step is still undecided (the newest observation), the one that led to it.
  const core::StepRecord* thought_record() const {
    if (!thought_is_previous_) return selected_record();
    return previous_record_ ? &*previous_record_ : nullptr;
  }
  bool thought_is_previous() const { return thought_is_previous_; }
  const std::vector<StepSummary>& steps() const { return steps_; }
  // The map overlay at the selected step: the trajectory so far and the goal objects.
  sim::TopdownOverlay topdown_overlay() const;

  // [Manual control] -------------------------------------------------------------------
  // A person's action on the newest observation; Done carries the picked box.
  void act(core::Action action);
  // Picks the object under frame pixel (x, y) of the newest observation as Done's box.
  void pick_box_at(int x, int y);
  const std::optional<core::PixelBox>& picked_box() const { return picked_box_; }
  // Manual actions apply to the newest observation; false while loading or finished.
  bool can_act() const;

  // [Panels] ---------------------------------------------------------------------------
  EgoPanelState ego;
  ThoughtPanelState thought;
  LayoutState layout;

  // [Knowledge base] -------------------------------------------------------------------
  // Null without a knowledge base.
  KbBrowser* kb_browser() { return kb_browser_.get(); }
  KbEditor* kb_editor() { return kb_editor_.get(); }
  const std::shared_ptr<core::KbStore>& kb() const { return options_.kb; }
  // Opens an entry in the editor (from the table or the chain of thought); refused while
  // the editor holds unsaved changes.
  bool open_kb_entry(int64_t id);
  // Re-reads the table and checks the open entry now (the frame loop does it every 0.5 s).
  void check_kb();

 private:
  struct Pending {
    core::CommandKind kind;
    std::future<core::CommandResult> result;
  };
  core::Session* session() const;
  void submit(core::Command command);
  void on_result(core::CommandKind kind, const core::CommandResult& result);
  void on_run_loaded();
  void sync_steps(bool full);
  int follow_target() const;
  void refresh_selection();
  std::optional<core::StepRecord> scrub_record(int step);

  StudioOptions options_;
  RunHost host_;
  RunSetup setup_;
  uint64_t run_generation_ = 0;
  core::SessionStatus status_;
  Notice notice_;

  std::vector<Pending> pending_;
  std::array<int, 6> command_counts_{};
  bool playing_ = false;
  bool run_in_flight_ = false;
  float speed_ = 2.f;
  double next_step_ms_ = 0;

  std::vector<StepSummary> steps_;
  int selected_ = 0;
  bool following_ = true;
  bool follow_newest_ = false;  // following the newest observation rather than the newest decision
  int shown_step_ = -1;         // what selected_record_ holds
  uint64_t shown_version_ = 0;  // steps_version_ when it was fetched
  uint64_t steps_version_ = 0;  // changes when any record changes
  std::optional<core::StepRecord> selected_record_;
  std::optional<core::StepRecord> previous_record_;  // the decision that led to an undecided step
  bool thought_is_previous_ = false;
  std::optional<core::PixelBox> picked_box_;

  std::unique_ptr<KbBrowser> kb_browser_;
  std::unique_ptr<KbEditor> kb_editor_;
  int64_t kb_data_version_ = -1;
  uint64_t kb_local_commits_ = 0;
  double next_kb_check_ms_ = 0;
};

}  // namespace cogddn::studio
