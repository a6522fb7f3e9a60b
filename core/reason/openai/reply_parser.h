// Reading a model's reply against its role's contract. Models wrap JSON in Markdown fences,
// think aloud in <think> blocks or add a sentence around it; what is left must be one JSON
// object with the role's fields, decisions from the role's action space and object numbers
// that exist. Every error says what is wrong in words the repair request can quote back.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/agent/action.h"
#include "core/catalog/category_table.h"
#include "core/common/geometry.h"
#include "core/common/result.h"
#include "core/reason/openai/role_contract.h"

namespace cogddn::core {

// The JSON text inside a reply: <think>...</think> removed, the content of the first
// Markdown code fence when there is one, then from the first "{" to its matching "}".
// Returns the trimmed reply when no object is found (the parser then names the problem).
std::string extract_json_text(std::string_view reply);

struct ParsedThought {
  std::string description;
  std::string reasoning;
  std::vector<Action> decision;        // non-empty, within the contract's action space
  std::optional<int> selected_object;  // 0-based index into the listed detections
  std::optional<PixelBox> box;         // a box the model gave itself (ShareGPT's "Box:")
};

// A JSON reply for explore, exploit or reflect. Decisions longer than the contract allows
// are cut to its length; an action outside its space, an empty decision, a missing field or
// an object number that was not listed is an error.
Result<ParsedThought> parse_thought_reply(std::string_view reply, const ThoughtContract& c);
// A reply in the knowledge-base export's layout (Description:/Reasoning:/Decision:/Box:), as
// a model fine-tuned on `cogddn kb export --format sharegpt` answers; same checks.
Result<ParsedThought> parse_sharegpt_thought(std::string_view reply, const ThoughtContract& c);

struct ParsedMatch {
  std::vector<std::string> attributes;
  std::vector<std::string> candidates;  // known categories only, best first, no repeats
  std::vector<size_t> matched;          // 0-based detection indices, best first, no repeats
  std::string explanation;
};

// A demand-matching reply; `detections` is how many objects the prompt listed. Candidate
// names are matched to the category table ignoring case and spaces; unknown ones are dropped.
Result<ParsedMatch> parse_match_reply(std::string_view reply, size_t detections,
                                      const CategoryTable& table);

struct ParsedAnnotation {
  std::string description;
  std::string reasoning;
};
// The expert annotator's {"description", "reasoning"}; both must be non-empty.
Result<ParsedAnnotation> parse_annotation_reply(std::string_view reply);

}  // namespace cogddn::core
