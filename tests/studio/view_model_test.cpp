// The studio without a window: run loading, commands, play / pause / speed, scrubbing (which
// never calls a reasoner), manual control and its keys, the layout, and the knowledge-base
// browser and editor against a second connection that changes entries meanwhile.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "studio/instance_pick.h"
#include "studio/layout.h"
#include "studio/manual_keys.h"
#include "studio/view_model.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::studio {
namespace {

using core::Action;
using core::CommandKind;

// [Fixtures] -------------------------------------------------------------------------------

std::shared_ptr<sim::RunFactory> factory() {
  static std::shared_ptr<sim::RunFactory> f = [] {
    sim::RunFactorySpec spec;
    spec.mesh_models = false;  // primitives: fast start-up
    spec.single_threaded_gl = true;
    return sim::RunFactory::create(spec).value();
  }();
  return f;
}

// Counts the agent's decisions (every reasoner call goes through decide()), optionally
// making each one slow.
class CountingAgent final : public core::Agent {
 public:
  CountingAgent(std::unique_ptr<core::Agent> inner, std::shared_ptr<std::atomic<int>> decisions,
                int delay_ms)
      : inner_(std::move(inner)), decisions_(std::move(decisions)), delay_ms_(delay_ms) {}
  std::string name() const override { return inner_->name(); }
  void reset(const std::string& demand, uint64_t seed) override { inner_->reset(demand, seed); }
  core::StepRecord decide(const core::Observation& obs) override {
    ++*decisions_;
    if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
    return inner_->decide(obs);
  }
  void observe_result(const core::StepRecord& r, const core::ActResult& a) override {
    inner_->observe_result(r, a);
  }
  void observe_manual(const core::Observation& o, Action a, const core::ActResult& r) override {
    inner_->observe_manual(o, a, r);
  }
  std::vector<core::KbEntry> take_experiences() override { return inner_->take_experiences(); }

 private:
  std::unique_ptr<core::Agent> inner_;
  std::shared_ptr<std::atomic<int>> decisions_;
  int delay_ms_;
};

// Stands in for the agent so tests do not depend on the builtin policies (tuned on their
// own): it never ends the episode, turns right on every decision, says which decision and
// observation it was, and counts its calls.
class ScriptedAgent final : public core::Agent {
 public:
  ScriptedAgent(std::shared_ptr<std::atomic<int>> decisions, int delay_ms)
      : decisions_(std::move(decisions)), delay_ms_(delay_ms) {}
  std::string name() const override { return "scripted"; }
  void reset(const std::string&, uint64_t) override {}
  core::StepRecord decide(const core::Observation& obs) override {
    const int n = ++*decisions_;
    if (delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
    core::StepRecord r;
    r.step = obs.step;
    r.pose = obs.pose;
    r.frame = obs.frame;
    r.labels = obs.labels;
    r.process = core::StepProcess::Explore;
    r.thought.description = scripted_description(n);
    r.thought.reasoning = "observation " + std::to_string(obs.step);
    r.thought.decision = {Action::RotateRight};
    r.action = Action::RotateRight;
    return r;
  }
  void observe_result(const core::StepRecord&, const core::ActResult&) override {}
  void observe_manual(const core::Observation&, Action, const core::ActResult&) override {}
  static std::string scripted_description(int decision) {
    return "scripted decision " + std::to_string(decision);
  }

 private:
  std::shared_ptr<std::atomic<int>> decisions_;
  int delay_ms_;
};

enum class AgentKind { Scripted, Builtin };

double wall_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

// A view model on gen:3 whose agent's decisions are counted: the scripted agent, or the
// configured (builtin) one wrapped.
struct Studio {
  std::shared_ptr<std::atomic<int>> decisions = std::make_shared<std::atomic<int>>(0);
  std::unique_ptr<ViewModel> vm;

  explicit Studio(std::shared_ptr<core::KbStore> kb = nullptr, int decide_delay_ms = 0,
                  AgentKind agent = AgentKind::Scripted) {
    StudioOptions o;
    o.factory = factory();
    o.kb = std::move(kb);
    o.kb_page_size = 8;
    o.parts_hook = [d = decisions, decide_delay_ms, agent](core::SessionParts& parts) {
      if (agent == AgentKind::Scripted)
        parts.agent = std::make_unique<ScriptedAgent>(d, decide_delay_ms);
      else
        parts.agent = std::make_unique<CountingAgent>(std::move(parts.agent), d, decide_delay_ms);
    };
    vm = std::make_unique<ViewModel>(std::move(o));
    vm->setup().seed = 3;
    vm->setup().demand = "I am thirsty";
  }

  // Ticks with the wall clock until `done` (or fails the test after two minutes).
  template <class F>
  void wait(F done, const char* what) {
    const double deadline = wall_ms() + 120000;
    while (!done()) {
      ASSERT_LT(wall_ms(), deadline) << "timed out waiting for " << what;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      vm->tick(wall_ms());
    }
  }
  void load() {
    vm->start_run();
    wait([&] { return !vm->loading(); }, "the run to load");
    ASSERT_NE(vm->run(), nullptr) << vm->run_error();
  }
  void settle() {
    wait([&] { return !vm->busy(); }, "the commands to finish");
  }
};

// [Runs and commands] --------------------------------------------------------------------

TEST(ViewModel, LoadsARunInTheBackgroundAndShowsStepZero) {
  Studio s;
  s.vm->start_run();
  // Nothing is collected before a tick: the load runs on a helper thread.
  EXPECT_TRUE(s.vm->loading());
  EXPECT_EQ(s.vm->run(), nullptr);
  s.wait([&] { return !s.vm->loading(); }, "the run to load");
  ASSERT_NE(s.vm->run(), nullptr) << s.vm->run_error();
  EXPECT_EQ(s.vm->run()->spec.house, "gen:3");
  EXPECT_EQ(s.vm->run()->spec.demand, "I am thirsty");
  EXPECT_EQ(s.vm->latest_step(), 0);
  EXPECT_EQ(s.vm->selected_step(), 0);
  ASSERT_NE(s.vm->selected_record(), nullptr);
  EXPECT_NE(s.vm->selected_record()->frame, nullptr);
  EXPECT_FALSE(s.vm->selected_record()->action);
  EXPECT_EQ(s.vm->run_generation(), 1u);
  for (size_t i : s.vm->run()->goal_objects) {
    const std::string& category = s.vm->run()->world.house->objects[i].category;
    const auto& goals = s.vm->run()->spec.goal_categories;
    EXPECT_NE(std::find(goals.begin(), goals.end(), category), goals.end()) << category;
  }
  EXPECT_EQ(*s.decisions, 0);
}

TEST(ViewModel, StepAgentDecidesOffTheCallingThreadAndShowsTheDecision) {
  Studio s(nullptr, 300, AgentKind::Builtin);  // the real agent, made slow
  s.load();
  s.vm->step_agent();
  EXPECT_TRUE(s.vm->busy());
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 1);
  int ticks_while_busy = 0;
  s.wait([&] { return !s.vm->busy() || (++ticks_while_busy, false); }, "the decision");
  EXPECT_GE(ticks_while_busy, 5) << "tick() must not wait for the decision";
  EXPECT_EQ(*s.decisions, 1);
  EXPECT_EQ(s.vm->latest_step(), 1);
  // Following the run shows the frame the decision was made on, with its thought.
  EXPECT_TRUE(s.vm->following());
  EXPECT_EQ(s.vm->selected_step(), 0);
  ASSERT_NE(s.vm->selected_record(), nullptr);
  EXPECT_TRUE(s.vm->selected_record()->action);
  EXPECT_EQ(s.vm->thought_record(), s.vm->selected_record());
  EXPECT_FALSE(s.vm->thought_is_previous());
  EXPECT_EQ(s.vm->status().steps, 1);
  EXPECT_EQ(*s.vm->selected_record()->action, *s.vm->run()->session->record(0)->action);
}

TEST(ViewModel, ScrubbingShowsRecordedStepsAndNeverCallsTheReasoner) {
  Studio s;
  s.load();
  s.vm->run_steps(5);
  s.settle();
  ASSERT_EQ(s.vm->latest_step(), 5) << s.vm->notice().text;
  ASSERT_EQ(*s.decisions, 5);
  const core::Session& session = *s.vm->run()->session;

  for (int n : {0, 3, 1, 5, 4, 2}) {
    s.vm->scrub(n);
    s.vm->tick(wall_ms());
    ASSERT_NE(s.vm->selected_record(), nullptr);
    const core::StepRecord& shown = *s.vm->selected_record();
    const core::StepRecord recorded = *session.record(n);
    EXPECT_EQ(s.vm->selected_step(), n);
    EXPECT_EQ(shown.step, n);
    EXPECT_EQ(shown.process, recorded.process);
    // Record n holds decision n + 1 unchanged; the newest observation has none yet.
    EXPECT_EQ(shown.thought.description,
              n < 5 ? ScriptedAgent::scripted_description(n + 1) : std::string());
    EXPECT_EQ(shown.thought.description, recorded.thought.description);
    EXPECT_EQ(shown.thought.reasoning, recorded.thought.reasoning);
    EXPECT_EQ(shown.action, recorded.action);
    EXPECT_EQ(shown.frame, recorded.frame);
    EXPECT_EQ(s.vm->following(), n == 5);
  }
  s.vm->scrub(2);
  s.vm->step_back();
  EXPECT_EQ(s.vm->selected_step(), 1);
  s.vm->step_forward();
  s.vm->step_forward();
  EXPECT_EQ(s.vm->selected_step(), 3);
  s.vm->scrub(-7);
  EXPECT_EQ(s.vm->selected_step(), 0);
  s.vm->scrub(99);
  EXPECT_EQ(s.vm->selected_step(), 5);
  // The map follows the selection: the trajectory up to it, the agent at its pose.
  s.vm->scrub(3);
  const sim::TopdownOverlay overlay = s.vm->topdown_overlay();
  EXPECT_EQ(overlay.trajectory.size(), 4u);
  EXPECT_EQ(overlay.agent->position, session.record(3)->pose.position);
  for (int i = 0; i < 20; ++i) s.vm->tick(wall_ms());

  EXPECT_EQ(*s.decisions, 5) << "scrubbing called the reasoner";
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 0);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::Run), 1);
  EXPECT_GT(s.vm->commands_issued(CommandKind::Scrub), 6);
  EXPECT_EQ(session.record_count(), 6);
  EXPECT_EQ(s.vm->steps().size(), 6u);
  EXPECT_FALSE(s.vm->steps()[5].decided);
  EXPECT_TRUE(s.vm->steps()[4].decided);
}

TEST(ViewModel, AnUndecidedStepIsExplainedByTheDecisionThatLedToIt) {
  Studio s;
  s.load();
  s.vm->run_steps(2);
  s.settle();
  s.vm->scrub(2);
  ASSERT_NE(s.vm->thought_record(), nullptr);
  EXPECT_TRUE(s.vm->thought_is_previous());
  EXPECT_EQ(s.vm->selected_record()->step, 2);
  EXPECT_EQ(s.vm->thought_record()->step, 1);
  EXPECT_TRUE(s.vm->thought_record()->action);
  EXPECT_TRUE(s.vm->following()) << "scrubbing to the newest step follows the run";

  // The next decision is made on the step on screen, which stays selected and now explains
  // itself.
  s.vm->step_agent();
  s.settle();
  EXPECT_EQ(*s.decisions, 3);
  EXPECT_EQ(s.vm->latest_step(), 3);
  EXPECT_EQ(s.vm->selected_step(), 2);
  EXPECT_FALSE(s.vm->thought_is_previous());
  EXPECT_EQ(s.vm->thought_record(), s.vm->selected_record());
  EXPECT_EQ(s.vm->selected_record()->thought.description, ScriptedAgent::scripted_description(3));

  // Scrubbed back, the next command takes the selection to its decision.
  s.vm->scrub(0);
  s.vm->run_steps(1);
  EXPECT_TRUE(s.vm->following()) << "a command follows the run again";
  s.settle();
  EXPECT_EQ(s.vm->selected_step(), 3);
}

TEST(ViewModel, PlayPacesDecisionsAtTheChosenSpeed) {
  Studio s;
  s.load();
  // The clock is ours: one decision every 500 ms of it at 2 decisions/s.
  const auto tick_until_idle = [&](double now) {
    while (s.vm->busy()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      s.vm->tick(now);
    }
  };
  s.vm->set_speed(2);
  s.vm->play();
  s.vm->tick(1000);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 1);
  tick_until_idle(1000);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 1);
  s.vm->tick(1499);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 1);
  s.vm->tick(1500);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 2);
  tick_until_idle(1500);
  s.vm->set_speed(4);  // 250 ms from now on
  s.vm->tick(2000);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 3);
  tick_until_idle(2000);
  s.vm->tick(2250);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 4);
  s.vm->pause();
  tick_until_idle(2250);
  const int steps = s.vm->latest_step();
  s.vm->tick(50000);
  EXPECT_FALSE(s.vm->playing());
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 4);
  EXPECT_EQ(s.vm->latest_step(), steps);
  EXPECT_EQ(steps, 4);
  EXPECT_EQ(*s.decisions, 4);
}

TEST(ViewModel, MaxSpeedIsOneRunCommandThatPauseStops) {
  Studio s(nullptr, 20);
  s.load();
  s.vm->set_speed(kMaxSpeed);
  s.vm->play();
  s.vm->tick(wall_ms());
  EXPECT_EQ(s.vm->commands_issued(CommandKind::Run), 1);
  s.wait([&] { return s.vm->latest_step() >= 3 || !s.vm->busy(); }, "three steps");
  s.vm->pause();
  EXPECT_EQ(s.vm->commands_issued(CommandKind::Pause), 1);
  s.settle();
  EXPECT_FALSE(s.vm->playing());
  const int steps = s.vm->latest_step();
  for (int i = 0; i < 20; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    s.vm->tick(wall_ms());
  }
  EXPECT_EQ(s.vm->latest_step(), steps);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::Run), 1);
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 0);
  // The scripted agent never ends the episode: only the Pause stopped the run.
  EXPECT_EQ(s.vm->status().state, core::RunState::Paused)
      << core::run_state_name(s.vm->status().state);
  EXPECT_GE(steps, 3);
  EXPECT_EQ(*s.decisions, steps);
}

TEST(ViewModel, ResetGoesBackToStepZero) {
  Studio s;
  s.load();
  s.vm->run_steps(3);
  s.settle();
  ASSERT_EQ(s.vm->latest_step(), 3);
  s.vm->scrub(1);
  s.vm->reset();
  s.settle();
  EXPECT_EQ(s.vm->commands_issued(CommandKind::Reset), 1);
  EXPECT_EQ(s.vm->latest_step(), 0);
  EXPECT_EQ(s.vm->selected_step(), 0);
  EXPECT_TRUE(s.vm->following());
  ASSERT_NE(s.vm->selected_record(), nullptr);
  EXPECT_FALSE(s.vm->selected_record()->action);
  EXPECT_EQ(s.vm->status().steps, 0);
  EXPECT_EQ(s.vm->run()->session->record_count(), 1);
}

TEST(ViewModel, ManualControlDrivesTheSessionAndDoneCarriesThePickedBox) {
  Studio s;
  s.load();
  const int yaw0 = s.vm->status().pose.yaw_deg;
  s.vm->act(Action::RotateRight);
  s.settle();
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAction), 1);
  EXPECT_EQ(*s.decisions, 0);
  ASSERT_EQ(s.vm->latest_step(), 1);
  EXPECT_EQ(s.vm->steps()[0].process, core::StepProcess::Manual);
  EXPECT_EQ(s.vm->selected_step(), 1) << "after manual control the newest view is shown";
  EXPECT_EQ(core::wrap_yaw(s.vm->status().pose.yaw_deg - yaw0), 30);

  // Turn until an object is in view, then click it and call Done.
  std::optional<std::pair<int, int>> pixel;
  for (int turn = 0; turn < 12 && !pixel; ++turn) {
    const core::StepRecord& r = *s.vm->selected_record();
    for (int y = 0; y < r.frame->height && !pixel; y += 3)
      for (int x = 0; x < r.frame->width && !pixel; x += 3)
        if (object_box_at(*r.frame, r.labels, x, y)) pixel = std::pair{x, y};
    if (!pixel) {
      s.vm->act(Action::RotateLeft);
      s.settle();
    }
  }
  ASSERT_TRUE(pixel) << "no object in view from the start position";
  s.vm->pick_box_at(pixel->first, pixel->second);
  ASSERT_TRUE(s.vm->picked_box());
  const core::PixelBox box = *s.vm->picked_box();
  EXPECT_TRUE(box.x0 <= pixel->first && pixel->first < box.x1 && box.y0 <= pixel->second &&
              pixel->second < box.y1);
  const int done_step = s.vm->latest_step();
  s.vm->act(Action::Done);
  s.settle();
  EXPECT_FALSE(s.vm->picked_box());
  EXPECT_TRUE(s.vm->status().called_done);
  EXPECT_EQ(s.vm->status().state, core::RunState::Finished);
  EXPECT_FALSE(s.vm->can_act());
  EXPECT_EQ(s.vm->run()->session->record(done_step)->selected_box, box);
  EXPECT_EQ(*s.decisions, 0);
}

TEST(ViewModel, PickingIsOnlyForTheNewestStep) {
  Studio s;
  s.load();
  s.vm->run_steps(1);
  s.settle();
  ASSERT_EQ(s.vm->selected_step(), 0);  // following shows the decision, not the newest view
  s.vm->pick_box_at(150, 150);
  EXPECT_FALSE(s.vm->picked_box());
  EXPECT_TRUE(s.vm->notice().error);
}

TEST(ViewModel, ABadSetupIsReportedAndTheStudioCarriesOn) {
  Studio s;
  s.vm->setup().house_source = HouseSource::File;
  s.vm->setup().house_file = "/nonexistent/house.json";
  s.vm->start_run();
  s.wait([&] { return !s.vm->loading(); }, "the load to fail");
  EXPECT_EQ(s.vm->run(), nullptr);
  EXPECT_NE(s.vm->run_error().find("house.json"), std::string::npos) << s.vm->run_error();
  EXPECT_TRUE(s.vm->notice().error);
  s.vm->step_agent();  // no run: ignored
  EXPECT_EQ(s.vm->commands_issued(CommandKind::StepAgent), 0);

  s.vm->setup().house_source = HouseSource::Seed;
  s.vm->setup().demand = "   ";
  s.vm->start_run();
  s.wait([&] { return !s.vm->loading(); }, "the load to fail");
  EXPECT_NE(s.vm->run_error().find("demand"), std::string::npos) << s.vm->run_error();

  s.vm->setup().demand = "I am thirsty";
  s.vm->setup().agent.reasoner = "nope";
  s.vm->start_run();
  s.wait([&] { return !s.vm->loading(); }, "the load to fail");
  EXPECT_NE(s.vm->run_error().find("reasoner"), std::string::npos) << s.vm->run_error();
  s.vm->setup().agent.reasoner = "builtin";

  s.vm->setup().demand = "I am thirsty";
  s.load();
  EXPECT_TRUE(s.vm->run_error().empty());
  EXPECT_EQ(s.vm->run_generation(), 4u);
}

TEST(ViewModel, StartingAnotherRunReplacesTheCurrentOne) {
  Studio s;
  s.load();
  s.vm->run_steps(2);
  s.settle();
  s.vm->setup().seed = 5;
  s.load();
  EXPECT_EQ(s.vm->run()->spec.house, "gen:5");
  EXPECT_EQ(s.vm->latest_step(), 0);
  EXPECT_EQ(s.vm->selected_step(), 0);
  EXPECT_EQ(s.vm->steps().size(), 1u);
}

// [Run setup] ----------------------------------------------------------------------------

TEST(RunSetup, BuildsTheRequestAndNamesBadFields) {
  RunSetup setup;
  setup.seed = 17;
  setup.demand = "  I want to read  ";
  auto request = run_request(setup);
  ASSERT_TRUE(request) << request.error().message();
  EXPECT_EQ(request->house, "gen:17");
  EXPECT_EQ(request->demand, "I want to read");
  EXPECT_EQ(request->seed, 17u);

  setup.house_source = HouseSource::File;
  setup.house_file = " houses.jsonl.gz#3 ";
  EXPECT_EQ(run_request(setup)->house, "houses.jsonl.gz#3");
  setup.house_file = "";
  EXPECT_EQ(run_request(setup).error().where, "house_file");
  setup.house_source = HouseSource::Seed;
  setup.seed = -1;
  EXPECT_EQ(run_request(setup).error().where, "seed");
  setup.seed = 0;
  setup.demand = "";
  EXPECT_EQ(run_request(setup).error().where, "demand");
  setup.demand = "x";
  setup.max_steps = 0;
  EXPECT_EQ(run_request(setup).error().where, "max_steps");
  setup.max_steps = 10;
  setup.agent.agent = "gpt";
  EXPECT_EQ(run_request(setup).error().where, "agent");
  setup.agent.agent = "oracle";
  setup.agent.perception.far_miss_probability = 2;
  EXPECT_FALSE(run_request(setup));
}

// [Manual control keys] ------------------------------------------------------------------

TEST(ManualKeys, WadArrowsAndEnterAreTheActions) {
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_W, 0, false), Action::MoveAhead);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_A, 0, false), Action::RotateLeft);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_D, 0, false), Action::RotateRight);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_UP, 0, false), Action::LookUp);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_DOWN, 0, false), Action::LookDown);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_ENTER, 0, false), Action::Done);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_KP_ENTER, 0, false), Action::Done);
  EXPECT_EQ(manual_action_for_key(GLFW_KEY_W, GLFW_MOD_SHIFT, false), Action::MoveAhead);
  for (int key :
       {GLFW_KEY_S, GLFW_KEY_Q, GLFW_KEY_LEFT, GLFW_KEY_RIGHT, GLFW_KEY_SPACE, GLFW_KEY_ESCAPE})
    EXPECT_FALSE(manual_action_for_key(key, 0, false)) << key;
}

TEST(ManualKeys, TypingAndShortcutsAreNeverActions) {
  EXPECT_FALSE(manual_action_for_key(GLFW_KEY_W, 0, true));
  EXPECT_FALSE(manual_action_for_key(GLFW_KEY_ENTER, 0, true));
  EXPECT_FALSE(manual_action_for_key(GLFW_KEY_W, GLFW_MOD_CONTROL, false));
  EXPECT_FALSE(manual_action_for_key(GLFW_KEY_D, GLFW_MOD_ALT, false));
  EXPECT_STREQ(manual_key_name(Action::MoveAhead), "W");
  EXPECT_STREQ(manual_key_name(Action::LookDown), "Down");
  EXPECT_STREQ(manual_key_name(Action::Done), "Enter");
}

TEST(InstancePick, TheBoxIsTheObjectsPixelsAndStructureIsNotPickable) {
  core::Frame f;
  f.width = 6;
  f.height = 4;
  f.ids = {1, 1, 1, 1, 1, 1,  //
           1, 7, 7, 1, 1, 1,  //
           1, 1, 7, 7, 1, 1,  //
           2, 2, 2, 2, 2, 0};
  f.depth_m.assign(24, 2.5f);
  const std::vector<core::InstanceLabel> labels = {
      {1, core::InstanceKind::Wall, "Wall", ""},
      {2, core::InstanceKind::Floor, "Floor", ""},
      {7, core::InstanceKind::Object, "Mug", "Mug|1|2"}};
  EXPECT_EQ(object_box_at(f, labels, 2, 2), (core::PixelBox{1, 1, 4, 3}));
  EXPECT_FALSE(object_box_at(f, labels, 0, 0));
  EXPECT_FALSE(object_box_at(f, labels, 0, 3));
  EXPECT_FALSE(object_box_at(f, labels, 5, 3));
  EXPECT_FALSE(object_box_at(f, labels, 6, 0));
  EXPECT_FALSE(object_box_at(f, labels, -1, 0));
  EXPECT_EQ(describe_pixel(f, labels, 1, 1), "Mug (Mug|1|2), 2.50 m");
  EXPECT_EQ(describe_pixel(f, labels, 9, 9), "");
}

// [Layout] -------------------------------------------------------------------------------

float area(const Rect& r) {
  return r.w * r.h;
}
bool overlap(const Rect& a, const Rect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

TEST(Layout, PanelsAndSplittersTileTheWindow) {
  for (auto [w, h] : {std::pair{1440.f, 900.f}, {1280.f, 800.f}, {800.f, 600.f}}) {
    const Layout l = compute_layout(w, h, LayoutState{});
    std::vector<Rect> all(l.panels.begin(), l.panels.end());
    all.insert(all.end(), l.splitters.begin(), l.splitters.end());
    float total = 0;
    for (size_t i = 0; i < all.size(); ++i) {
      total += area(all[i]);
      EXPECT_GE(all[i].x, 0);
      EXPECT_GE(all[i].y, 0);
      EXPECT_LE(all[i].x + all[i].w, w + 0.01f);
      EXPECT_LE(all[i].y + all[i].h, h + 0.01f);
      for (size_t j = i + 1; j < all.size(); ++j)
        EXPECT_FALSE(overlap(all[i], all[j])) << i << " and " << j;
    }
    EXPECT_NEAR(total, w * h, 1.f);
    for (const Rect& p : l.panels) {
      EXPECT_GE(p.w, kMinPanelPx);
      EXPECT_GE(p.h, kMinPanelPx);
    }
  }
}

TEST(Layout, SplittersMoveTheirTilesAndStopAtTheMinimumSize) {
  const float w = 1440, h = 900;
  LayoutState s;
  const Layout before = compute_layout(w, h, s);
  drag_splitter(s, Splitter::LeftColumn, 50, 0, w, h);
  Layout after = compute_layout(w, h, s);
  EXPECT_NEAR(after[Panel::Setup].w, before[Panel::Setup].w + 50, 0.5f);
  EXPECT_NEAR(after[Panel::Egocentric].w, before[Panel::Egocentric].w - 50, 0.5f);
  EXPECT_NEAR(after[Panel::Thought].w, before[Panel::Thought].w, 0.5f);

  drag_splitter(s, Splitter::LeftColumn, -5000, 0, w, h);
  EXPECT_NEAR(compute_layout(w, h, s)[Panel::Setup].w, kMinPanelPx, 0.5f);
  drag_splitter(s, Splitter::RightColumn, -5000, 0, w, h);
  EXPECT_NEAR(compute_layout(w, h, s)[Panel::Egocentric].w, kMinPanelPx, 0.5f);
  drag_splitter(s, Splitter::MiddleSplit, 0, 5000, w, h);
  EXPECT_NEAR(compute_layout(w, h, s)[Panel::Topdown].h, kMinPanelPx, 0.5f);
  drag_splitter(s, Splitter::RightSplit, 0, -5000, w, h);
  EXPECT_NEAR(compute_layout(w, h, s)[Panel::Thought].h, kMinPanelPx, 0.5f);
  drag_splitter(s, Splitter::LeftSplit, 0, 30, w, h);
  drag_splitter(s, Splitter::Timeline, 0, -40, w, h);
  after = compute_layout(w, h, s);
  EXPECT_NEAR(after[Panel::Timeline].h, before[Panel::Timeline].h + 40, 0.5f);
  EXPECT_NEAR(after[Panel::Timeline].y + after[Panel::Timeline].h, h, 0.5f);
}

// [Knowledge base] -----------------------------------------------------------------------

struct TwoConnections {
  test::TempDir dir;
  std::shared_ptr<core::KbStore> mine, theirs;
  int64_t id = 0;
  TwoConnections() {
    mine = std::shared_ptr<core::KbStore>(core::KbStore::open(dir.file("kb.sqlite")).value());
    theirs = std::shared_ptr<core::KbStore>(core::KbStore::open(dir.file("kb.sqlite")).value());
    id = mine->insert(test::sample_kb_entry())->id;
  }
  // Another client edits the entry's description.
  int64_t change_elsewhere(const std::string& description) {
    core::KbEntry e = theirs->get(id).value();
    e.description = description;
    return theirs->update(e, e.revision)->revision;
  }
};

TEST(KbEditor, SavingOverAChangeMadeElsewhereIsAConflictThatWritesNothing) {
  TwoConnections kb;
  KbEditor editor(*kb.mine);
  ASSERT_TRUE(editor.open(kb.id));
  editor.draft().description = "mine";
  EXPECT_TRUE(editor.dirty());
  ASSERT_EQ(kb.change_elsewhere("theirs"), 2);

  EXPECT_FALSE(editor.save());
  EXPECT_EQ(editor.state(), KbEditor::State::Conflict);
  EXPECT_EQ(editor.intent(), KbEditor::Intent::Save);
  ASSERT_TRUE(editor.theirs());
  EXPECT_EQ(editor.theirs()->description, "theirs");
  EXPECT_EQ(editor.theirs()->revision, 2);
  EXPECT_EQ(editor.draft().description, "mine");
  EXPECT_NE(editor.notice().find("revision 2"), std::string::npos) << editor.notice();
  const core::KbEntry stored = kb.theirs->get(kb.id).value();
  EXPECT_EQ(stored.description, "theirs");
  EXPECT_EQ(stored.revision, 2);

  // The user, having seen theirs, keeps theirs' other fields and writes their own text.
  ASSERT_TRUE(editor.keep_mine());
  EXPECT_EQ(editor.state(), KbEditor::State::Editing);
  const core::KbEntry after = kb.theirs->get(kb.id).value();
  EXPECT_EQ(after.description, "mine");
  EXPECT_EQ(after.revision, 3);
  EXPECT_EQ(editor.loaded()->revision, 3);
  EXPECT_FALSE(editor.dirty());
}

TEST(KbEditor, TakingTheirsDropsTheDraft) {
  TwoConnections kb;
  KbEditor editor(*kb.mine);
  ASSERT_TRUE(editor.open(kb.id));
  editor.draft().reasoning = "my reasoning";
  kb.change_elsewhere("theirs");
  EXPECT_FALSE(editor.save());
  editor.take_theirs();
  EXPECT_EQ(editor.state(), KbEditor::State::Editing);
  EXPECT_EQ(editor.loaded()->revision, 2);
  EXPECT_EQ(editor.draft().description, "theirs");
  EXPECT_EQ(editor.draft().reasoning, test::sample_kb_entry().reasoning);
  EXPECT_FALSE(editor.dirty());
  EXPECT_EQ(kb.theirs->get(kb.id)->revision, 2);
}

TEST(KbEditor, DeletingAnEntryChangedElsewhereIsAConflict) {
  TwoConnections kb;
  KbEditor editor(*kb.mine);
  ASSERT_TRUE(editor.open(kb.id));
  kb.change_elsewhere("theirs");
  EXPECT_FALSE(editor.remove());
  EXPECT_EQ(editor.state(), KbEditor::State::Conflict);
  EXPECT_EQ(editor.intent(), KbEditor::Intent::Delete);
  EXPECT_TRUE(kb.theirs->get(kb.id)) << "the changed entry was deleted";
  ASSERT_TRUE(editor.keep_mine());  // "delete anyway"
  EXPECT_EQ(editor.state(), KbEditor::State::Closed);
  EXPECT_EQ(kb.theirs->get(kb.id).error().kind, core::KbErrorKind::NotFound);
}

TEST(KbEditor, AnEntryDeletedElsewhereCanBeSavedAsANewOne) {
  TwoConnections kb;
  KbEditor editor(*kb.mine);
  ASSERT_TRUE(editor.open(kb.id));
  editor.draft().description = "mine";
  ASSERT_TRUE(kb.theirs->remove(kb.id, 1));
  EXPECT_FALSE(editor.save());
  EXPECT_EQ(editor.state(), KbEditor::State::Conflict);
  EXPECT_TRUE(editor.theirs_deleted());
  ASSERT_TRUE(editor.keep_mine());
  ASSERT_TRUE(editor.loaded());
  EXPECT_NE(editor.loaded()->id, kb.id);
  EXPECT_EQ(kb.theirs->get(editor.loaded()->id)->description, "mine");
}

TEST(KbEditor, AChangeElsewhereReloadsACleanEditorAndFlagsADirtyOne) {
  TwoConnections kb;
  KbEditor editor(*kb.mine);
  ASSERT_TRUE(editor.open(kb.id));
  kb.change_elsewhere("first change");
  editor.check_for_changes();
  EXPECT_EQ(editor.state(), KbEditor::State::Editing);
  EXPECT_EQ(editor.loaded()->revision, 2);
  EXPECT_EQ(editor.draft().description, "first change");

  editor.draft().tags = "mine";
  kb.change_elsewhere("second change");
  editor.check_for_changes();
  EXPECT_EQ(editor.state(), KbEditor::State::Conflict);
  EXPECT_EQ(editor.theirs()->description, "second change");
  EXPECT_EQ(editor.draft().tags, "mine");
  EXPECT_EQ(kb.theirs->get(kb.id)->revision, 3);

  KbEditor clean(*kb.mine);
  ASSERT_TRUE(clean.open(kb.id));
  ASSERT_TRUE(kb.theirs->remove(kb.id, 3));
  clean.check_for_changes();
  EXPECT_EQ(clean.state(), KbEditor::State::DeletedElsewhere);
}

TEST(KbEditor, ADecisionThatIsNotAnActionIsRefusedWithItsPosition) {
  TwoConnections kb;
  KbEditor editor(*kb.mine);
  ASSERT_TRUE(editor.open(kb.id));
  editor.draft().decision = "MoveAhead, Fly";
  auto saved = editor.save();
  ASSERT_FALSE(saved);
  EXPECT_EQ(saved.error().where, "decision[1]");
  EXPECT_EQ(editor.state(), KbEditor::State::Editing);
  EXPECT_EQ(kb.theirs->get(kb.id)->revision, 1);
  editor.draft().decision = "";
  EXPECT_FALSE(editor.save());
  editor.draft().decision = "rotate left, MoveAhead";
  editor.draft().tags = " kitchen , , narrow ";
  ASSERT_TRUE(editor.save());
  const core::KbEntry e = kb.theirs->get(kb.id).value();
  EXPECT_EQ(e.decision, (std::vector<Action>{Action::RotateLeft, Action::MoveAhead}));
  EXPECT_EQ(e.tags, (std::vector<std::string>{"kitchen", "narrow"}));
}

TEST(KbEditor, ADraftOfAnEntryGivesTheEntryBack) {
  core::KbEntry e = test::sample_kb_entry();
  e.decision = {Action::MoveAhead, Action::Done};
  e.done_box = core::PixelBox{10, 20, 30, 40};
  EXPECT_EQ(apply_draft(e, draft_of(e)).value(), e);
  KbDraft d = draft_of(e);
  d.decision = "MoveAhead";
  EXPECT_FALSE(apply_draft(e, d)->done_box) << "a decision without Done keeps no Done box";
}

core::KbEntry numbered_entry(int i) {
  core::KbEntry e = test::sample_kb_entry();
  e.description = "entry " + std::to_string(i) + (i % 6 == 0 ? " near the sofa" : "");
  e.tags = i % 3 == 0 ? std::vector<std::string>{"kitchen"} : std::vector<std::string>{"hall"};
  e.source = i % 3 == 0 ? core::KbSource::Reflection : core::KbSource::Expert;
  if (i % 2 == 1) {
    e.situation.process = core::KbProcess::Explore;
    e.situation.target_categories.clear();
    e.target_position_m.reset();
    e.decision = {Action::RotateLeft, Action::MoveAhead};
  }
  return e;
}

TEST(KbBrowser, FiltersAndPagesTheSharedFile) {
  test::TempDir dir;
  auto store = core::KbStore::open(dir.file("kb.sqlite")).value();
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(store->insert(numbered_entry(i)));
  KbBrowser b(*store, 8);
  b.refresh();
  EXPECT_EQ(b.result().total, 30);
  EXPECT_EQ(b.page_count(), 4);
  EXPECT_EQ(b.result().entries.size(), 8u);
  EXPECT_EQ(b.result().entries.front().id, 30) << "newest first";
  b.set_page(4);
  EXPECT_EQ(b.page(), 4);
  EXPECT_EQ(b.result().entries.size(), 6u);
  b.set_page(9);
  EXPECT_EQ(b.page(), 4);

  b.filter.tag = "KITCHEN";
  b.refresh();
  EXPECT_EQ(b.page(), 1) << "a new filter starts on page 1";
  EXPECT_EQ(b.result().total, 10);
  b.filter.tag.clear();
  b.filter.source = core::KbSource::Reflection;
  b.refresh();
  EXPECT_EQ(b.result().total, 10);
  b.filter.source.reset();
  b.filter.text = "sofa";
  b.refresh();
  EXPECT_EQ(b.result().total, 5);
  b.filter.text.clear();
  b.filter.process = core::KbProcess::Explore;
  b.refresh();
  EXPECT_EQ(b.result().total, 15);
  for (const core::KbEntry& e : b.result().entries)
    EXPECT_EQ(e.situation.process, core::KbProcess::Explore);
  b.filter.process.reset();
  b.filter.category = "mug";
  b.refresh();
  EXPECT_EQ(b.result().total, 15);
  EXPECT_TRUE(b.error().empty());
}

TEST(ViewModel, TheKnowledgeBasePanelSeesChangesMadeElsewhere) {
  TwoConnections kb;
  Studio s(kb.mine);
  ASSERT_NE(s.vm->kb_browser(), nullptr);
  EXPECT_EQ(s.vm->kb_browser()->result().total, 1);
  ASSERT_TRUE(s.vm->open_kb_entry(kb.id));

  ASSERT_TRUE(kb.theirs->insert(numbered_entry(1)));
  kb.change_elsewhere("changed by the server");
  s.vm->check_kb();
  EXPECT_EQ(s.vm->kb_browser()->result().total, 2);
  EXPECT_EQ(s.vm->kb_editor()->loaded()->description, "changed by the server");

  // Unsaved changes are never dropped by opening another entry.
  s.vm->kb_editor()->draft().description = "unsaved";
  const int64_t other = s.vm->kb_browser()->result().entries.front().id;
  ASSERT_NE(other, kb.id);
  EXPECT_FALSE(s.vm->open_kb_entry(other));
  EXPECT_TRUE(s.vm->notice().error);
  EXPECT_EQ(s.vm->kb_editor()->draft().description, "unsaved");
  s.vm->kb_editor()->discard();
  EXPECT_TRUE(s.vm->open_kb_entry(other));
  EXPECT_EQ(s.vm->kb_editor()->loaded()->id, other);
}

TEST(ViewModel, WithoutAKnowledgeBaseThereIsNoBrowser) {
  Studio s;
  EXPECT_EQ(s.vm->kb_browser(), nullptr);
  EXPECT_EQ(s.vm->kb_editor(), nullptr);
  EXPECT_FALSE(s.vm->open_kb_entry(1));
}

}  // namespace
}  // namespace cogddn::studio
