// One role's conversation with its model until the reply is usable: the request with the
// role's schema; a server that rejects json_schema is asked once more with json_object and
// the schema in the system message (and remembered for the process); a reply cut off at
// max_tokens (finish_reason "length") is asked for once more with twice the tokens; a reply
// that fails the role's check gets one repair request quoting the error. Every request and
// reply becomes an Exchange (tokens, latency, error), so the trace shows exactly what
// happened; the key never appears in any of them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/reason/openai/endpoint.h"
#include "core/reason/openai/prompts.h"
#include "core/reason/openai/request_builder.h"
#include "core/reason/thought.h"

namespace cogddn::core {

struct ModelQuestion {
  std::string role;             // "match", "explore", "exploit", "reflect", "annotate"
  std::vector<ChatTurn> turns;  // system (optional) and the user turn with the image
  Json schema;                  // the reply's schema; null = plain text (ShareGPT style)
  // Checks (and the caller keeps) a reply; the error is quoted back in the repair request.
  std::function<Status(const std::string& reply)> check;
};

struct ModelAnswer {
  bool ok = false;
  std::string reply;                // the reply that passed the check
  std::vector<Exchange> exchanges;  // every request and reply, in order
  std::string error;                // why no usable reply came (when !ok)
};

// Runs the conversation described above. Never throws for what a server does.
ModelAnswer ask_model(Endpoint& endpoint, const ModelSettings& model, const PromptSet& prompts,
                      const ModelQuestion& question);

}  // namespace cogddn::core
