// The studio's panels: thin Dear ImGui code over the view model, one file each. A panel
// draws into the current ImGui window and changes nothing but the view model.
#pragma once

#include "studio/textures.h"
#include "studio/view_model.h"

namespace cogddn::studio {

void draw_setup_panel(ViewModel& vm);
void draw_manual_panel(ViewModel& vm);
void draw_egocentric_panel(ViewModel& vm, TextureCache& textures);
void draw_topdown_panel(ViewModel& vm, TextureCache& textures);
void draw_thought_panel(ViewModel& vm);
void draw_timeline_panel(ViewModel& vm, double now_ms);
void draw_kb_panel(ViewModel& vm);

// Every panel tiled over a window of width x height, with draggable splitters between.
void draw_studio(ViewModel& vm, TextureCache& textures, float width, float height, double now_ms);

}  // namespace cogddn::studio
