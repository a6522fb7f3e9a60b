// The output contract of each role: which actions it may decide, how many, and the JSON
// schema sent as response_format (OpenAI's strict subset: every property required, no
// additional ones, nullable as a type list), so a server with structured output cannot
// produce anything else. The parser checks the same contract for servers that only take
// json_object or plain text.
#pragma once

#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/catalog/category_table.h"
#include "core/common/json_view.h"

namespace cogddn::core {

// What an explore, exploit or reflect reply must hold.
struct ThoughtContract {
  std::string role;             // "explore", "exploit", "reflect"
  std::vector<Action> allowed;  // the action space of this role
  int max_actions = 1;          // longer decisions are cut to this many
  bool selects_object = false;  // exploit: "selected_object" names the target with Done
  int detections = 0;           // how many objects the prompt listed (1-based numbers)
};

// Explore: a sequence of up to 8 moves and turns, never Done (nothing matched yet).
ThoughtContract explore_contract(int detections);
// Exploit: one action (or a sequence of up to 8 in the sequence ablation), Done included.
ThoughtContract exploit_contract(int detections, bool single_action);
// Reflect: a corrected sequence of up to 6 actions, never Done.
ThoughtContract reflect_contract(int detections);

// {"description", "reasoning", "decision": [action names], ("selected_object": int|null)}
Json thought_schema(const ThoughtContract& c);
// {"attributes": [..], "candidates": [category names], "matched": [object numbers], "explanation"}
Json match_schema(const CategoryTable& table);
// {"description", "reasoning"}: the expert annotator's answer
Json annotation_schema();

// The response_format that asks for `schema`: {"type": "json_schema", "json_schema":
// {"name": "cogddn_<role>", "strict": true, "schema": ...}}.
Json json_schema_format(const std::string& role, const Json& schema);

}  // namespace cogddn::core
