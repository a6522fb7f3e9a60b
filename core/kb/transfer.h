// Which experiences the fast process may copy where. A reflection entry corrects one
// decision in one house (turn left here, the way ahead was blocked); copied into another
// house it is a guess, and the reflection study measured such copies costing SPL
// (docs/knowledge_base.md). So by default reflection entries decide only in the house that
// wrote them, and expert and user entries everywhere. Calibrated stopping and the
// exploration prior read reflection entries from every house: they pool many entries into
// rates, they do not copy one decision.
#pragma once

#include <string>

#include "core/kb/entry.h"

namespace cogddn::core {

// "house:gen:17": the house an entry was written in.
std::string house_tag(const std::string& house);

// Whether the fast process may copy `entry`'s decision in `house` ("" = unknown: only
// entries that transfer everywhere). `across_houses` lifts the limit on reflection entries.
bool transfers_to(const KbEntry& entry, const std::string& house, bool across_houses);

}  // namespace cogddn::core
