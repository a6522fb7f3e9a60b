// The builtin annotator of expert steps: the Description and Reasoning that explain an A*
// expert's action from what the agent would have seen (the paper had a VLM write these; the
// builtin annotator writes them from geometry, and `kb build --annotator openai` asks a model).
#pragma once

#include <string>

#include "core/agent/action.h"
#include "core/perception/free_space.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

struct Annotation {
  std::string description;
  std::string reasoning;
};

Annotation annotate_expert_step(const TargetEstimate& target, const FreeSpaceProfile& free_space,
                                Action expert_action);

}  // namespace cogddn::core
