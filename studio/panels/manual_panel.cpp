// Manual control: the six actions as buttons (the keys are read in the app through GLFW),
// and the object a manual Done will select.
#include <imgui.h>

#include <cstdio>

#include "studio/manual_keys.h"
#include "studio/panels/panels.h"
#include "studio/panels/style.h"

namespace cogddn::studio {

namespace {

void action_button(ViewModel& vm, core::Action a, float width) {
  char label[64];
  std::snprintf(label, sizeof label, "%s  [%s]", std::string(core::action_name(a)).c_str(),
                manual_key_name(a));
  if (ImGui::Button(label, {width, 0})) vm.act(a);
}

}  // namespace

void draw_manual_panel(ViewModel& vm) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float half = (ImGui::GetContentRegionAvail().x - spacing) * 0.5f;
  ImGui::BeginDisabled(!vm.can_act());
  action_button(vm, core::Action::MoveAhead, -1);
  action_button(vm, core::Action::RotateLeft, half);
  ImGui::SameLine();
  action_button(vm, core::Action::RotateRight, half);
  action_button(vm, core::Action::LookUp, half);
  ImGui::SameLine();
  action_button(vm, core::Action::LookDown, half);
  action_button(vm, core::Action::Done, -1);
  ImGui::EndDisabled();
  if (const auto& box = vm.picked_box()) {
    ImGui::TextColored(kTextGood, "Done selects (%d, %d) - (%d, %d)", box->x0, box->y0, box->x1,
                       box->y1);
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, kTextMuted);
    ImGui::TextWrapped("Done's object: click it in the egocentric view at the newest step.");
    ImGui::PopStyleColor();
  }
  ImGui::BeginDisabled(vm.selected_step() == vm.latest_step());
  if (ImGui::Button("Show the newest step")) vm.scrub(vm.latest_step());
  ImGui::EndDisabled();
  ImGui::TextColored(kTextMuted, "Keys act when no text field has focus.");
}

}  // namespace cogddn::studio
