// The top-down map: rooms, objects, the goal objects, the trajectory up to the selected
// step and the agent there.
#include <imgui.h>

#include <cstring>

#include "studio/panels/panels.h"
#include "studio/panels/style.h"

namespace cogddn::studio {

namespace {

// Identifies an overlay, so the map is drawn again only when what it shows changed.
uint64_t overlay_hash(const sim::TopdownOverlay& o, uint64_t run) {
  uint64_t h = 1469598103934665603ull ^ run;
  auto mix = [&h](double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (const core::Vec2& p : o.trajectory) mix(p.x), mix(p.z);
  if (o.agent) mix(o.agent->position.x), mix(o.agent->position.z), mix(o.agent->yaw_deg);
  mix(double(o.goal_objects.size()));
  return h;
}

}  // namespace

void draw_topdown_panel(ViewModel& vm, TextureCache& textures) {
  const LoadedRun* run = vm.run();
  if (!run) {
    ImGui::TextColored(kTextMuted, "%s", vm.loading() ? "Loading the run..." : "No run.");
    return;
  }
  std::string goals;
  for (const std::string& g : run->spec.goal_categories) goals += (goals.empty() ? "" : ", ") + g;
  ImGui::TextColored(kTextMuted, "%s  |  goals: %s (%zu objects%s)  |  shown: step %d",
                     run->spec.house.c_str(), goals.empty() ? "none" : goals.c_str(),
                     run->goal_objects.size(), run->goals_inferred ? ", inferred" : "",
                     vm.selected_step());
  const sim::TopdownOverlay overlay = vm.topdown_overlay();
  const ShownImage shown = textures.get("topdown", overlay_hash(overlay, vm.run_generation()), [&] {
    return sim::render_topdown(*run->world.house, overlay);
  });
  if (!shown.texture) return;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float scale =
      std::max(0.05f, std::min(avail.x / float(shown.width), avail.y / float(shown.height)));
  const ImVec2 size{shown.width * scale, shown.height * scale};
  const ImVec2 cursor = ImGui::GetCursorScreenPos();
  ImGui::SetCursorScreenPos({cursor.x + std::max(0.f, (avail.x - size.x) * 0.5f), cursor.y});
  ImGui::Image(shown.texture, size);
}

}  // namespace cogddn::studio
