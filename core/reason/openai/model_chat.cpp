#include "core/reason/openai/model_chat.h"

namespace cogddn::core {

ModelAnswer ask_model(Endpoint& endpoint, const ModelSettings& model, const PromptSet& prompts,
                      const ModelQuestion& q) {
  ModelAnswer answer;
  std::vector<ChatTurn> turns = q.turns;
  ChatRequestSpec spec;
  spec.model = model.model;
  spec.temperature = model.temperature;
  spec.max_tokens = model.max_tokens;
  spec.role = q.role;
  spec.schema = q.schema;
  spec.format = q.schema.is_null()               ? ReplyFormat::Text
                : endpoint.accepts_json_schema() ? ReplyFormat::JsonSchema
                                                 : ReplyFormat::JsonObject;
  bool schema_fallback_tried = false, lengthened = false, repaired = false;
  std::string prompt_text = turns_text(turns);

  while (true) {
    Exchange e;
    e.role = q.role;
    e.model = model.model;
    e.prompt = prompt_text;
    const ChatResult result = endpoint.complete(build_chat_request(turns, spec));
    if (const auto* f = std::get_if<ChatFailure>(&result)) {
      e.latency_ms = f->latency_ms;
      e.error = f->message;
      e.attempts = f->attempts;
      if (f->rejects_json_schema() && spec.format == ReplyFormat::JsonSchema &&
          !schema_fallback_tried) {
        // Older llama.cpp servers: ask again with json_object and the schema in the prompt.
        endpoint.remember_rejects_json_schema();
        spec.format = ReplyFormat::JsonObject;
        schema_fallback_tried = true;
        e.error += "; asking again with response_format json_object and the schema in the prompt";
        answer.exchanges.push_back(std::move(e));
        prompt_text =
            "[the same request with response_format json_object and the schema in the system "
            "message]";
        continue;
      }
      answer.error = f->message;
      answer.exchanges.push_back(std::move(e));
      return answer;
    }
    const ChatReply& r = std::get<ChatReply>(result);
    e.reply = r.content;
    e.latency_ms = r.latency_ms;
    e.prompt_tokens = r.prompt_tokens;
    e.completion_tokens = r.completion_tokens;
    e.cached = r.cached;
    e.attempts = r.attempts;
    if (r.finish_reason == "length" && !lengthened) {
      e.error = "the reply was cut off at max_tokens " + std::to_string(spec.max_tokens) +
                " (finish_reason \"length\"); asking again with " +
                std::to_string(spec.max_tokens * 2);
      answer.exchanges.push_back(std::move(e));
      spec.max_tokens *= 2;
      lengthened = true;
      prompt_text = "[the same request with max_tokens " + std::to_string(spec.max_tokens) + "]";
      continue;
    }
    const Status ok = q.check(r.content);
    if (ok) {
      answer.ok = true;
      answer.reply = r.content;
      answer.exchanges.push_back(std::move(e));
      return answer;
    }
    const std::string why = endpoint.redact(ok.error().message());
    if (repaired) {
      e.error = "the reply is still unusable after one repair request: " + why;
      answer.error = e.error;
      answer.exchanges.push_back(std::move(e));
      return answer;
    }
    e.error = "unusable reply: " + why + "; sending one repair request";
    answer.exchanges.push_back(std::move(e));
    const std::string format =
        q.schema.is_null()
            ? "the lines \"Description: ...\", \"Reasoning: ...\" and \"Decision: ...\""
            : "the JSON object described in the instructions";
    const std::string repair =
        render_prompt(prompts.get("repair").user, {{"error", why}, {"format", format}});
    turns.push_back({"assistant", r.content, nullptr});
    turns.push_back({"user", repair, nullptr});
    prompt_text = "[the conversation so far, then]\n" + repair;
    repaired = true;
  }
}

}  // namespace cogddn::core
