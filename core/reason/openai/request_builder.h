// The chat-completions request body, as OpenAI documents it and vLLM, llama.cpp's server and
// Ollama accept it: model, temperature, max_tokens, stream false, messages (system, then a
// user turn whose content is the egocentric frame as an image_url part with a
// data:image/png;base64 URL followed by a text part) and response_format: json_schema with
// the role's schema, json_object with the schema written into the system message (for
// servers without json_schema), or none (plain text, for a model fine-tuned on the export).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/image.h"
#include "core/common/json_view.h"
#include "core/env/frame.h"

namespace cogddn::core {

struct ChatTurn {
  std::string role;  // "system", "user" or "assistant"
  std::string text;
  std::shared_ptr<const Image> image;  // user turns only; null = text only
};

enum class ReplyFormat { JsonSchema, JsonObject, Text };

struct ChatRequestSpec {
  std::string model;
  double temperature = 0;
  int max_tokens = 768;
  ReplyFormat format = ReplyFormat::JsonSchema;
  std::string role;  // names the schema ("cogddn_<role>")
  Json schema;       // the reply's JSON schema (unused for Text)
};

// The frame's RGB as an image whose longer side is `image_px` (0 = as rendered); area
// averaging when shrinking, so small objects fade rather than alias.
Image prompt_image(const Frame& frame, int image_px);
// Standard base64 (RFC 4648, with padding).
std::string base64_encode(const std::vector<uint8_t>& bytes);
// "data:image/png;base64,<the PNG>"
std::string png_data_url(const Image& image);
// The instruction that carries the schema when the server cannot enforce it.
std::string schema_instruction(const Json& schema);

// The request body for these turns.
Json build_chat_request(const std::vector<ChatTurn>& turns, const ChatRequestSpec& spec);
// The turns as the trace shows them: each role's text, images referenced by size, never inlined.
std::string turns_text(const std::vector<ChatTurn>& turns);

}  // namespace cogddn::core
