// The screen rectangles of the controls a UI test drives, by name, written with
// `cogddn-studio --widget-map FILE`: a test moves the real pointer onto them (xdotool under
// Xvfb) without hard-coding the layout. Dear ImGui's test engine would do this from
// inside; it is not packaged in Debian.
#pragma once

#include <string>

#include "core/common/result.h"

namespace cogddn::studio {

// Starts a frame's map; with `enabled` false, name_item does nothing.
void begin_widget_map(bool enabled);
// Names the item ImGui submitted last ("timeline.step", "kb.tags", ...); an item scrolled
// out of view is left out, a partly visible one keeps its visible part.
void name_item(const char* name);
// Writes {"name": [x, y, w, h], ..., "active": "kb.tags"} (window pixels; "active" names the
// control in use, such as the text field that has the keyboard, or is "") when it differs
// from the last file written; readers never see a half-written file.
core::Status write_widget_map(const std::string& path);

}  // namespace cogddn::studio
