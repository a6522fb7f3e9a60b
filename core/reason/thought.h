// What a reasoner returns for one role: the chain of thought (Description, Reasoning,
// Decision) and the raw text it exchanged, so traces show exactly what was said.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/agent/action.h"
#include "core/common/geometry.h"

namespace cogddn::core {

// One HTTP request behind an exchange: a retried or stalled call makes several.
struct ModelAttempt {
  int status = 0;         // the HTTP status; 0 when no reply came (refused, timed out)
  std::string error;      // why it did not answer; "" for the request that did
  double latency_ms = 0;  // this request alone, without the backoff before it
};

// One request/reply with a model (or, for builtin, the computed text standing in for it).
struct Exchange {
  std::string role;    // "match", "explore", "exploit", "reflect"
  std::string model;   // "builtin", or the endpoint's model name
  std::string prompt;  // the text sent (images are referenced, never inlined)
  std::string reply;   // the text received
  double latency_ms = 0;
  int prompt_tokens = 0, completion_tokens = 0;
  bool fallback = false;  // the model failed and the builtin reasoner answered instead
  bool cached = false;    // the reply came from the response cache: nothing was paid for it
  std::string error;      // what went wrong, when fallback or failure
  std::vector<ModelAttempt> attempts;  // the HTTP requests, in order (none: cache or builtin)
};

// The D, R, S of one decision.
struct Thought {
  std::string description;               // D: what the agent sees that matters
  std::string reasoning;                 // R: why the decision follows
  std::vector<Action> decision;          // S: a sequence when exploring, a single action otherwise
  std::optional<PixelBox> selected_box;  // with Done: the chosen object's 2D box
  std::vector<Exchange> exchanges;
  std::optional<int64_t> kb_entry;  // the knowledge-base entry that decided, if any
  std::vector<int64_t> kb_drawn;    // other entries the decision drew on (named in R)
  std::string approached;           // explore: the receptacle the plan goes closer to ("" none)
  bool failed = false;              // the reasoner could not decide (model down, no fallback)
};

}  // namespace cogddn::core
