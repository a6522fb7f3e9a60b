#include "studio/panels/style.h"

namespace cogddn::studio {

ImU32 process_colour(core::StepProcess process) {
  switch (process) {
    case core::StepProcess::Explore:
      return IM_COL32(70, 130, 240, 255);
    case core::StepProcess::ExploreQueued:
      return IM_COL32(120, 170, 250, 255);
    case core::StepProcess::Exploit:
      return IM_COL32(60, 190, 90, 255);
    case core::StepProcess::ExploitKb:
      return IM_COL32(40, 200, 190, 255);
    case core::StepProcess::ExploitQueued:
      return IM_COL32(130, 220, 140, 255);
    case core::StepProcess::Reflect:
      return IM_COL32(230, 70, 60, 255);
    case core::StepProcess::ReflectQueued:
      return IM_COL32(245, 140, 120, 255);
    case core::StepProcess::Manual:
      return IM_COL32(170, 170, 170, 255);
    case core::StepProcess::Baseline:
      return IM_COL32(170, 110, 220, 255);
    case core::StepProcess::None:
      return IM_COL32(70, 70, 80, 255);
  }
  return IM_COL32(70, 70, 80, 255);
}

void labelled_text(const char* label, const std::string& text) {
  ImGui::TextColored(kTextLabel, "%s", label);
  ImGui::SameLine();
  ImGui::TextWrapped("%s", text.empty() ? "-" : text.c_str());
}

std::string actions_text(const std::vector<core::Action>& actions) {
  std::string out;
  for (size_t i = 0; i < actions.size(); ++i) {
    size_t j = i;
    while (j + 1 < actions.size() && actions[j + 1] == actions[i]) ++j;
    if (!out.empty()) out += ", ";
    out += std::string(core::action_name(actions[i]));
    if (j > i) out += " x" + std::to_string(j - i + 1);
    i = j;
  }
  return out.empty() ? "-" : out;
}

}  // namespace cogddn::studio
