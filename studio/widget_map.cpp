#include "studio/widget_map.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/common/file_write.h"
#include "core/common/json_view.h"

namespace cogddn::studio {

namespace {

using Rect = std::array<int, 4>;

struct WidgetMap {
  bool enabled = false;
  std::map<std::string, Rect> items, written;
  std::string active, written_active;  // the named item being used (a text field typed in)
};

WidgetMap& widget_map() {
  static WidgetMap map;
  return map;
}

}  // namespace

void begin_widget_map(bool enabled) {
  widget_map().enabled = enabled;
  widget_map().items.clear();
  widget_map().active.clear();
}

void name_item(const char* name) {
  WidgetMap& map = widget_map();
  if (!map.enabled) return;
  if (ImGui::IsItemActive()) map.active = name;
  // Only the part on screen: an item scrolled out of its panel cannot be clicked.
  const ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 clip_lo = draw->GetClipRectMin(), clip_hi = draw->GetClipRectMax();
  const ImVec2 item_lo = ImGui::GetItemRectMin(), item_hi = ImGui::GetItemRectMax();
  const ImVec2 lo{std::max(item_lo.x, clip_lo.x), std::max(item_lo.y, clip_lo.y)};
  const ImVec2 hi{std::min(item_hi.x, clip_hi.x), std::min(item_hi.y, clip_hi.y)};
  if (hi.x - lo.x < 1 || hi.y - lo.y < 1) return;
  map.items[name] = {int(std::lround(lo.x)), int(std::lround(lo.y)), int(std::lround(hi.x - lo.x)),
                     int(std::lround(hi.y - lo.y))};
}

core::Status write_widget_map(const std::string& path) {
  WidgetMap& map = widget_map();
  if (map.items == map.written && map.active == map.written_active) return core::Ok{};
  core::Json j = core::Json::object();
  for (const auto& [name, rect] : map.items) j[name] = rect;
  j["active"] = map.active;
  if (auto s = core::write_file_atomic(path, j.dump() + "\n"); !s) return s;
  map.written = map.items;
  map.written_active = map.active;
  return core::Ok{};
}

}  // namespace cogddn::studio
