// The timeline: reset, step back, one decision, play / pause, step forward, follow; a
// scrubber over every recorded step (coloured by the process that ran) and the speed; the
// episode's status and score so far.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "studio/panels/panels.h"
#include "studio/panels/style.h"
#include "studio/widget_map.h"

namespace cogddn::studio {

namespace {

// One cell per step, coloured by process; click or drag to scrub.
void process_strip(ViewModel& vm) {
  const std::vector<StepSummary>& steps = vm.steps();
  const float width = ImGui::GetContentRegionAvail().x;
  const float height = 14;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##strip", {std::max(width, 1.f), height});
  name_item("timeline.strip");
  const int n = int(steps.size());
  if (n == 0) return;
  const float cell = width / float(n);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int i = 0; i < n; ++i) {
    const StepSummary& s = steps[size_t(i)];
    const ImU32 colour = s.decided ? process_colour(s.process) : IM_COL32(60, 60, 70, 255);
    const float x0 = origin.x + i * cell;
    draw->AddRectFilled({x0, origin.y}, {x0 + std::max(cell - 1.f, 1.f), origin.y + height},
                        colour);
    if (s.decided && !s.success)
      draw->AddRectFilled({x0, origin.y + height - 3},
                          {x0 + std::max(cell - 1.f, 1.f), origin.y + height},
                          IM_COL32(255, 60, 60, 255));
  }
  const float sx = origin.x + (vm.selected_step() + 0.5f) * cell;
  draw->AddTriangleFilled({sx - 5, origin.y - 1}, {sx + 5, origin.y - 1}, {sx, origin.y + 6},
                          IM_COL32_WHITE);
  if (ImGui::IsItemActive()) {
    const int step = int((ImGui::GetIO().MousePos.x - origin.x) / cell);
    if (step != vm.selected_step()) vm.scrub(step);
  }
  if (ImGui::IsItemHovered()) {
    const int step = std::clamp(int((ImGui::GetIO().MousePos.x - origin.x) / cell), 0, n - 1);
    ImGui::SetTooltip("step %d: %s", step,
                      steps[size_t(step)].decided
                          ? core::step_process_name(steps[size_t(step)].process)
                          : "undecided");
  }
}

// The session reports a missing path as a negative or infinite length.
std::string metres_or(double m, const char* otherwise) {
  if (!std::isfinite(m) || m < 0) return otherwise;
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", m);
  return text;
}

void status_line(ViewModel& vm, double now_ms) {
  const core::SessionStatus& s = vm.status();
  const LoadedRun* run = vm.run();
  if (vm.busy()) {
    static const char* kDots[] = {".  ", ".. ", "..."};
    ImGui::TextColored(kTextWarning, "deciding%s", kDots[int(now_ms / 300) % 3]);
    ImGui::SameLine();
  }
  ImGui::Text(
      "%s  |  step %d of %d  |  NSR %d  SSR %d  SPL %.3f  |  path %.2f m  shortest %s  "
      "nearest goal %s",
      core::run_state_name(s.state), s.steps, run ? run->spec.max_steps : 0,
      int(s.score.navigation_success), int(s.score.selection_success), s.score.spl, s.path_length_m,
      metres_or(s.shortest_length_m, "unreachable").c_str(),
      metres_or(s.nearest_goal_m, "none in the house").c_str());
  if (vm.experiences().total_stored() > 0) {
    ImGui::SameLine();
    ImGui::TextColored(kTextMuted, "|  %zu reflections stored", vm.experiences().total_stored());
  }
  const Notice& notice = vm.notice();
  const std::string sink_error = vm.experiences().last_error();
  if (!sink_error.empty())
    ImGui::TextColored(kTextError, "knowledge base: %s", sink_error.c_str());
  else if (!notice.text.empty())
    ImGui::TextColored(notice.error ? kTextError : kTextMuted, "%s", notice.text.c_str());
}

}  // namespace

void draw_timeline_panel(ViewModel& vm, double now_ms) {
  const bool has_run = vm.run() && !vm.loading();
  ImGui::BeginDisabled(!has_run);
  if (ImGui::Button("Reset")) vm.reset();
  ImGui::SameLine();
  if (ImGui::Button("<  Back")) vm.step_back();
  ImGui::SameLine();
  ImGui::BeginDisabled(!vm.can_act());
  if (ImGui::Button("Step one decision")) vm.step_agent();
  name_item("timeline.step");
  ImGui::SameLine();
  if (vm.playing()) {
    if (ImGui::Button("Pause")) vm.pause();
  } else if (ImGui::Button(" Play ")) {
    vm.play();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Forward  >")) vm.step_forward();
  ImGui::SameLine();
  ImGui::BeginDisabled(vm.following());
  if (ImGui::Button("Follow the run")) vm.follow_latest();
  ImGui::EndDisabled();
  ImGui::SameLine(0, 24);
  float speed = vm.speed();
  ImGui::SetNextItemWidth(220);
  if (ImGui::SliderFloat("decisions/s", &speed, kMinSpeed, kMaxSpeed,
                         speed >= kMaxSpeed ? "max" : "%.2f", ImGuiSliderFlags_Logarithmic))
    vm.set_speed(speed);

  int step = vm.selected_step();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##scrub", &step, 0, std::max(0, vm.latest_step()), "step %d"))
    vm.scrub(step);
  name_item("timeline.scrub");
  process_strip(vm);
  ImGui::EndDisabled();
  status_line(vm, now_ms);
}

}  // namespace cogddn::studio
