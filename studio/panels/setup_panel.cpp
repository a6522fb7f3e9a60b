// Run setup: the house (generator seed or file), the demand, the agent and its backend,
// perception, memory and knowledge-base use; starting a new run; what the run is.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstring>

#include "studio/panels/panels.h"
#include "studio/panels/style.h"

namespace cogddn::studio {

namespace {

// A combo over fixed names; true when the choice changed.
template <size_t N>
bool name_combo(const char* label, std::string& value, const std::array<const char*, N>& names) {
  bool changed = false;
  if (ImGui::BeginCombo(label, value.c_str())) {
    for (const char* name : names)
      if (ImGui::Selectable(name, value == name)) {
        value = name;
        changed = true;
      }
    ImGui::EndCombo();
  }
  return changed;
}

void run_summary(const ViewModel& vm) {
  const LoadedRun* run = vm.run();
  if (!run) return;
  ImGui::Separator();
  ImGui::TextColored(kTextLabel, "Current run");
  labelled_text("house", run->spec.house);
  labelled_text("demand", "\"" + run->spec.demand + "\"");
  std::string goals;
  for (const std::string& g : run->spec.goal_categories) goals += (goals.empty() ? "" : ", ") + g;
  labelled_text("goals", goals + (run->goals_inferred ? " (inferred by the matcher)" : ""));
  ImGui::TextColored(kTextMuted, "(goals score the run; the agent never sees them)");
  labelled_text("start", core::to_string(run->spec.start));
  labelled_text("agent", core::agent_config_to_json(run->setup.agent).dump());
  ImGui::TextColored(kTextMuted, "KB: %zu entries (live)  |  built in %.0f ms", run->kb_entries,
                     run->load_ms);
}

}  // namespace

void draw_setup_panel(ViewModel& vm) {
  RunSetup& s = vm.setup();
  ImGui::PushItemWidth(-110);
  int source = int(s.house_source);
  ImGui::RadioButton("Generated", &source, int(HouseSource::Seed));
  ImGui::SameLine();
  ImGui::RadioButton("House file", &source, int(HouseSource::File));
  s.house_source = HouseSource(source);
  if (s.house_source == HouseSource::Seed)
    ImGui::InputInt("seed", &s.seed);
  else
    ImGui::InputTextWithHint("file", "house.json or houses.jsonl.gz#3", &s.house_file);
  ImGui::InputTextWithHint("demand", "I am thirsty", &s.demand);

  core::AgentConfig& a = s.agent;
  name_combo("agent", a.agent, kAgentNames);
  name_combo("backend", a.reasoner, kReasonerNames);
  int perception = int(a.perception.mode);
  // learned: the detector trained on this simulator's frames (docs/perception.md)
  ImGui::Combo("perception", &perception, "oracle\0noisy\0learned\0");
  a.perception.mode = core::PerceptionSpec::Mode(perception);
  if (a.perception.mode == core::PerceptionSpec::Mode::Learned) {
    int modality = int(a.perception.modality);
    ImGui::Combo("modality", &modality, "rgb (image only)\0rgbd (image + depth)\0");
    a.perception.modality = core::PerceptionSpec::Modality(modality);
  }
  int memory = int(a.memory);
  ImGui::Combo("memory", &memory, "short\0map\0");
  a.memory = core::MemoryMode(memory);
  int kb_use = int(a.kb_use);
  ImGui::Combo("kb use", &kb_use, "none\0exploit\0all\0");
  a.kb_use = core::KbUse(kb_use);
  ImGui::Checkbox("reflection", &a.reflection);
  ImGui::SameLine();
  ImGui::Checkbox("single-action exploit", &a.exploit_single_action);
  ImGui::Checkbox("oracle matcher", &a.oracle_matcher);
  ImGui::Checkbox("exploration prior", &a.exploration_prior);
  ImGui::SameLine();
  // Off by default: a correction written in one house misled the agent in others.
  ImGui::Checkbox("reflection across houses", &a.copy_reflection_across_houses);
  // Calibrated stopping: refuse a Done where past stops like it mostly failed (0 = off).
  const double stop_lo = 0, stop_hi = 1;
  ImGui::SliderScalar("stop min success", ImGuiDataType_Double, &a.stop_min_success, &stop_lo,
                      &stop_hi, "%.2f");
  // Calibrated reach: step closer before a Done where past stops say the target is farther.
  ImGui::SliderScalar("reach quantile", ImGuiDataType_Double, &a.reach_quantile, &stop_lo, &stop_hi,
                      "%.2f");
  ImGui::InputInt("max steps", &s.max_steps);
  ImGui::PopItemWidth();

  ImGui::BeginDisabled(vm.loading());
  if (ImGui::Button(vm.loading() ? "Loading..." : "Start run", {-1, 0})) vm.start_run();
  ImGui::EndDisabled();
  if (!vm.run_error().empty()) ImGui::TextColored(kTextError, "%s", vm.run_error().c_str());
  if (!vm.kb()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kTextMuted);
    ImGui::TextWrapped("No knowledge base (--kb FILE): nothing to consult.");
    ImGui::PopStyleColor();
  }
  run_summary(vm);
}

}  // namespace cogddn::studio
