// One OpenAI-compatible chat-completions server (vLLM, llama.cpp's server, Ollama, a hosted
// API) as the reasoner talks to it: POST {base_url}/chat/completions with explicit connect,
// read and write timeouts (cpp-httplib's default read timeout is 5 s), retries with
// exponential backoff on 429, 500, 502, 503, 504 and timeouts, honouring Retry-After, and
// the response cache in front. A refused connection is not retried: it opens a circuit, so
// a dead server costs one attempt, not the retry budget of every role at every step. The API key is
// read once from the environment variable the settings name; it goes into the Authorization header
// and nowhere else, and every text that leaves this class (replies, errors) has it redacted.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/reason/openai/model_settings.h"
#include "core/reason/openai/response_cache.h"
#include "core/reason/openai/server_error.h"
#include "core/reason/thought.h"

namespace httplib {
class Client;
}

namespace cogddn::core {

struct EndpointSpec {
  std::string base_url;     // up to and including /v1, no trailing slash
  std::string api_key_env;  // "" = no key (local servers)
  ConnectionSettings connection;
  std::shared_ptr<ResponseCache> cache;  // null = no cache
};

// A successful completion (HTTP 200 with a readable choice).
struct ChatReply {
  std::string content;        // choices[0].message.content, key redacted
  std::string finish_reason;  // "stop", "length", ...; "" when the server sent none
  int prompt_tokens = 0, completion_tokens = 0;  // from "usage"; 0 when absent
  double latency_ms = 0;               // from the first attempt to the reply, waits included
  std::vector<ModelAttempt> attempts;  // the HTTP requests made (none when the cache answered)
  bool cached = false;
};

// Why a completion failed, after the retry budget when the failure was retryable.
struct ChatFailure {
  // Connection: the server refused (or the circuit is open after it did: no attempts).
  enum class Kind { Http, Timeout, Connection, BadReply };
  Kind kind = Kind::Http;
  ServerError server;   // the server's error (Kind::Http), message redacted
  std::string message;  // one line for traces: where, what, how many attempts; key redacted
  std::vector<ModelAttempt> attempts;  // every request made, the last one's error included
  double latency_ms = 0;
  bool rejects_json_schema() const {
    return kind == Kind::Http && core::rejects_json_schema(server);
  }
};

using ChatResult = std::variant<ChatReply, ChatFailure>;

class Endpoint {
 public:
  // Reads the key from the environment; an error names the variable (never its value) when
  // it is unset, and the URL when it cannot be used.
  static Result<std::shared_ptr<Endpoint>> create(EndpointSpec spec);
  ~Endpoint();

  // Sends one chat-completions request (the JSON body) and waits for the reply. Thread-safe:
  // calls on one endpoint are serialised.
  ChatResult complete(const Json& request);

  // {base_url}/chat/completions
  const std::string& url() const { return url_; }
  // False once this server (base URL) rejected response_format json_schema in this process.
  bool accepts_json_schema() const;
  void remember_rejects_json_schema();
  // `text` with every occurrence of the key replaced by "[redacted]".
  std::string redact(std::string text) const;

  // The circuit after refused connections: closed (calls go out), or open until a time.
  struct Circuit {
    bool open = false;
    double retry_in_s = 0;  // until the next attempt is let through (when open)
    int refusals = 0;       // consecutive refused connections
  };
  Circuit circuit() const;

 private:
  explicit Endpoint(EndpointSpec spec);
  ChatResult attempt_once(const std::string& body, double& retry_after_ms_hint);
  ChatResult parse_success(const std::string& body) const;
  // After a refused connection: stop asking for a while (see ConnectionSettings), say so.
  void open_circuit(ChatFailure& f);

  EndpointSpec spec_;
  std::string api_key_;
  std::string url_, origin_, path_;
  mutable std::mutex mu_;
  std::unique_ptr<httplib::Client> client_;
  // guarded by mu_: the circuit (see Circuit)
  int refusals_ = 0;
  std::chrono::steady_clock::time_point open_until_{};
};

}  // namespace cogddn::core
