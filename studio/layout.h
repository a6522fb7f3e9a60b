// The studio's tiling (Dear ImGui 1.86 has no docking): a left column (run setup over
// manual control), a middle column (egocentric view over the top-down map), a right
// column (chain of thought over the knowledge base) and the timeline along the bottom.
// Splitters between tiles move the fractions kept here, so the layout is a pure function
// of the window size and can be checked without a window.
#pragma once

#include <array>
#include <cstddef>

namespace cogddn::studio {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + w && py < y + h; }
};

enum class Panel { Setup, Manual, Egocentric, Topdown, Thought, Knowledge, Timeline };
inline constexpr int kPanelCount = 7;
enum class Splitter { LeftColumn, RightColumn, LeftSplit, MiddleSplit, RightSplit, Timeline };
inline constexpr int kSplitterCount = 6;

inline constexpr float kSplitterPx = 6;  // the gap a splitter occupies, and its grab area
inline constexpr float kMinPanelPx = 80;

struct LayoutState {
  float left_frac = 0.21f;     // width of the left column / window width
  float right_frac = 0.35f;    // width of the right column / window width
  float left_split = 0.66f;    // the run setup's share of the left column's height
  float middle_split = 0.56f;  // the egocentric view's share of the middle column
  float right_split = 0.44f;   // the chain of thought's share of the right column
  float timeline_h_px = 132;
};

struct Layout {
  std::array<Rect, kPanelCount> panels;
  std::array<Rect, kSplitterCount> splitters;
  const Rect& operator[](Panel p) const { return panels[size_t(p)]; }
  const Rect& operator[](Splitter s) const { return splitters[size_t(s)]; }
};

// Tiles the window; panels never overlap and keep kMinPanelPx where the window allows.
Layout compute_layout(float width, float height, const LayoutState& state);
// Moves a splitter by a mouse drag of (dx, dy) pixels, keeping every panel at least
// kMinPanelPx wide and high.
void drag_splitter(LayoutState& state, Splitter which, float dx, float dy, float width,
                   float height);
// The panel's window title.
const char* panel_title(Panel panel);
// Whether a splitter is dragged sideways (true) or up and down.
bool splitter_is_vertical(Splitter which);

}  // namespace cogddn::studio
