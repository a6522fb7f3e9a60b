// The builtin analytic process: diagnose why the last decision failed (from the snapshot
// before it and the view after it) and return a corrected decision, D_n, R_n, S_n. It
// deliberates more than the fast policies: it weighs every open gap of the depth profile
// and, with a long-term map, plans over it. Geometric, not learned.
#pragma once

#include "core/reason/builtin/exploit_policy.h"
#include "core/reason/reasoner.h"

namespace cogddn::core {

struct ReflectParams {
  double open_gap_m = 1.0;  // a gap this free is a way around
  int detour_moves = 2;     // MoveAheads through a gap before turning back
  ExploitParams exploit;
};

Thought reflect_plan(const ReflectInput& in, const ReflectParams& params = {});

}  // namespace cogddn::core
