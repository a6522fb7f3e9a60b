// Entry names and validation.
#include "core/kb/entry.h"

#include <algorithm>
#include <cmath>

namespace cogddn::core {

std::string_view kb_source_name(KbSource source) {
  switch (source) {
    case KbSource::Expert:
      return "expert";
    case KbSource::Reflection:
      return "reflection";
    case KbSource::User:
      return "user";
  }
  return "user";
}

std::optional<KbSource> parse_kb_source(std::string_view name) {
  if (name == "expert") return KbSource::Expert;
  if (name == "reflection") return KbSource::Reflection;
  if (name == "user") return KbSource::User;
  return std::nullopt;
}

Status validate_kb_entry(const KbEntry& entry) {
  if (auto s = validate_situation(entry.situation); !s) return s.error();
  if (entry.decision.empty()) return Error{"decision", "needs at least one action"};
  if (entry.done_box) {
    const PixelBox& b = *entry.done_box;
    if (b.empty() || b.x0 < 0 || b.y0 < 0)
      return Error{"done_box", "must be a non-empty box with x0, y0 >= 0"};
  }
  if (entry.target_position_m) {
    const Vec3& p = *entry.target_position_m;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Error{"target_position_m", "must be finite"};
  }
  if (entry.step < -1) return Error{"step", "must be >= 0, or -1 when unknown"};
  for (size_t i = 0; i < entry.tags.size(); ++i) {
    if (entry.tags[i].empty()) return Error{"tags[" + std::to_string(i) + "]", "is empty"};
  }
  return Ok{};
}

std::string decision_text(const std::vector<Action>& decision) {
  std::string out;
  for (Action a : decision) {
    if (!out.empty()) out += ", ";
    out += action_name(a);
  }
  return out;
}

std::string entry_ids_text(const std::vector<int64_t>& ids) {
  std::string out;
  const size_t shown = std::min<size_t>(ids.size(), 4);
  for (size_t i = 0; i < shown; ++i)
    out += (i == 0                                  ? ""
            : i + 1 == shown && shown == ids.size() ? " and "
                                                    : ", ") +
           std::string("#") + std::to_string(ids[i]);
  if (shown < ids.size()) out += ", ...";
  return out;
}

bool has_tag(const KbEntry& e, std::string_view tag) {
  return std::find(e.tags.begin(), e.tags.end(), tag) != e.tags.end();
}

std::optional<std::string> tag_value(const KbEntry& e, std::string_view prefix) {
  for (const std::string& t : e.tags)
    if (t.size() > prefix.size() && t.compare(0, prefix.size(), prefix) == 0)
      return t.substr(prefix.size());
  return std::nullopt;
}

}  // namespace cogddn::core
