// The one Command type through which the CLI, the HTTP API and the studio drive a run.
#pragma once

#include <optional>
#include <string>

#include "core/agent/action.h"
#include "core/common/geometry.h"

namespace cogddn::core {

enum class CommandKind {
  Reset,       // back to step 0 of the episode
  StepAction,  // a person's action (manual control)
  StepAgent,   // one decision of the agent
  Run,         // agent decisions until Done, the step limit, `max_steps` more, or Pause
  Pause,       // stop a Run after its current step
  Scrub,       // show recorded step n (never calls a reasoner)
};

struct Command {
  CommandKind kind = CommandKind::StepAgent;
  std::optional<Action> action;          // StepAction
  std::optional<PixelBox> selected_box;  // StepAction with Done
  int step = 0;                          // Scrub
  int max_steps = 0;                     // Run: 0 = to the end

  static Command of(CommandKind k) {
    Command c;
    c.kind = k;
    return c;
  }
  static Command reset() { return of(CommandKind::Reset); }
  static Command act(Action a, std::optional<PixelBox> box = std::nullopt) {
    Command c = of(CommandKind::StepAction);
    c.action = a;
    c.selected_box = box;
    return c;
  }
  static Command agent_step() { return of(CommandKind::StepAgent); }
  static Command run(int max_steps = 0) {
    Command c = of(CommandKind::Run);
    c.max_steps = max_steps;
    return c;
  }
  static Command pause() { return of(CommandKind::Pause); }
  static Command scrub(int step) {
    Command c = of(CommandKind::Scrub);
    c.step = step;
    return c;
  }
};

const char* command_kind_name(CommandKind k);

}  // namespace cogddn::core
