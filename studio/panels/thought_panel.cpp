// The chain of thought of the selected step: which process ran, what perception and the
// matcher saw, Description / Reasoning / Decision, the knowledge-base entries consulted or
// written (click to open them), timings, and on demand the raw exchanges.
#include <imgui.h>

#include <cstdio>

#include "studio/panels/panels.h"
#include "studio/panels/style.h"

namespace cogddn::studio {

namespace {

void read_only_text(const char* id, const std::string& text, float lines) {
  ImGui::InputTextMultiline(id, const_cast<char*>(text.c_str()), text.size() + 1,
                            {-1, ImGui::GetTextLineHeight() * lines}, ImGuiInputTextFlags_ReadOnly);
}

void kb_links(ViewModel& vm, const char* label, const std::vector<int64_t>& ids) {
  ImGui::TextColored(kTextLabel, "%s", label);
  if (ids.empty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted("-");
    return;
  }
  for (int64_t id : ids) {
    ImGui::SameLine();
    char text[32];
    std::snprintf(text, sizeof text, "#%lld", static_cast<long long>(id));
    if (id > 0) {
      if (ImGui::SmallButton(text)) vm.open_kb_entry(id);
    } else {
      ImGui::TextColored(kTextMuted, "%s (merged at the episode's end)", text);
    }
  }
}

void perception_lines(const core::StepRecord& r) {
  std::string seen;
  for (const core::Detection& d : r.detections) {
    char item[96];
    std::snprintf(item, sizeof item, "%s %.1fm %+.0fdeg", d.category.c_str(), d.distance_m,
                  d.bearing_deg);
    seen += (seen.empty() ? "" : ", ") + std::string(item);
  }
  labelled_text("Sees", seen);
  std::string attributes, candidates, matched;
  for (const std::string& a : r.attributes) attributes += (attributes.empty() ? "" : ", ") + a;
  for (const std::string& c : r.candidates) candidates += (candidates.empty() ? "" : ", ") + c;
  for (const core::Match& m : r.matched) {
    char item[96];
    std::snprintf(item, sizeof item, "%s (%.2f)", m.category.c_str(), m.score);
    matched += (matched.empty() ? "" : ", ") + std::string(item);
  }
  if (!attributes.empty()) labelled_text("Attributes P", attributes);
  if (!candidates.empty()) labelled_text("Candidates T", candidates);
  labelled_text("Matched O_m", matched.empty() ? r.match_explanation : matched);
}

void timings_line(const core::StepRecord& r) {
  const core::StepTimings& t = r.timings;
  ImGui::TextColored(
      kTextMuted,
      "render %.1f ms  perceive %.1f  match %.1f  decide %.1f  act %.1f  |  memory %s  |  %s",
      t.observe_ms, t.perceive_ms, t.match_ms, t.decide_ms, t.act_ms,
      r.memory_mode.empty() ? "-" : r.memory_mode.c_str(),
      r.modality.empty() ? "-" : r.modality.c_str());
}

void exchanges(const core::StepRecord& r) {
  if (r.thought.exchanges.empty()) {
    ImGui::TextColored(kTextMuted, "No exchanges recorded for this step.");
    return;
  }
  for (size_t i = 0; i < r.thought.exchanges.size(); ++i) {
    const core::Exchange& x = r.thought.exchanges[i];
    char title[192];
    const std::string tries =
        x.attempts.size() > 1 ? "  |  " + std::to_string(x.attempts.size()) + " attempts" : "";
    std::snprintf(title, sizeof title, "%s  |  %s  |  %.1f ms  |  %d+%d tokens%s%s###exchange%zu",
                  x.role.c_str(), x.model.c_str(), x.latency_ms, x.prompt_tokens,
                  x.completion_tokens, tries.c_str(), x.fallback ? "  |  FALLBACK" : "", i);
    if (!ImGui::CollapsingHeader(title)) continue;
    ImGui::PushID(int(i));
    if (!x.error.empty()) ImGui::TextColored(kTextError, "%s", x.error.c_str());
    for (size_t k = 0; k < x.attempts.size(); ++k) {
      const core::ModelAttempt& a = x.attempts[k];
      const std::string status = a.status ? "HTTP " + std::to_string(a.status) : "no reply";
      ImGui::TextColored(a.error.empty() ? kTextMuted : kTextWarning,
                         "attempt %zu: %s, %.1f ms%s%s", k + 1, status.c_str(), a.latency_ms,
                         a.error.empty() ? "" : ": ", a.error.c_str());
    }
    ImGui::TextColored(kTextLabel, "prompt");
    read_only_text("##prompt", x.prompt, 8);
    ImGui::TextColored(kTextLabel, "reply");
    read_only_text("##reply", x.reply, 6);
    ImGui::PopID();
  }
}

}  // namespace

void draw_thought_panel(ViewModel& vm) {
  const core::StepRecord* r = vm.thought_record();
  if (!r) {
    ImGui::TextColored(kTextMuted, "%s", vm.loading() ? "Loading the run..." : "No run.");
    return;
  }
  if (vm.thought_is_previous())
    ImGui::TextColored(
        kTextMuted, "Step %d is not decided yet; the decision that led to it:", vm.selected_step());
  if (!r->action) {
    ImGui::TextColored(kTextMuted, "Step %d: not decided yet. Step, play or drive by hand.",
                       r->step);
    return;
  }

  ImGui::Text("Step %d", r->step);
  ImGui::SameLine();
  const ImU32 colour = process_colour(r->process);
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colour), "[%s]",
                     core::step_process_name(r->process));
  ImGui::SameLine();
  ImGui::Text("-> %s", std::string(core::action_name(*r->action)).c_str());
  ImGui::SameLine();
  if (r->action_success)
    ImGui::TextColored(kTextGood, "ok");
  else
    ImGui::TextColored(kTextError, "failed: %s", r->action_message.c_str());
  ImGui::TextColored(kTextMuted, "%s%s", core::to_string(r->pose).c_str(),
                     r->obstacle_flag ? "  |  obstacle flag X set" : "");
  if (r->hindrance)
    ImGui::TextColored(kTextWarning, "Hindrance (%s): %s", core::hindrance_name(r->hindrance->kind),
                       r->hindrance->detail.c_str());
  ImGui::Separator();

  if (ImGui::BeginChild("##thought", {0, 0}, false)) {
    perception_lines(*r);
    ImGui::Spacing();
    labelled_text("Description", r->thought.description);
    labelled_text("Reasoning  ", r->thought.reasoning);
    labelled_text("Decision   ", actions_text(r->thought.decision));
    if (!r->queue.empty()) labelled_text("Queued S_q ", actions_text(r->queue));
    if (r->selected_box) {
      char box[64];
      std::snprintf(box, sizeof box, "(%d, %d) - (%d, %d)", r->selected_box->x0,
                    r->selected_box->y0, r->selected_box->x1, r->selected_box->y1);
      labelled_text("Done's box ", box);
    }
    ImGui::Spacing();
    if (r->thought.kb_entry) kb_links(vm, "Decided by KB entry", {*r->thought.kb_entry});
    kb_links(vm, "KB consulted", r->kb_consulted);
    kb_links(vm, "KB written  ", r->kb_written);
    ImGui::Spacing();
    timings_line(*r);
    ImGui::Checkbox("Raw exchanges", &vm.thought.raw_exchanges);
    if (vm.thought.raw_exchanges) exchanges(*r);
  }
  ImGui::EndChild();
}

}  // namespace cogddn::studio
