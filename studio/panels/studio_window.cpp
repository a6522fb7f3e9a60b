// The tiling: every panel as a fixed ImGui window at its layout rectangle, and invisible
// buttons in the gaps between them that drag the splitters.
#include <imgui.h>
#include <imgui_internal.h>

#include "studio/panels/panels.h"

namespace cogddn::studio {

namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

void draw_splitters(ViewModel& vm, const Layout& layout, float width, float height) {
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({width, height});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
  ImGui::Begin("##splitters", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                   ImGuiWindowFlags_NoMove);
  // The splitters' window spans the screen but owns only the gaps: it must stay behind the
  // panels. ImGui puts windows created with NoBringToFrontOnFocus at the back in creation
  // order, which left this first-created one in front, taking every click and hover.
  ImGui::BringWindowToDisplayBack(ImGui::GetCurrentWindow());
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int k = 0; k < kSplitterCount; ++k) {
    const Rect& r = layout.splitters[size_t(k)];
    if (r.w < 1 || r.h < 1) continue;
    const auto which = Splitter(k);
    ImGui::SetCursorScreenPos({r.x, r.y});
    ImGui::PushID(k);
    ImGui::InvisibleButton("##split", {r.w, r.h});
    ImGui::PopID();
    const bool active = ImGui::IsItemActive();
    if (active || ImGui::IsItemHovered()) {
      ImGui::SetMouseCursor(splitter_is_vertical(which) ? ImGuiMouseCursor_ResizeEW
                                                        : ImGuiMouseCursor_ResizeNS);
      draw->AddRectFilled({r.x, r.y}, {r.x + r.w, r.y + r.h},
                          ImGui::GetColorU32(ImGuiCol_SeparatorHovered));
    }
    if (active) {
      const ImVec2 delta = ImGui::GetIO().MouseDelta;
      drag_splitter(vm.layout, which, delta.x, delta.y, width, height);
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace

void draw_studio(ViewModel& vm, TextureCache& textures, float width, float height, double now_ms) {
  const Layout layout = compute_layout(width, height, vm.layout);
  draw_splitters(vm, layout, width, height);
  for (int p = 0; p < kPanelCount; ++p) {
    const auto panel = Panel(p);
    const Rect& r = layout.panels[size_t(p)];
    if (r.w < 1 || r.h < 1) continue;
    ImGui::SetNextWindowPos({r.x, r.y});
    ImGui::SetNextWindowSize({r.w, r.h});
    if (ImGui::Begin(panel_title(panel), nullptr, kPanelFlags)) {
      switch (panel) {
        case Panel::Setup:
          draw_setup_panel(vm);
          break;
        case Panel::Manual:
          draw_manual_panel(vm);
          break;
        case Panel::Egocentric:
          draw_egocentric_panel(vm, textures);
          break;
        case Panel::Topdown:
          draw_topdown_panel(vm, textures);
          break;
        case Panel::Thought:
          draw_thought_panel(vm);
          break;
        case Panel::Knowledge:
          draw_kb_panel(vm);
          break;
        case Panel::Timeline:
          draw_timeline_panel(vm, now_ms);
          break;
      }
    }
    ImGui::End();
  }
}

}  // namespace cogddn::studio
