#include "studio/manual_keys.h"

#include <GLFW/glfw3.h>

namespace cogddn::studio {

std::optional<core::Action> manual_action_for_key(int glfw_key, int glfw_mods, bool typing_text) {
  if (typing_text) return std::nullopt;
  if (glfw_mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER)) return std::nullopt;
  switch (glfw_key) {
    case GLFW_KEY_W:
      return core::Action::MoveAhead;
    case GLFW_KEY_A:
      return core::Action::RotateLeft;
    case GLFW_KEY_D:
      return core::Action::RotateRight;
    case GLFW_KEY_UP:
      return core::Action::LookUp;
    case GLFW_KEY_DOWN:
      return core::Action::LookDown;
    case GLFW_KEY_ENTER:
    case GLFW_KEY_KP_ENTER:
      return core::Action::Done;
    default:
      return std::nullopt;
  }
}

const char* manual_key_name(core::Action action) {
  switch (action) {
    case core::Action::MoveAhead:
      return "W";
    case core::Action::RotateLeft:
      return "A";
    case core::Action::RotateRight:
      return "D";
    case core::Action::LookUp:
      return "Up";
    case core::Action::LookDown:
      return "Down";
    case core::Action::Done:
      return "Enter";
  }
  return "";
}

}  // namespace cogddn::studio
