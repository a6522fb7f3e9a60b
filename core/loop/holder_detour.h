// A detour to a receptacle (the explore step that goes closer to one that commonly holds
// what is wanted), from the plan that starts it until the analytic process judges it: paid
// when something that satisfies the demand comes into view before the plan and the look
// around after it are over, unpaid otherwise. The judgement becomes a holder entry
// (kb/holder_lessons.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/kb/entry.h"
#include "core/reason/builtin/explore_policy.h"

namespace cogddn::core {

// Steps after the plan during which a match still counts: the look around on arrival.
inline constexpr int kHolderLookSteps = ExploreParams{}.scan_rotations;

struct HolderDetour {
  std::string receptacle, wanted;
  Situation situation;  // where the plan was made
  std::vector<Action> plan;
  int step = 0;  // the decision that made the plan
  int judge_by() const { return step + int(plan.size()) + kHolderLookSteps; }
};

// The detour's judgement at `step`: true (paid) when `found` (what came into view) is set,
// false once judge_by() has passed, nullopt while it is still open.
std::optional<bool> judge_detour(const HolderDetour& d, int step,
                                 const std::optional<std::string>& found);

// The holder entry for a judged detour (tags and D, R, S; the caller adds house and episode).
// A paid detour keeps its plan as S; an unpaid one gets a look around instead.
KbEntry holder_entry(const HolderDetour& d, bool paid, const std::string& found,
                     const std::string& demand);

}  // namespace cogddn::core
