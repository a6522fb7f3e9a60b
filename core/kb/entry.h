// One experience of the knowledge base: the situation an agent was in, what it saw (a
// frame), and the Description, Reasoning and Decision (D, R, S) that answered it.
// Entries are values; the store assigns id, timestamps and revision.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/agent/action.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/kb/situation.h"

namespace cogddn::core {

// Where an entry came from: the A* expert, the analytic process (reflection), or a person.
enum class KbSource { Expert, Reflection, User };

// "expert", "reflection", "user".
std::string_view kb_source_name(KbSource source);
std::optional<KbSource> parse_kb_source(std::string_view name);

struct KbEntry {
  int64_t id = 0;          // assigned by the store (> 0); negative for episode-local entries
  int64_t created_ms = 0;  // Unix epoch milliseconds, UTC; the store sets it when 0
  int64_t updated_ms = 0;  // set by the store on every write
  int64_t revision = 0;    // 1 when created, +1 on every update: the HTTP ETag
  KbSource source = KbSource::Expert;

  std::string demand;   // the instruction in plain words
  Situation situation;  // includes O_m's categories (situation.target_categories)
  // The target's centre in the level camera frame of perception (detection.h: metres,
  // x right, y up, z forward); nullopt when exploring.
  std::optional<Vec3> target_position_m;
  // A PNG of the egocentric frame; a relative path is relative to the KB file's folder.
  std::string frame_path;

  std::string description;           // D
  std::string reasoning;             // R
  std::vector<Action> decision;      // S: one action (exploit) or a sequence (explore)
  std::optional<PixelBox> done_box;  // the 2D box selected with Done, when S ends with Done

  std::vector<std::string> tags;
  std::string episode_id;  // the episode it came from ("" when not from an episode)
  int step = -1;           // the step within that episode; -1 when unknown

  bool operator==(const KbEntry&) const = default;
};

// Checks what the store requires of an entry's content (not id, timestamps or revision);
// the error names the field.
Status validate_kb_entry(const KbEntry& entry);

// "MoveAhead, RotateLeft" for display.
std::string decision_text(const std::vector<Action>& decision);
// Whether the entry carries `tag`, and the rest of its first tag starting with `prefix`
// ("holder:" of "holder:Sofa"; nullopt when none does).
bool has_tag(const KbEntry& entry, std::string_view tag);
std::optional<std::string> tag_value(const KbEntry& entry, std::string_view prefix);
// "#12, #40 and #41" for a Reasoning that names its entries (at most four shown, then "...").
std::string entry_ids_text(const std::vector<int64_t>& ids);

}  // namespace cogddn::core
