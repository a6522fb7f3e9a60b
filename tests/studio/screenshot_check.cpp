// Under Xvfb: the real cogddn-studio starts, steps a run, writes its headless screenshot, and
// every panel in it shows something (pixel statistics per panel region from the studio's
// own layout: several distinct colours, and not all of it the panel's background).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/image.h"
#include "core/common/json_view.h"
#include "core/kb/store.h"
#include "studio/layout.h"
#include "tests/child_process.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::studio {
namespace {

struct Finished {
  int exit_status = -1;
  std::string output;
};

Finished run_program(const std::vector<std::string>& args, const std::string& log) {
  return {test::run_to_end(args, log), test::read_file_text(log)};
}

struct RegionStats {
  size_t distinct = 0;        // colours, 5 bits per channel
  double not_background = 0;  // share of pixels unlike the region's commonest colour
};

RegionStats region_stats(const core::Image& image, const Rect& r) {
  std::map<uint32_t, size_t> counts;
  size_t total = 0;
  for (int y = int(r.y); y < int(r.y + r.h) && y < image.height; ++y)
    for (int x = int(r.x); x < int(r.x + r.w) && x < image.width; ++x) {
      const uint8_t* p = image.at(x, y);
      ++counts[uint32_t(p[0] >> 3) << 10 | uint32_t(p[1] >> 3) << 5 | uint32_t(p[2] >> 3)];
      ++total;
    }
  RegionStats s;
  s.distinct = counts.size();
  size_t commonest = 0;
  for (const auto& [colour, n] : counts) commonest = std::max(commonest, n);
  s.not_background = total ? 1.0 - double(commonest) / double(total) : 0;
  return s;
}

core::KbEntry kb_entry(int i) {
  core::KbEntry e = test::sample_kb_entry();
  e.description =
      "Experience " + std::to_string(i) + ": a mug on the counter, the floor ahead is clear.";
  e.situation.target_bearing_deg = -40 + 8 * i;
  return e;
}

TEST(StudioScreenshot, PanelsAreNotBlankAfterSteppingARun) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run (CTest does)";
  test::TempDir dir;
  {
    auto kb = core::KbStore::open(dir.file("kb.sqlite"));
    ASSERT_TRUE(kb) << kb.error().message();
    for (int i = 0; i < 12; ++i) ASSERT_TRUE((*kb)->insert(kb_entry(i)));
  }
  const int width = 1280, height = 800, steps = 6;
  const std::string png = dir.file("studio.png");
  const Finished run = run_program(
      {COGDDN_STUDIO_EXE, "--headless-screenshot", png, "--steps", std::to_string(steps), "--seed",
       "3", "--demand", "I am thirsty", "--kb", dir.file("kb.sqlite"), "--kb-entry", "4",
       "--primitives", "--size", std::to_string(width) + "x" + std::to_string(height)},
      dir.file("studio.log"));
  ASSERT_EQ(run.exit_status, 0) << run.output;
  // The agent may end the episode early (its policies are tuned elsewhere), never late.
  int stepped = -1, shown = -1;
  const size_t line = run.output.find("screenshot: ");
  ASSERT_NE(line, std::string::npos) << run.output;
  ASSERT_EQ(std::sscanf(run.output.c_str() + run.output.find(" after ", line),
                        " after %d steps, showing step %d", &stepped, &shown),
            2)
      << run.output;
  EXPECT_GE(stepped, 1);
  EXPECT_LE(stepped, steps);
  EXPECT_EQ(shown, stepped - 1) << "the screenshot shows the newest decision";

  auto image = core::read_png(png);
  ASSERT_TRUE(image) << image.error().message();
  ASSERT_EQ(image->width, width);
  ASSERT_EQ(image->height, height);

  const Layout layout = compute_layout(float(width), float(height), LayoutState{});
  for (int p = 0; p < kPanelCount; ++p) {
    const auto panel = Panel(p);
    const RegionStats s = region_stats(*image, layout[panel]);
    const bool picture = panel == Panel::Egocentric || panel == Panel::Topdown;
    EXPECT_GE(s.distinct, picture ? 60u : 6u) << panel_title(panel);
    EXPECT_GE(s.not_background, picture ? 0.3 : 0.03) << panel_title(panel);
    std::printf("%-16s %5zu colours, %4.1f%% not background\n", panel_title(panel), s.distinct,
                100 * s.not_background);
  }
  // --kb-entry opened the editor in the knowledge base's lower part (its fields and buttons;
  // closed, it is one line of text).
  Rect editor = layout[Panel::Knowledge];
  editor.y += editor.h * 0.6f;
  editor.h *= 0.4f;
  const RegionStats e = region_stats(*image, editor);
  EXPECT_GE(e.not_background, 0.08) << "the entry editor is not on screen";
  std::printf("%-16s %5zu colours, %4.1f%% not background\n", "(entry editor)", e.distinct,
              100 * e.not_background);
}

// The step line sits right above the egocentric image; a detection whose box touches the
// image's top edge keeps its label inside the image instead of writing over that line.
TEST(StudioScreenshot, DetectionLabelsStayInsideTheEgocentricImage) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run under xvfb-run (CTest does)";
  test::TempDir dir;
  // gen:3's first view has a doorway whose box reaches the top of the frame.
  const std::string png = dir.file("studio.png"), map = dir.file("widgets.json");
  const Finished run =
      run_program({COGDDN_STUDIO_EXE, "--headless-screenshot", png, "--steps", "1", "--seed", "3",
                   "--primitives", "--size", "1440x900", "--widget-map", map},
                  dir.file("studio.log"));
  ASSERT_EQ(run.exit_status, 0) << run.output;
  auto image = core::read_png(png);
  ASSERT_TRUE(image) << image.error().message();
  std::ifstream in(map);
  const core::Json widgets = core::Json::parse(in);
  ASSERT_TRUE(widgets.contains("ego.image")) << widgets.dump();
  const int x0 = widgets["ego.image"][0], y0 = widgets["ego.image"][1];
  const int w = widgets["ego.image"][2];
  // Label text and boxes are drawn in the detection colour (studio/panels/style.h).
  const auto label_pixels = [&](int top, int bottom) {
    int n = 0;
    for (int y = std::max(top, 0); y < bottom && y < image->height; ++y)
      for (int x = x0; x < x0 + w && x < image->width; ++x) {
        const uint8_t* p = image->at(x, y);
        n += std::abs(p[0] - 255) < 20 && std::abs(p[1] - 196) < 30 && std::abs(p[2] - 40) < 40;
      }
    return n;
  };
  EXPECT_GT(label_pixels(y0, y0 + 20), 20) << "a label at the image's top edge";
  EXPECT_EQ(label_pixels(y0 - 16, y0), 0) << "label pixels on the step line above the image";
}

TEST(StudioScreenshot, AnEntryThatIsNotThereIsReportedBeforeAnyWindowOpens) {
  test::TempDir dir;
  ASSERT_TRUE(core::KbStore::open(dir.file("kb.sqlite")));
  const Finished run = run_program({COGDDN_STUDIO_EXE, "--headless-screenshot", dir.file("x.png"),
                                    "--kb", dir.file("kb.sqlite"), "--kb-entry", "77"},
                                   dir.file("studio.log"));
  EXPECT_NE(run.exit_status, 0);
  EXPECT_NE(run.output.find("--kb-entry"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("77"), std::string::npos) << run.output;
  EXPECT_FALSE(std::ifstream(dir.file("x.png")).good());
}

}  // namespace
}  // namespace cogddn::studio
