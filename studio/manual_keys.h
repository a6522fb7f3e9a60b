// The keys of manual control, read through GLFW (Dear ImGui 1.86 has no ImGuiKey_W):
// W MoveAhead, A RotateLeft, D RotateRight, Up LookUp, Down LookDown, Enter Done.
#pragma once

#include <optional>

#include "core/agent/action.h"

namespace cogddn::studio {

// The action a key press asks for. Keys typed into a text field belong to the field, and
// keys held with Ctrl, Alt or Super are shortcuts, never actions.
std::optional<core::Action> manual_action_for_key(int glfw_key, int glfw_mods, bool typing_text);
// The key's name for the action's button ("W", "Up", "Enter").
const char* manual_key_name(core::Action action);

}  // namespace cogddn::studio
