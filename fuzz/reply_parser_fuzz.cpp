// Fuzz target: what a model server sends back. The first byte picks the reader (a thought
// reply by JSON or in the ShareGPT layout, a match reply, an annotation, an error body, a
// Retry-After header), the second how many objects the prompt listed, the third the role;
// the rest is the reply text. Findings are crashes, sanitizer reports, escaping exceptions
// and accepted replies that break the promises of reply_parser.h.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <set>
#include <string>
#include <string_view>

#include "core/reason/openai/reply_parser.h"
#include "core/reason/openai/server_error.h"

namespace {

using namespace cogddn::core;

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "reply_parser_fuzz: %s\n", what.c_str());
  std::abort();
}

ThoughtContract contract_for(uint8_t role, int detections) {
  switch (role % 4) {
    case 0:
      return explore_contract(detections);
    case 1:
      return exploit_contract(detections, true);
    case 2:
      return exploit_contract(detections, false);
    default:
      return reflect_contract(detections);
  }
}

void check_thought(const Result<ParsedThought>& r, const ThoughtContract& c) {
  if (!r) {
    if (r.error().message().empty()) finding("a rejected thought without an error message");
    return;
  }
  if (r->decision.empty()) finding("an accepted thought with an empty decision");
  if (int(r->decision.size()) > c.max_actions)
    finding("a decision longer than the contract allows");
  for (Action a : r->decision)
    if (std::find(c.allowed.begin(), c.allowed.end(), a) == c.allowed.end())
      finding("an action outside the role's action space");
  if (r->selected_object && (*r->selected_object < 0 || *r->selected_object >= c.detections))
    finding("a selected object that was not listed");
}

void check_match(const Result<ParsedMatch>& r, size_t detections, const CategoryTable& table) {
  if (!r) {
    if (r.error().message().empty()) finding("a rejected match without an error message");
    return;
  }
  std::set<std::string> names(r->candidates.begin(), r->candidates.end());
  if (names.size() != r->candidates.size()) finding("repeated candidates");
  for (const std::string& c : r->candidates)
    if (!table.find(c)) finding("an unknown candidate category \"" + c + "\"");
  std::set<size_t> matched(r->matched.begin(), r->matched.end());
  if (matched.size() != r->matched.size()) finding("repeated matched objects");
  for (size_t m : r->matched)
    if (m >= detections) finding("a matched object that was not listed");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 3 || size > (256u << 10)) return 0;
  const uint8_t reader = data[0] % 7;
  const int detections = data[1] % 16;
  const uint8_t role = data[2];
  const std::string_view reply(reinterpret_cast<const char*>(data + 3), size - 3);
  const CategoryTable& table = CategoryTable::builtin();
  switch (reader) {
    case 0: {
      const std::string text = extract_json_text(reply);
      if (text.size() > reply.size()) finding("extract_json_text made the reply longer");
      break;
    }
    case 1: {
      const ThoughtContract c = contract_for(role, detections);
      check_thought(parse_thought_reply(reply, c), c);
      break;
    }
    case 2: {
      const ThoughtContract c = contract_for(role, detections);
      check_thought(parse_sharegpt_thought(reply, c), c);
      break;
    }
    case 3:
      check_match(parse_match_reply(reply, size_t(detections), table), size_t(detections), table);
      break;
    case 4: {
      auto r = parse_annotation_reply(reply);
      if (r && (r->description.empty() || r->reasoning.empty()))
        finding("an annotation with an empty field");
      break;
    }
    case 5: {
      const int status = 400 + role % 200;
      const ServerError e = parse_error_body(status, reply);
      if (e.status != status) finding("parse_error_body changed the status");
      (void)rejects_json_schema(e);
      break;
    }
    default: {
      const size_t half = reply.size() / 2;
      auto ms = retry_after_ms(reply.substr(0, half), reply.substr(half), std::time_t(1735000000));
      if (ms && !(*ms >= 0)) finding("a negative or NaN retry wait");
      break;
    }
  }
  return 0;
}
