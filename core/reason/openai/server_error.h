// What an OpenAI-compatible server says when a request fails, read into one shape whatever
// the server: {"error": {"message", "type", "code"}} (OpenAI, llama.cpp's server, Ollama,
// newer vLLM), vLLM's flat {"object": "error", "message", "type", "code"}, Ollama's native
// {"error": "text"}, FastAPI's {"detail": ...} and plain text. Also when to retry, and how
// long the server asks us to wait.
#pragma once

#include <ctime>
#include <optional>
#include <string>
#include <string_view>

namespace cogddn::core {

struct ServerError {
  int status = 0;       // the HTTP status
  std::string message;  // the server's explanation (the caller redacts secrets)
  std::string type;     // "invalid_request_error", "BadRequestError", ... or ""
  std::string code;     // "rate_limit_exceeded", "400", ... or ""
};

// Reads an error body of any of the shapes above; a body that is none of them becomes the
// message (cut to a readable length), an empty one the status line's meaning.
ServerError parse_error_body(int status, std::string_view body);

// Statuses worth another attempt: 429 (rate limit), 500, 502, 503 (a model still loading),
// 504 (a gateway's timeout).
bool is_retryable_status(int status);

// A server that does not know response_format json_schema (older llama.cpp: 400 "response_format
// type must be one of \"text\" or \"json_object\"").
bool rejects_json_schema(const ServerError& e);

// How long the server asks to wait, in ms: "retry-after-ms" (milliseconds, OpenAI) when given,
// else "Retry-After" as delay-seconds or an HTTP-date relative to `now`. nullopt when
// absent or unreadable; never negative.
std::optional<double> retry_after_ms(std::string_view retry_after, std::string_view retry_after_ms,
                                     std::time_t now);

}  // namespace cogddn::core
