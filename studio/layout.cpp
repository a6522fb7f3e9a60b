#include "studio/layout.h"

#include <algorithm>

namespace cogddn::studio {

namespace {

// lo wins over hi when the space is too small for both.
float clamp_to(float v, float lo, float hi) {
  return std::max(lo, std::min(v, hi));
}

struct Columns {
  float main_h, timeline_h, left_w, right_w, middle_w;
};

Columns columns(float width, float height, const LayoutState& s) {
  Columns c;
  c.timeline_h = clamp_to(s.timeline_h_px, kMinPanelPx, height - 2 * kMinPanelPx - kSplitterPx);
  c.main_h = std::max(0.f, height - c.timeline_h - kSplitterPx);
  const float usable = std::max(0.f, width - 2 * kSplitterPx);
  c.left_w = clamp_to(s.left_frac * width, kMinPanelPx, usable - 2 * kMinPanelPx);
  c.right_w = clamp_to(s.right_frac * width, kMinPanelPx, usable - c.left_w - kMinPanelPx);
  c.middle_w = std::max(0.f, usable - c.left_w - c.right_w);
  return c;
}

// Splits a column of height h at `frac`, keeping both parts at least kMinPanelPx.
float upper_height(float h, float frac) {
  return clamp_to(frac * (h - kSplitterPx), kMinPanelPx, h - kSplitterPx - kMinPanelPx);
}

}  // namespace

Layout compute_layout(float width, float height, const LayoutState& s) {
  const Columns c = columns(width, height, s);
  Layout out;
  auto set = [&](Panel p, float x, float y, float w, float h) {
    out.panels[size_t(p)] = {x, y, w, h};
  };
  auto bar = [&](Splitter k, float x, float y, float w, float h) {
    out.splitters[size_t(k)] = {x, y, w, h};
  };

  const float mid_x = c.left_w + kSplitterPx;
  const float right_x = mid_x + c.middle_w + kSplitterPx;
  const float left_top = upper_height(c.main_h, s.left_split);
  const float mid_top = upper_height(c.main_h, s.middle_split);
  const float right_top = upper_height(c.main_h, s.right_split);

  set(Panel::Setup, 0, 0, c.left_w, left_top);
  set(Panel::Manual, 0, left_top + kSplitterPx, c.left_w, c.main_h - left_top - kSplitterPx);
  set(Panel::Egocentric, mid_x, 0, c.middle_w, mid_top);
  set(Panel::Topdown, mid_x, mid_top + kSplitterPx, c.middle_w, c.main_h - mid_top - kSplitterPx);
  set(Panel::Thought, right_x, 0, c.right_w, right_top);
  set(Panel::Knowledge, right_x, right_top + kSplitterPx, c.right_w,
      c.main_h - right_top - kSplitterPx);
  set(Panel::Timeline, 0, c.main_h + kSplitterPx, width, c.timeline_h);

  bar(Splitter::LeftColumn, c.left_w, 0, kSplitterPx, c.main_h);
  bar(Splitter::RightColumn, right_x - kSplitterPx, 0, kSplitterPx, c.main_h);
  bar(Splitter::LeftSplit, 0, left_top, c.left_w, kSplitterPx);
  bar(Splitter::MiddleSplit, mid_x, mid_top, c.middle_w, kSplitterPx);
  bar(Splitter::RightSplit, right_x, right_top, c.right_w, kSplitterPx);
  bar(Splitter::Timeline, 0, c.main_h, width, kSplitterPx);
  return out;
}

void drag_splitter(LayoutState& s, Splitter which, float dx, float dy, float width, float height) {
  if (width <= 0 || height <= 0) return;
  const Columns c = columns(width, height, s);
  const float usable = width - 2 * kSplitterPx;
  const float column_h = c.main_h - kSplitterPx;
  auto split = [&](float& frac) {
    if (column_h <= 0) return;
    const float top = clamp_to(frac * column_h + dy, kMinPanelPx, column_h - kMinPanelPx);
    frac = top / column_h;
  };
  switch (which) {
    case Splitter::LeftColumn:
      s.left_frac = clamp_to(c.left_w + dx, kMinPanelPx, usable - c.right_w - kMinPanelPx) / width;
      break;
    case Splitter::RightColumn:
      s.right_frac = clamp_to(c.right_w - dx, kMinPanelPx, usable - c.left_w - kMinPanelPx) / width;
      break;
    case Splitter::LeftSplit:
      split(s.left_split);
      break;
    case Splitter::MiddleSplit:
      split(s.middle_split);
      break;
    case Splitter::RightSplit:
      split(s.right_split);
      break;
    case Splitter::Timeline:
      s.timeline_h_px =
          clamp_to(c.timeline_h - dy, kMinPanelPx, height - 2 * kMinPanelPx - kSplitterPx);
      break;
  }
}

const char* panel_title(Panel panel) {
  switch (panel) {
    case Panel::Setup:
      return "Run setup";
    case Panel::Manual:
      return "Manual control";
    case Panel::Egocentric:
      return "Egocentric view";
    case Panel::Topdown:
      return "Top-down map";
    case Panel::Thought:
      return "Chain of thought";
    case Panel::Knowledge:
      return "Knowledge base";
    case Panel::Timeline:
      return "Timeline";
  }
  return "";
}

bool splitter_is_vertical(Splitter which) {
  return which == Splitter::LeftColumn || which == Splitter::RightColumn;
}

}  // namespace cogddn::studio
