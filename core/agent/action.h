// The CogDDN action space (the paper's Table 2) and the agent's body constants.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace cogddn::core {

enum class Action { MoveAhead, RotateLeft, RotateRight, LookUp, LookDown, Done };

inline constexpr std::array<Action, 6> kAllActions = {Action::MoveAhead,   Action::RotateLeft,
                                                      Action::RotateRight, Action::LookUp,
                                                      Action::LookDown,    Action::Done};

// The name used in traces, prompts and the HTTP API ("MoveAhead").
std::string_view action_name(Action a);
// Parses an action name; accepts the exact names and common spellings
// ("move_ahead", "rotate left"); nullopt for anything else.
std::optional<Action> parse_action(std::string_view text);
// "MoveAhead, RotateLeft, ..." for error messages and prompts.
std::string action_list();

// Body and step sizes (AI2-THOR's defaults, as in DDN and the paper).
struct AgentSpec {
  double move_step_m = 0.25;
  int rotate_step_deg = 30;
  int look_step_deg = 30;
  int min_horizon_deg = -30;  // looking up (horizon is positive downwards, as in AI2-THOR)
  int max_horizon_deg = 60;
  double body_radius_m = 0.2;
  double camera_height_m = 1.576;
  double success_distance_m = 1.5;
};

}  // namespace cogddn::core
