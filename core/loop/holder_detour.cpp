#include "core/loop/holder_detour.h"

#include "core/kb/holder_lessons.h"

namespace cogddn::core {

std::optional<bool> judge_detour(const HolderDetour& d, int step,
                                 const std::optional<std::string>& found) {
  if (found) return true;
  if (step > d.judge_by()) return false;
  return std::nullopt;
}

KbEntry holder_entry(const HolderDetour& d, bool paid, const std::string& found,
                     const std::string& demand) {
  KbEntry e;
  e.source = KbSource::Reflection;
  e.demand = demand;
  e.situation = d.situation;
  e.description = "Nothing in view satisfied the demand, so I went closer to a " + d.receptacle +
                  " to look for a " + d.wanted + ".";
  if (paid) {
    e.reasoning = "A " + found + " that satisfies the demand came into view on the way: a " +
                  d.receptacle + " is worth a closer look for a " + d.wanted + ".";
    e.decision = d.plan;
  } else {
    e.reasoning = "Nothing that satisfies the demand came into view within " +
                  std::to_string(d.judge_by() - d.step) + " steps: where a " + d.receptacle +
                  " is the best lead for a " + d.wanted + ", I look around first.";
    e.decision = {Action::RotateRight, Action::RotateRight, Action::RotateRight};
  }
  e.tags = {kHolderTag, paid ? kHolderPaidTag : kHolderUnpaidTag, holder_tag(d.receptacle),
            wanted_tag(d.wanted), "explore"};
  e.step = d.step;
  return e;
}

}  // namespace cogddn::core
