#include "studio/app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <vector>

#include "core/common/clock.h"
#include "sim/render/gl_table.h"
#include "sim/render/glfw/glfw_context.h"
#include "studio/manual_keys.h"
#include "studio/panels/panels.h"
#include "studio/widget_map.h"

namespace cogddn::studio {

namespace {

struct KeyPress {
  int key, mods;
};

// Presses wait for the frame, when ImGui knows whether a text field has the keyboard.
std::vector<KeyPress>& pending_keys(GLFWwindow* window) {
  return *static_cast<std::vector<KeyPress>*>(glfwGetWindowUserPointer(window));
}

void on_key(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_PRESS) pending_keys(window).push_back({key, mods});
}

// The view model's time base: the steady clock in milliseconds.
double now_ms() {
  return double(core::steady_ns()) / 1e6;
}

void style_studio() {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0;
  style.FrameRounding = 3;
  style.WindowBorderSize = 1;
  style.WindowPadding = {8, 6};
  style.ItemSpacing = {6, 5};
}

// The back buffer as an RGB image (row 0 at the top), read through the window's GL table.
core::Image read_back(const sim::GlTable& gl, int width, int height) {
  core::Image image(width, height, 3);
  std::vector<uint8_t> rows(size_t(width) * height * 3);
  gl.Finish();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  gl.ReadBuffer(GL_BACK);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  const size_t stride = size_t(width) * 3;
  for (int y = 0; y < height; ++y)
    std::copy_n(rows.data() + size_t(height - 1 - y) * stride, stride,
                image.pixels.data() + size_t(y) * stride);
  return image;
}

// --headless-screenshot: load, step, let a few frames settle the layout and textures, capture.
class ScreenshotScript {
 public:
  explicit ScreenshotScript(const AppOptions& o)
      : options_(o), deadline_ms_(now_ms() + o.screenshot_timeout_s * 1000) {}

  // Advances the script after a frame was drawn; true when this frame is the one to keep.
  core::Result<bool> after_frame(ViewModel& vm) {
    if (now_ms() > deadline_ms_)
      return core::Error{
          "--headless-screenshot",
          "the run did not get to step " + std::to_string(options_.screenshot_steps) + " in time"};
    switch (stage_) {
      case Stage::Loading:
        if (vm.loading()) return false;
        if (!vm.run()) return core::Error{"run", vm.run_error()};
        if (options_.screenshot_steps > 0) vm.run_steps(options_.screenshot_steps);
        stage_ = Stage::Stepping;
        return false;
      case Stage::Stepping:
        if (vm.busy()) return false;
        if (vm.notice().error) return core::Error{"run", vm.notice().text};
        stage_ = Stage::Settling;
        return false;
      case Stage::Settling:
        return ++settled_frames_ >= 3;
    }
    return false;
  }

 private:
  enum class Stage { Loading, Stepping, Settling };
  AppOptions options_;
  double deadline_ms_;
  Stage stage_ = Stage::Loading;
  int settled_frames_ = 0;
};

}  // namespace

core::Status run_app(ViewModel& vm, const AppOptions& options) {
  auto context = sim::GlfwContext::create({options.width, options.height, "CogDDN Studio", true});
  if (!context) return context.error();
  auto gl = sim::GlTable::load(**context);
  if (!gl) return gl.error();
  GLFWwindow* window = (*context)->window();
  const bool screenshot = !options.screenshot_path.empty();
  glfwSwapInterval(screenshot ? 0 : 1);

  // Ours first: the ImGui backend chains to callbacks installed before it.
  std::vector<KeyPress> keys;
  glfwSetWindowUserPointer(window, &keys);
  glfwSetKeyCallback(window, on_key);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout lives in the view model
  style_studio();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  core::Status outcome = core::Ok{};
  {
    TextureCache textures(*gl);
    ScreenshotScript script(options);
    std::string shown_title;
    vm.start_run();
    while (!glfwWindowShouldClose(window)) {
      // Idle frames wait for input; frames with work in flight come at about 60 Hz.
      if (screenshot)
        glfwPollEvents();
      else
        glfwWaitEventsTimeout(vm.busy() || vm.loading() || vm.playing() ? 1.0 / 60 : 0.25);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      const bool typing = ImGui::GetIO().WantTextInput;
      for (const KeyPress& k : keys)
        if (auto action = manual_action_for_key(k.key, k.mods, typing)) vm.act(*action);
      keys.clear();

      const double now = now_ms();
      vm.tick(now);
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      begin_widget_map(!options.widget_map_path.empty());
      draw_studio(vm, textures, float(width), float(height), now);
      if (const std::string title = vm.window_title(); title != shown_title) {
        glfwSetWindowTitle(window, title.c_str());
        shown_title = title;
      }
      ImGui::Render();
      gl->Viewport(0, 0, width, height);
      const GLfloat background[] = {0.09f, 0.10f, 0.12f, 1.f};
      gl->ClearBufferfv(GL_COLOR, 0, background);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (!options.widget_map_path.empty())
        if (auto written = write_widget_map(options.widget_map_path); !written) {
          outcome = written.error();
          break;
        }

      if (screenshot) {
        auto done = script.after_frame(vm);
        if (!done) {
          outcome = done.error();
          break;
        }
        if (*done) {
          outcome = core::write_png(read_back(*gl, width, height), options.screenshot_path);
          if (outcome)
            std::printf("screenshot: %s (%dx%d) after %d steps, showing step %d\n",
                        options.screenshot_path.c_str(), width, height, vm.status().steps,
                        vm.selected_step());
          break;
        }
      }
      glfwSwapBuffers(window);
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwSetWindowUserPointer(window, nullptr);
  return outcome;
}

}  // namespace cogddn::studio
