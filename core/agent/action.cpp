#include "core/agent/action.h"

#include <cctype>

namespace cogddn::core {

std::string_view action_name(Action a) {
  switch (a) {
    case Action::MoveAhead:
      return "MoveAhead";
    case Action::RotateLeft:
      return "RotateLeft";
    case Action::RotateRight:
      return "RotateRight";
    case Action::LookUp:
      return "LookUp";
    case Action::LookDown:
      return "LookDown";
    case Action::Done:
      return "Done";
  }
  return "?";
}

std::optional<Action> parse_action(std::string_view text) {
  // Compare on letters only, lower-cased: "Move_Ahead", "move ahead" and "MoveAhead" agree.
  std::string key;
  for (char c : text)
    if (std::isalpha(static_cast<unsigned char>(c)))
      key += char(std::tolower(static_cast<unsigned char>(c)));
  for (Action a : kAllActions) {
    std::string name;
    for (char c : action_name(a)) name += char(std::tolower(static_cast<unsigned char>(c)));
    if (key == name) return a;
  }
  if (key == "stop") return Action::Done;
  return std::nullopt;
}

std::string action_list() {
  std::string out;
  for (Action a : kAllActions) {
    if (!out.empty()) out += ", ";
    out += action_name(a);
  }
  return out;
}

}  // namespace cogddn::core
