#include "studio/kb_editor.h"

namespace cogddn::studio {

namespace {

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    out.push_back(trimmed(std::string_view(text).substr(start, comma - start)));
    start = comma + 1;
  }
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string entry_name(int64_t id) {
  return "entry " + std::to_string(id);
}

}  // namespace

KbDraft draft_of(const core::KbEntry& entry) {
  return {entry.description, entry.reasoning, core::decision_text(entry.decision),
          joined(entry.tags)};
}

core::Result<core::KbEntry> apply_draft(const core::KbEntry& base, const KbDraft& draft) {
  core::KbEntry e = base;
  e.description = draft.description;
  e.reasoning = draft.reasoning;
  e.decision.clear();
  std::vector<std::string> actions = split_commas(draft.decision);
  if (actions.size() == 1 && actions[0].empty()) actions.clear();
  for (size_t i = 0; i < actions.size(); ++i) {
    auto a = core::parse_action(actions[i]);
    if (!a)
      return core::Error{"decision[" + std::to_string(i) + "]",
                         "\"" + actions[i] + "\" is not an action (" + core::action_list() + ")"};
    e.decision.push_back(*a);
  }
  // The Done box belongs to a decision that still ends with Done.
  if (e.decision.empty() || e.decision.back() != core::Action::Done) e.done_box.reset();
  e.tags.clear();
  for (const std::string& t : split_commas(draft.tags))
    if (!t.empty()) e.tags.push_back(t);
  if (auto valid = core::validate_kb_entry(e); !valid) return valid.error();
  return e;
}

KbEditor::KbEditor(core::KbStore& store) : store_(store) {}

void KbEditor::load_entry(const core::KbEntry& entry) {
  loaded_ = entry;
  draft_ = draft_of(entry);
  theirs_.reset();
  theirs_deleted_ = false;
  state_ = State::Editing;
}

core::Status KbEditor::open(int64_t id) {
  auto e = store_.get(id);
  if (!e) return e.error().as_error();
  load_entry(*e);
  notice_.clear();
  return core::Ok{};
}

void KbEditor::close() {
  state_ = State::Closed;
  loaded_.reset();
  theirs_.reset();
  theirs_deleted_ = false;
  draft_ = {};
  notice_.clear();
}

void KbEditor::discard() {
  if (loaded_) draft_ = draft_of(*loaded_);
}

void KbEditor::read_theirs() {
  auto now = store_.get(loaded_->id);
  theirs_deleted_ = !now && now.error().kind == core::KbErrorKind::NotFound;
  if (now)
    theirs_ = *now;
  else
    theirs_.reset();
}

core::Status KbEditor::conflict(Intent intent, const core::KbError& error) {
  intent_ = intent;
  state_ = State::Conflict;
  read_theirs();
  notice_ = theirs_deleted_
                ? entry_name(loaded_->id) + " was deleted elsewhere; nothing was written"
                : entry_name(loaded_->id) + " was changed elsewhere (revision " +
                      std::to_string(error.current_revision) + ", you loaded " +
                      std::to_string(loaded_->revision) + "); nothing was written";
  return core::Error{entry_name(loaded_->id), notice_};
}

core::Status KbEditor::save() {
  if (state_ != State::Editing || !loaded_) return core::Error{"editor", "no entry to save"};
  auto entry = apply_draft(*loaded_, draft_);
  if (!entry) {
    notice_ = entry.error().message();
    return entry.error();
  }
  auto written = store_.update(*entry, loaded_->revision);
  if (!written) {
    const core::KbError& e = written.error();
    if (e.kind == core::KbErrorKind::Conflict || e.kind == core::KbErrorKind::NotFound)
      return conflict(Intent::Save, e);
    notice_ = e.message();
    return e.as_error();
  }
  load_entry(*written);
  notice_ =
      "saved " + entry_name(written->id) + " as revision " + std::to_string(written->revision);
  return core::Ok{};
}

core::Status KbEditor::remove() {
  if (state_ != State::Editing || !loaded_) return core::Error{"editor", "no entry to delete"};
  const int64_t id = loaded_->id;
  auto removed = store_.remove(id, loaded_->revision);
  if (!removed) {
    const core::KbError& e = removed.error();
    if (e.kind == core::KbErrorKind::Conflict) return conflict(Intent::Delete, e);
    if (e.kind == core::KbErrorKind::NotFound) {
      close();
      notice_ = entry_name(id) + " was already deleted elsewhere";
      return core::Ok{};
    }
    notice_ = e.message();
    return e.as_error();
  }
  close();
  notice_ = "deleted " + entry_name(id);
  return core::Ok{};
}

void KbEditor::check_for_changes() {
  if (!loaded_ || state_ == State::Closed || state_ == State::DeletedElsewhere) return;
  if (state_ == State::Conflict) {
    read_theirs();  // theirs may have moved on again
    return;
  }
  auto now = store_.get(loaded_->id);
  if (!now && now.error().kind != core::KbErrorKind::NotFound)
    return;  // a busy file: try again later
  const bool gone = !now;
  if (!gone && now->revision == loaded_->revision) return;
  if (!dirty()) {
    if (gone) {
      state_ = State::DeletedElsewhere;
      notice_ = entry_name(loaded_->id) + " was deleted elsewhere";
    } else {
      load_entry(*now);
      notice_ = "reloaded " + entry_name(now->id) + ": changed elsewhere, now revision " +
                std::to_string(now->revision);
    }
    return;
  }
  intent_ = Intent::Save;
  state_ = State::Conflict;
  theirs_deleted_ = gone;
  if (gone)
    theirs_.reset();
  else
    theirs_ = *now;
  notice_ = gone ? entry_name(loaded_->id) + " was deleted elsewhere while you edited it"
                 : entry_name(loaded_->id) +
                       " was changed elsewhere while you edited it (now revision " +
                       std::to_string(now->revision) + ")";
}

void KbEditor::take_theirs() {
  if (state_ != State::Conflict) return;
  if (theirs_deleted_ || !theirs_) {
    const int64_t id = loaded_ ? loaded_->id : 0;
    close();
    notice_ = entry_name(id) + " is gone; your changes were dropped";
    return;
  }
  const core::KbEntry their = *theirs_;
  load_entry(their);
  notice_ = "continuing from their revision " + std::to_string(their.revision);
}

core::Status KbEditor::keep_mine() {
  if (state_ != State::Conflict || !loaded_) return core::Error{"editor", "no conflict to resolve"};
  if (theirs_deleted_) {
    if (intent_ == Intent::Delete) {
      close();
      notice_ = "the entry is already gone";
      return core::Ok{};
    }
    auto entry = apply_draft(*loaded_, draft_);
    if (!entry) {
      notice_ = entry.error().message();
      return entry.error();
    }
    auto inserted = store_.insert(*entry);
    if (!inserted) {
      notice_ = inserted.error().message();
      return inserted.error().as_error();
    }
    const int64_t old_id = loaded_->id;
    load_entry(*inserted);
    notice_ =
        entry_name(old_id) + " was deleted elsewhere; yours is now " + entry_name(inserted->id);
    return core::Ok{};
  }
  if (!theirs_) return core::Error{"editor", "their version could not be read; try again"};
  // The user has seen theirs: from now on the draft is based on their revision.
  const KbDraft mine = draft_;
  const core::KbEntry their = *theirs_;
  load_entry(their);
  draft_ = mine;
  return intent_ == Intent::Delete ? remove() : save();
}

}  // namespace cogddn::studio
