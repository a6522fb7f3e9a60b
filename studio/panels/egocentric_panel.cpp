// The egocentric view: the selected step's frame (RGB, depth or instance ids) with the
// detections' boxes, categories and distances, the matched objects highlighted, the box
// chosen with Done, and the object picked for a manual Done; on demand the detections
// against the frame's exact ones (true positives with their IoU, false positives, misses).
#include <imgui.h>

#include <cstdio>

#include "core/perception/detection_metrics.h"
#include "sim/render/frame_images.h"
#include "studio/instance_pick.h"
#include "studio/panels/panels.h"
#include "studio/panels/style.h"
#include "studio/widget_map.h"

namespace cogddn::studio {

namespace {

sim::FrameKind frame_kind(FrameView v) {
  switch (v) {
    case FrameView::Rgb:
      return sim::FrameKind::Rgb;
    case FrameView::Depth:
      return sim::FrameKind::Depth;
    case FrameView::Ids:
      return sim::FrameKind::Ids;
  }
  return sim::FrameKind::Rgb;
}

bool is_matched(const core::StepRecord& r, size_t detection) {
  for (const core::Match& m : r.matched)
    if (m.detection == detection) return true;
  return false;
}

void draw_box(ImDrawList* draw, ImVec2 origin, float scale, const core::PixelBox& b, ImU32 colour,
              float thickness) {
  draw->AddRect({origin.x + b.x0 * scale, origin.y + b.y0 * scale},
                {origin.x + b.x1 * scale, origin.y + b.y1 * scale}, colour, 0, 0, thickness);
}

// Above the box, or just inside it where there is no room above inside the image: a label
// never covers the step line over the image.
void draw_label(ImDrawList* draw, ImVec2 at, float image_top, ImU32 colour, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  const float above = at.y - size.y - 2;
  const ImVec2 top{at.x, above < image_top ? at.y : above};
  draw->AddRectFilled(top, {top.x + size.x + 4, top.y + size.y + 2}, IM_COL32(0, 0, 0, 190));
  draw->AddText({top.x + 2, top.y + 1}, colour, text);
}

// The comparison with the truth for the shown frame, computed once per frame.
const std::vector<core::TruthItem>& truth_of(const core::StepRecord& r) {
  static std::shared_ptr<const core::Frame> shown;  // held, so its address is not reused
  static std::vector<core::TruthItem> items;
  if (shown != r.frame) {
    items = core::step_truth_items(*r.frame, r.labels, r.pose, r.detections);
    shown = r.frame;
  }
  return items;
}

void draw_truth(const std::vector<core::TruthItem>& items, bool labels, ImDrawList* draw,
                ImVec2 origin, float scale) {
  for (const core::TruthItem& t : items) {
    using Kind = core::TruthItem::Kind;
    const ImU32 colour = t.kind == Kind::TruePositive    ? kColourTruePositive
                         : t.kind == Kind::FalsePositive ? kColourFalsePositive
                                                         : kColourMiss;
    draw_box(draw, origin, scale, t.box, colour, t.kind == Kind::Miss ? 1.5f : 2.5f);
    if (!labels) continue;
    draw_label(draw, {origin.x + t.box.x0 * scale, origin.y + t.box.y0 * scale}, origin.y, colour,
               core::truth_label(t).c_str());
  }
}

void draw_overlays(ViewModel& vm, const core::StepRecord& r, ImVec2 origin, ImVec2 size,
                   float scale) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(origin, {origin.x + size.x, origin.y + size.y}, true);
  if (vm.ego.truth) {
    draw_truth(truth_of(r), vm.ego.labels, draw, origin, scale);
  } else if (vm.ego.boxes) {
    for (size_t i = 0; i < r.detections.size(); ++i) {
      const core::Detection& d = r.detections[i];
      const bool matched = is_matched(r, i);
      const ImU32 colour = matched ? kColourMatched : kColourDetection;
      draw_box(draw, origin, scale, d.box, colour, matched ? 3.f : 1.5f);
      if (vm.ego.labels) {
        char text[96];
        std::snprintf(text, sizeof text, "%s%s %.1f m", matched ? "* " : "", d.category.c_str(),
                      d.distance_m);
        draw_label(draw, {origin.x + d.box.x0 * scale, origin.y + d.box.y0 * scale}, origin.y,
                   colour, text);
      }
    }
  }
  if (r.selected_box) draw_box(draw, origin, scale, *r.selected_box, kColourDoneBox, 3.f);
  if (vm.picked_box() && vm.selected_step() == vm.latest_step())
    draw_box(draw, origin, scale, *vm.picked_box(), kColourPicked, 2.5f);
  draw->PopClipRect();
}

}  // namespace

void draw_egocentric_panel(ViewModel& vm, TextureCache& textures) {
  int view = int(vm.ego.view);
  ImGui::RadioButton("RGB", &view, int(FrameView::Rgb));
  ImGui::SameLine();
  ImGui::RadioButton("Depth", &view, int(FrameView::Depth));
  ImGui::SameLine();
  ImGui::RadioButton("Instance ids", &view, int(FrameView::Ids));
  vm.ego.view = FrameView(view);
  ImGui::SameLine(0, 18);
  ImGui::Checkbox("Boxes", &vm.ego.boxes);
  ImGui::SameLine();
  ImGui::Checkbox("Labels", &vm.ego.labels);
  ImGui::SameLine();
  ImGui::Checkbox("Truth", &vm.ego.truth);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "The detections against the frame's exact ones: true positives green with "
        "their IoU, false positives red, misses orange");

  const core::StepRecord* r = vm.selected_record();
  if (!r || !r->frame) {
    ImGui::TextColored(kTextMuted, "%s",
                       vm.loading() ? "Loading the run..." : "No run: start one in Run setup.");
    return;
  }
  std::string matched;
  for (const core::Match& m : r->matched) matched += (matched.empty() ? "" : ", ") + m.category;
  ImGui::TextColored(kTextMuted, "step %d  |  %zu detections  |  matched: %s", r->step,
                     r->detections.size(), matched.empty() ? "none" : matched.c_str());

  const core::Frame& frame = *r->frame;
  const uint64_t version =
      (uint64_t(reinterpret_cast<uintptr_t>(&frame)) << 2) | uint64_t(vm.ego.view);
  const ShownImage shown = textures.get(
      "egocentric", version, [&] { return sim::frame_image(frame, frame_kind(vm.ego.view)); });
  if (!shown.texture) return;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float scale =
      std::max(0.1f, std::min(avail.x / float(shown.width), avail.y / float(shown.height)));
  const ImVec2 size{shown.width * scale, shown.height * scale};
  const ImVec2 cursor = ImGui::GetCursorScreenPos();
  const ImVec2 origin{cursor.x + std::max(0.f, (avail.x - size.x) * 0.5f), cursor.y};
  ImGui::SetCursorScreenPos(origin);
  ImGui::Image(shown.texture, size);
  name_item("ego.image");

  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const int px = int((mouse.x - origin.x) / scale), py = int((mouse.y - origin.y) / scale);
  if (ImGui::IsItemHovered()) {
    const std::string what = describe_pixel(frame, r->labels, px, py);
    if (!what.empty()) ImGui::SetTooltip("%s", what.c_str());
  }
  if (ImGui::IsItemClicked()) vm.pick_box_at(px, py);
  draw_overlays(vm, *r, origin, size, scale);
}

}  // namespace cogddn::studio
