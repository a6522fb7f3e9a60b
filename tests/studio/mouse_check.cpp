// Under Xvfb: a person's mouse and keyboard on the real cogddn-studio window. xdotool moves
// the X pointer and clicks through XTEST, as a hand on a mouse would, onto the controls
// whose rectangles the studio keeps in its --widget-map file; the effects are read back
// from the window's title (which names the step shown and the steps taken) and from the
// knowledge base on disk.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <thread>

#include "core/common/json_view.h"
#include "core/kb/store.h"
#include "tests/child_process.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::studio {
namespace {

using namespace std::chrono_literals;

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

struct TitleState {
  int shown = -1, taken = -1;
};

// "CogDDN Studio - gen:3 - step 2 of 5 shown"
std::optional<TitleState> parse_title(const std::string& title) {
  static const std::regex pattern(R"(step (\d+) of (\d+) shown)");
  std::smatch m;
  if (!std::regex_search(title, m, pattern)) return std::nullopt;
  return TitleState{std::stoi(m[1]), std::stoi(m[2])};
}

class StudioWindow {
 public:
  StudioWindow(const test::TempDir& dir, const std::vector<std::string>& flags)
      : dir_(dir),
        map_path_(dir.file("widgets.json")),
        studio_(command(flags), dir.file("studio.log")) {}

  std::vector<std::string> command(const std::vector<std::string>& flags) const {
    std::vector<std::string> args{COGDDN_STUDIO_EXE, "--widget-map", map_path_};
    args.insert(args.end(), flags.begin(), flags.end());
    return args;
  }

  // Polls `ready` every 100 ms for up to `limit`; fails the test with `what` if it never holds.
  bool wait_for(const std::function<bool()>& ready, std::chrono::seconds limit,
                const std::string& what) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
      if (ready()) return true;
      if (!studio_.running()) {
        ADD_FAILURE() << "the studio exited while waiting for " << what << ":\n" << studio_.log();
        return false;
      }
      std::this_thread::sleep_for(100ms);
    }
    ADD_FAILURE() << "timed out waiting for " << what << "; title \"" << title() << "\"\n"
                  << studio_.log();
    return false;
  }

  // The X window, found by its title once the studio opened it.
  bool find_window() {
    return wait_for(
        [&] {
          const Output found = xdotool({"search", "--name", "^CogDDN Studio"});
          if (found.exit_status != 0) return false;
          window_ = found.output.substr(0, found.output.find('\n'));
          return !window_.empty();
        },
        60s, "the studio's window");
  }

  std::string title() {
    if (window_.empty()) return "";
    std::string name = xdotool({"getwindowname", window_}).output;
    while (!name.empty() && name.back() == '\n') name.pop_back();
    return name;
  }

  // The step shown and the steps taken, from the title; -1 before a run is on screen.
  int shown() { return parse_title(title()).value_or(TitleState{}).shown; }
  int taken() { return parse_title(title()).value_or(TitleState{}).taken; }

  // The control's rectangle as the studio drew it in its last frame (absent: not on screen).
  std::optional<Rect> widget(const std::string& name) const {
    std::ifstream in(map_path_);
    if (!in) return std::nullopt;
    try {
      const core::Json map = core::Json::parse(in);
      if (!map.contains(name) || !map[name].is_array()) return std::nullopt;
      const core::Json& r = map.at(name);
      return Rect{r.at(0).get<int>(), r.at(1).get<int>(), r.at(2).get<int>(), r.at(3).get<int>()};
    } catch (const core::Json::exception&) {
      return std::nullopt;
    }
  }

  // The named control in use (the text field with the keyboard), "" for none.
  std::string active_control() const {
    std::ifstream in(map_path_);
    try {
      return in ? core::Json::parse(in).value("active", std::string()) : std::string();
    } catch (const core::Json::exception&) {
      return "";
    }
  }

  Rect require_widget(const std::string& name) {
    std::optional<Rect> r;
    wait_for([&] { return (r = widget(name)).has_value(); }, 10s, "control " + name);
    return r.value_or(Rect{});
  }

  void move_to(int x, int y) { run({"mousemove", "--window", window_, num(x), num(y)}); }
  void click_at(int x, int y) {
    move_to(x, y);
    std::this_thread::sleep_for(50ms);
    run({"click", "1"});
  }
  void click(const Rect& r) { click_at(r.x + r.w / 2, r.y + r.h / 2); }
  // Press at one point, move there in small steps (a hand does not teleport), release.
  void drag(int x0, int y0, int x1, int y1) {
    move_to(x0, y0);
    run({"mousedown", "1"});
    for (int i = 1; i <= 8; ++i) {
      std::this_thread::sleep_for(60ms);
      move_to(x0 + (x1 - x0) * i / 8, y0 + (y1 - y0) * i / 8);
    }
    std::this_thread::sleep_for(100ms);
    run({"mouseup", "1"});
  }
  void wheel_down(const Rect& over) {
    move_to(over.x + over.w / 2, over.y + over.h / 2);
    run({"click", "5"});
  }
  // Keys go to the focused window through XTEST, as typing does. A chord is held for a
  // moment: Dear ImGui 1.86 reads key state once a frame, and a press released before the
  // next frame is never seen.
  void chord(const std::string& keys) {
    run({"keydown", keys});
    std::this_thread::sleep_for(200ms);
    run({"keyup", keys});
  }
  void type(const std::string& text) { run({"type", "--delay", "30", text}); }

 private:
  static std::string num(int v) { return std::to_string(v); }
  struct Output {
    int exit_status = -1;
    std::string output;
  };
  Output xdotool(std::vector<std::string> args) const {
    args.insert(args.begin(), "xdotool");
    const std::string log = dir_.file("xdotool.log");
    const int rc = test::run_to_end(args, log);
    return {rc, test::read_file_text(log)};
  }
  void run(std::vector<std::string> args) {
    const Output done = xdotool(std::move(args));
    EXPECT_EQ(done.exit_status, 0) << done.output;
  }

  const test::TempDir& dir_;
  std::string map_path_;
  test::ChildProcess studio_;
  std::string window_;
};

TEST(StudioMouse, ClickStepDragTheTimelineAndEditAnEntryByHand) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run (CTest does)";
  test::TempDir dir;
  int64_t entry_id = 0;
  {
    auto kb = core::KbStore::open(dir.file("kb.sqlite"));
    ASSERT_TRUE(kb) << kb.error().message();
    auto inserted = (*kb)->insert(test::sample_kb_entry());
    ASSERT_TRUE(inserted);
    entry_id = inserted->id;
  }
  StudioWindow studio(
      dir, {"--seed", "3", "--demand", "I am thirsty", "--primitives", "--kb",
            dir.file("kb.sqlite"), "--kb-entry", std::to_string(entry_id), "--size", "1440x900"});
  ASSERT_TRUE(studio.find_window());
  ASSERT_TRUE(studio.wait_for([&] { return studio.taken() >= 0; }, 120s, "the run to load"));
  ASSERT_EQ(studio.taken(), 0);

  // Click "Step one decision" three times: each click is one more decision.
  const Rect step = studio.require_widget("timeline.step");
  for (int n = 1; n <= 3; ++n) {
    studio.click(step);
    ASSERT_TRUE(studio.wait_for([&] { return studio.taken() == n; }, 60s,
                                "decision " + std::to_string(n) + " after a click on Step"));
  }
  const int latest = studio.taken();
  EXPECT_GT(studio.shown(), 0) << "the view follows the run";

  // Drag the scrubber's handle to its left end: step 0 is shown.
  const Rect scrub = studio.require_widget("timeline.scrub");
  const int mid_y = scrub.y + scrub.h / 2;
  studio.drag(scrub.x + scrub.w - 4, mid_y, scrub.x + 2, mid_y);
  ASSERT_TRUE(studio.wait_for([&] { return studio.shown() == 0; }, 10s,
                              "step 0 after dragging the scrubber left"));
  // A click on the process strip's last cell shows the newest step.
  const Rect strip = studio.require_widget("timeline.strip");
  studio.click_at(strip.x + strip.w - 3, strip.y + strip.h / 2);
  ASSERT_TRUE(studio.wait_for([&] { return studio.shown() == latest; }, 10s,
                              "the newest step after a click on the strip's end"));

  // Edit the entry's tags in the editor and save: the knowledge base on disk changes.
  const Rect editor = studio.require_widget("kb.editor");
  for (int i = 0; i < 10 && !studio.widget("kb.save"); ++i) {
    studio.wheel_down(editor);
    std::this_thread::sleep_for(300ms);
  }
  const Rect tags = studio.require_widget("kb.tags");
  studio.click(tags);
  // Typing before the field has the keyboard would drive the agent (A and D are keys).
  ASSERT_TRUE(studio.wait_for([&] { return studio.active_control() == "kb.tags"; }, 10s,
                              "the tags field to take the keyboard"));
  studio.chord("ctrl+a");
  studio.type("typed-by-hand, mouse");
  std::this_thread::sleep_for(300ms);
  studio.click(studio.require_widget("kb.save"));
  std::optional<core::KbEntry> saved;
  ASSERT_TRUE(studio.wait_for(
      [&] {
        auto kb = core::KbStore::open(dir.file("kb.sqlite"));
        if (!kb) return false;
        auto e = (*kb)->get(entry_id);
        if (!e || e->revision < 2) return false;
        saved = *e;
        return true;
      },
      20s, "the saved entry"));
  EXPECT_EQ(saved->tags, (std::vector<std::string>{"typed-by-hand", "mouse"}));
  EXPECT_EQ(saved->description, test::sample_kb_entry().description) << "only the tags changed";
}

}  // namespace
}  // namespace cogddn::studio
