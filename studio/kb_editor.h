// Editing one knowledge-base entry on a shared SQLite file. Every save and delete passes
// the revision that was loaded (KbStore::update / remove with an expected revision), so a
// change made meanwhile through another connection — the HTTP API, a second studio, an
// evaluation merging reflections — comes back as a conflict that the user sees, theirs
// next to yours, and nothing is overwritten unless the user then chooses to.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/kb/store.h"

namespace cogddn::studio {

// The editable fields as text: the decision and the tags are comma-separated.
struct KbDraft {
  std::string description, reasoning, decision, tags;
  bool operator==(const KbDraft&) const = default;
};

KbDraft draft_of(const core::KbEntry& entry);
// `base` with the draft's fields; errors name the field ("decision[1]: ...", "tags").
core::Result<core::KbEntry> apply_draft(const core::KbEntry& base, const KbDraft& draft);

class KbEditor {
 public:
  enum class State {
    Closed,            // no entry open
    Editing,           // the draft is based on the entry's current revision
    Conflict,          // the entry changed (or went) elsewhere; theirs() vs draft()
    DeletedElsewhere,  // the entry went while the draft was clean
  };
  // What the user was doing when the conflict came up.
  enum class Intent { Save, Delete };

  explicit KbEditor(core::KbStore& store);

  // Opens an entry, dropping any draft (the panel asks first when dirty()).
  core::Status open(int64_t id);
  void close();
  State state() const { return state_; }
  // The entry as last read from the store.
  const std::optional<core::KbEntry>& loaded() const { return loaded_; }
  KbDraft& draft() { return draft_; }
  const KbDraft& draft() const { return draft_; }
  bool dirty() const { return loaded_ && !(draft_ == draft_of(*loaded_)); }
  // Back to the loaded content.
  void discard();

  // Writes the draft, expecting the loaded revision. On a stale revision nothing is written,
  // the state becomes Conflict and theirs() holds the entry as it is now.
  core::Status save();
  // Deletes the entry, expecting the loaded revision; a stale one is a Conflict as for save.
  core::Status remove();

  // Call when the file changed through another connection: a clean editor reloads the
  // entry, a dirty one turns into a Conflict.
  void check_for_changes();

  // Conflict resolution, each an explicit choice of the user.
  // Drops the draft and continues from theirs.
  void take_theirs();
  // Writes the draft over theirs (expecting their revision), deletes despite their change,
  // or saves the draft as a new entry when theirs was deleted.
  core::Status keep_mine();

  const std::optional<core::KbEntry>& theirs() const { return theirs_; }
  bool theirs_deleted() const { return theirs_deleted_; }
  Intent intent() const { return intent_; }
  // What happened last, in words for the panel.
  const std::string& notice() const { return notice_; }

 private:
  void load_entry(const core::KbEntry& entry);
  core::Status conflict(Intent intent, const core::KbError& error);
  void read_theirs();

  core::KbStore& store_;
  State state_ = State::Closed;
  std::optional<core::KbEntry> loaded_;
  KbDraft draft_;
  std::optional<core::KbEntry> theirs_;
  bool theirs_deleted_ = false;
  Intent intent_ = Intent::Save;
  std::string notice_;
};

}  // namespace cogddn::studio
