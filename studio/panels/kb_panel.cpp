// The knowledge base: a searchable, filterable, paged table of entries on the shared SQLite
// file, and an editor for one entry whose conflicts (a change made elsewhere) are shown as
// theirs next to yours.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>

#include "core/common/clock.h"
#include "studio/panels/panels.h"
#include "studio/panels/style.h"
#include "studio/widget_map.h"

namespace cogddn::studio {

namespace {

std::string targets(const core::KbEntry& e) {
  std::string out;
  for (const std::string& c : e.situation.target_categories) out += (out.empty() ? "" : ", ") + c;
  return out.empty() ? "-" : out;
}

constexpr core::KbSource kSources[] = {core::KbSource::Expert, core::KbSource::Reflection,
                                       core::KbSource::User};
constexpr core::KbProcess kProcesses[] = {core::KbProcess::Explore, core::KbProcess::Exploit};

// A combo of `any` then each of `values` by its name; true when the choice changed.
template <class Enum, size_t N>
bool filter_combo(const char* id, const char* any, const Enum (&values)[N],
                  std::string_view (*name_of)(Enum), std::optional<Enum>& choice) {
  std::string names[N];
  const char* labels[N + 1] = {any};
  int index = 0;  // 0 = any, else 1 + the value's place in `values`
  for (size_t i = 0; i < N; ++i) {
    names[i] = name_of(values[i]);
    labels[i + 1] = names[i].c_str();
    if (choice == values[i]) index = int(i) + 1;
  }
  if (!ImGui::Combo(id, &index, labels, int(N + 1))) return false;
  choice = index == 0 ? std::nullopt : std::optional(values[index - 1]);
  return true;
}

bool filters(KbBrowser& b) {
  bool changed = false;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.38f);
  changed |=
      ImGui::InputTextWithHint("##text", "search description, reasoning, demand", &b.filter.text);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  changed |=
      filter_combo("##source", "any source", kSources, core::kb_source_name, b.filter.source);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110);
  changed |=
      filter_combo("##process", "any process", kProcesses, core::kb_process_name, b.filter.process);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.3f);
  changed |= ImGui::InputTextWithHint("##category", "category", &b.filter.category);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
  changed |= ImGui::InputTextWithHint("##tag", "tag", &b.filter.tag);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("newest first", &b.filter.newest_first);
  return changed;
}

void table(ViewModel& vm, KbBrowser& b, float height) {
  const KbEditor& editor = *vm.kb_editor();
  const int64_t open_id = editor.loaded() ? editor.loaded()->id : 0;
  constexpr ImGuiTableFlags kFlags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                     ImGuiTableFlags_ScrollY | ImGuiTableFlags_Resizable |
                                     ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("##entries", 6, kFlags, {0, height})) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 44);
  ImGui::TableSetupColumn("source", ImGuiTableColumnFlags_WidthFixed, 70);
  ImGui::TableSetupColumn("process", ImGuiTableColumnFlags_WidthFixed, 56);
  ImGui::TableSetupColumn("targets", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn("decision", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableSetupColumn("description", ImGuiTableColumnFlags_WidthStretch, 2.4f);
  ImGui::TableHeadersRow();
  for (const core::KbEntry& e : b.result().entries) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char id[32];
    std::snprintf(id, sizeof id, "%lld", static_cast<long long>(e.id));
    if (ImGui::Selectable(id, e.id == open_id, ImGuiSelectableFlags_SpanAllColumns))
      vm.open_kb_entry(e.id);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(std::string(core::kb_source_name(e.source)).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(std::string(core::kb_process_name(e.situation.process)).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(targets(e).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(actions_text(e.decision).c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(e.description.c_str());
  }
  ImGui::EndTable();
}

void pager(KbBrowser& b) {
  ImGui::BeginDisabled(b.page() <= 1);
  if (ImGui::SmallButton("< prev")) b.set_page(b.page() - 1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("page %d of %d  |  %lld entries match", b.page(), b.page_count(),
              static_cast<long long>(b.result().total));
  ImGui::SameLine();
  ImGui::BeginDisabled(b.page() >= b.page_count());
  if (ImGui::SmallButton("next >")) b.set_page(b.page() + 1);
  ImGui::EndDisabled();
}

void conflict_row(const char* field, const std::string& theirs, const std::string& mine) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextColored(kTextLabel, "%s", field);
  const bool differs = theirs != mine;
  ImGui::TableNextColumn();
  if (differs) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(90, 60, 20, 160));
  ImGui::TextWrapped("%s", theirs.c_str());
  ImGui::TableNextColumn();
  if (differs) ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, IM_COL32(20, 70, 90, 160));
  ImGui::TextWrapped("%s", mine.c_str());
}

void conflict_view(KbEditor& editor) {
  ImGui::TextColored(kTextWarning, "%s", editor.notice().c_str());
  const KbDraft& mine = editor.draft();
  if (editor.theirs_deleted()) {
    ImGui::TextWrapped("Theirs: deleted. Yours is kept below until you choose.");
  } else if (editor.theirs()) {
    const KbDraft theirs = draft_of(*editor.theirs());
    if (ImGui::BeginTable("##conflict", 3,
                          ImGuiTableFlags_BordersInner | ImGuiTableFlags_SizingStretchProp)) {
      char header[48];
      std::snprintf(header, sizeof header, "theirs (revision %lld)",
                    static_cast<long long>(editor.theirs()->revision));
      ImGui::TableSetupColumn("field", ImGuiTableColumnFlags_WidthFixed, 80);
      ImGui::TableSetupColumn(header);
      ImGui::TableSetupColumn(editor.intent() == KbEditor::Intent::Delete ? "yours (to delete)"
                                                                          : "yours");
      ImGui::TableHeadersRow();
      conflict_row("description", theirs.description, mine.description);
      conflict_row("reasoning", theirs.reasoning, mine.reasoning);
      conflict_row("decision", theirs.decision, mine.decision);
      conflict_row("tags", theirs.tags, mine.tags);
      ImGui::EndTable();
    }
  }
  const bool deleting = editor.intent() == KbEditor::Intent::Delete;
  const char* keep = editor.theirs_deleted()
                         ? (deleting ? "Fine, it is gone" : "Save mine as a new entry")
                         : (deleting ? "Delete anyway" : "Overwrite theirs with mine");
  if (ImGui::Button(keep)) editor.keep_mine();
  ImGui::SameLine();
  if (ImGui::Button(editor.theirs_deleted() ? "Drop mine" : "Take theirs")) editor.take_theirs();
}

void entry_editor(KbEditor& editor) {
  const core::KbEntry& e = *editor.loaded();
  ImGui::TextColored(kTextLabel, "#%lld", static_cast<long long>(e.id));
  ImGui::SameLine();
  ImGui::TextColored(kTextMuted, "revision %lld  |  %s  |  %s  |  targets %s  |  updated %s UTC",
                     static_cast<long long>(e.revision),
                     std::string(core::kb_source_name(e.source)).c_str(),
                     std::string(core::kb_process_name(e.situation.process)).c_str(),
                     targets(e).c_str(), core::utc_text(e.updated_ms).c_str());
  ImGui::TextColored(
      kTextMuted, "demand \"%s\"  |  bearing %+.0f deg, %.2f m  |  episode %s step %d",
      e.demand.c_str(), e.situation.target_bearing_deg, e.situation.target_distance_m,
      e.episode_id.empty() ? "-" : e.episode_id.c_str(), e.step);
  KbDraft& d = editor.draft();
  const float line = ImGui::GetTextLineHeight();
  ImGui::PushItemWidth(-90);
  ImGui::InputTextMultiline("description", &d.description, {-90, line * 3.2f});
  ImGui::InputTextMultiline("reasoning", &d.reasoning, {-90, line * 3.2f});
  ImGui::InputTextWithHint("decision", "MoveAhead, RotateLeft", &d.decision);
  ImGui::InputTextWithHint("tags", "kitchen, narrow", &d.tags);
  name_item("kb.tags");
  ImGui::PopItemWidth();
  ImGui::BeginDisabled(!editor.dirty());
  if (ImGui::Button("Save")) editor.save();
  name_item("kb.save");
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) editor.discard();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Delete...")) ImGui::OpenPopup("Delete entry?");
  ImGui::SameLine();
  if (ImGui::Button("Close")) editor.close();
  if (ImGui::BeginPopupModal("Delete entry?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Delete entry %lld (revision %lld) from the shared file?",
                static_cast<long long>(e.id), static_cast<long long>(e.revision));
    if (ImGui::Button("Delete")) {
      ImGui::CloseCurrentPopup();
      editor.remove();
    }
    ImGui::SameLine();
    if (ImGui::Button("Keep it")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void editor_view(KbEditor& editor) {
  switch (editor.state()) {
    case KbEditor::State::Closed:
      ImGui::TextColored(
          kTextMuted,
          "Pick an entry in the table, or a KB link in the chain of thought, to edit it.");
      break;
    case KbEditor::State::Editing:
      entry_editor(editor);
      break;
    case KbEditor::State::Conflict:
      conflict_view(editor);
      break;
    case KbEditor::State::DeletedElsewhere:
      if (ImGui::Button("Close")) editor.close();
      break;
  }
  if (editor.state() != KbEditor::State::Conflict && !editor.notice().empty())
    ImGui::TextColored(
        editor.state() == KbEditor::State::DeletedElsewhere ? kTextWarning : kTextMuted, "%s",
        editor.notice().c_str());
}

}  // namespace

void draw_kb_panel(ViewModel& vm) {
  KbBrowser* browser = vm.kb_browser();
  if (!browser) {
    ImGui::TextColored(kTextMuted, "No knowledge base open. Start the studio with --kb kb.sqlite");
    ImGui::TextColored(
        kTextMuted,
        "(the SQLite file the server and `cogddn kb` use; `cogddn kb build` makes one).");
    return;
  }
  ImGui::TextColored(kTextMuted, "%s", vm.kb()->path().c_str());
  if (filters(*browser)) browser->refresh();
  if (!browser->error().empty()) ImGui::TextColored(kTextError, "%s", browser->error().c_str());
  const float avail = ImGui::GetContentRegionAvail().y;
  table(vm, *browser, std::max(60.f, avail * 0.42f));
  pager(*browser);
  ImGui::Separator();
  if (ImGui::BeginChild("##editor", {0, 0}, false)) editor_view(*vm.kb_editor());
  ImGui::EndChild();
  name_item("kb.editor");
}

}  // namespace cogddn::studio
