// The platform glue, kept thin as Dear ImGui's own examples keep theirs: a GLFW window
// (sim::GlfwContext), Dear ImGui's GLFW and OpenGL 3 backends, the frame loop, the manual
// control keys, and reading the window back for --headless-screenshot. Everything on
// screen is drawn by the panels from the view model.
#pragma once

#include <string>

#include "core/common/result.h"
#include "studio/view_model.h"

namespace cogddn::studio {

struct AppOptions {
  int width = 1440, height = 900;
  // Non-empty: start the run, take `screenshot_steps` decisions, draw, write this PNG, exit.
  std::string screenshot_path;
  int screenshot_steps = 0;
  double screenshot_timeout_s = 600;  // give up when the run has not got there by then
  // Non-empty: keep the named controls' rectangles in this JSON file (studio/widget_map.h).
  std::string widget_map_path;
};

// Opens the window and runs the studio until it is closed (or the screenshot is written).
// Errors: no display, no OpenGL 3.3 context, a run that failed to load or to step while
// taking the screenshot, a PNG that could not be written.
core::Status run_app(ViewModel& vm, const AppOptions& options);

}  // namespace cogddn::studio
