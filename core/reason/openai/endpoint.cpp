#include "core/reason/openai/endpoint.h"

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <thread>

#include "core/common/clock.h"
#include "core/common/utf8.h"

namespace cogddn::core {

namespace {

// Servers that rejected json_schema, by base URL: remembered for the whole process.
std::mutex g_capability_mu;
std::set<std::string> g_rejects_json_schema;

void set_timeout(httplib::Client& c, void (httplib::Client::*setter)(time_t, time_t), double s) {
  const double whole = std::floor(s);
  (c.*setter)(time_t(whole), time_t((s - whole) * 1e6));
}

const char* transport_what(httplib::Error e) {
  switch (e) {
    case httplib::Error::Connection:
      return "cannot connect";
    case httplib::Error::ConnectionTimeout:
      return "connect timed out";
    case httplib::Error::Read:
      return "no reply within the read timeout";
    case httplib::Error::Write:
      return "sending the request timed out or failed";
    case httplib::Error::SSLConnection:
      return "TLS handshake failed";
    case httplib::Error::SSLServerVerification:
      return "the server's TLS certificate did not verify";
    default:
      return "transport error";
  }
}

std::string attempts_text(int n) {
  return n == 1 ? "after 1 attempt" : "after " + std::to_string(n) + " attempts";
}

}  // namespace

Result<std::shared_ptr<Endpoint>> Endpoint::create(EndpointSpec spec) {
  std::shared_ptr<Endpoint> e(new Endpoint(std::move(spec)));
  const std::string& base = e->spec_.base_url;
  const size_t scheme_end = base.find("://");
  if (scheme_end == std::string::npos || (base.rfind("http", 0) != 0))
    return Error{"base_url",
                 "expected http://host[:port]/path or https://..., got \"" + base + "\""};
  const size_t path_start = base.find('/', scheme_end + 3);
  e->origin_ = path_start == std::string::npos ? base : base.substr(0, path_start);
  std::string prefix = path_start == std::string::npos ? "" : base.substr(path_start);
  while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
  e->path_ = prefix + "/chat/completions";
  e->url_ = e->origin_ + e->path_;
  if (!e->spec_.api_key_env.empty()) {
    const char* key = std::getenv(e->spec_.api_key_env.c_str());
    if (!key || !*key)
      return Error{"api_key_env", "the environment variable " + e->spec_.api_key_env +
                                      " (named by --api-key-env) is not set or empty"};
    e->api_key_ = key;
  }
  e->client_ = std::make_unique<httplib::Client>(e->origin_);
  if (!e->client_->is_valid()) return Error{"base_url", "cannot use \"" + base + "\""};
  const ConnectionSettings& c = e->spec_.connection;
  set_timeout(*e->client_, &httplib::Client::set_connection_timeout, c.connect_timeout_s);
  set_timeout(*e->client_, &httplib::Client::set_read_timeout, c.read_timeout_s);
  set_timeout(*e->client_, &httplib::Client::set_write_timeout, c.write_timeout_s);
  e->client_->set_keep_alive(true);
  e->client_->set_tcp_nodelay(true);
  return e;
}

Endpoint::Endpoint(EndpointSpec spec) : spec_(std::move(spec)) {}

Endpoint::~Endpoint() = default;

bool Endpoint::accepts_json_schema() const {
  std::lock_guard<std::mutex> lock(g_capability_mu);
  return g_rejects_json_schema.count(spec_.base_url) == 0;
}

void Endpoint::remember_rejects_json_schema() {
  std::lock_guard<std::mutex> lock(g_capability_mu);
  g_rejects_json_schema.insert(spec_.base_url);
}

std::string Endpoint::redact(std::string text) const {
  if (api_key_.size() < 4) return text;
  for (size_t at = text.find(api_key_); at != std::string::npos; at = text.find(api_key_, at))
    text.replace(at, api_key_.size(), "[redacted]");
  return text;
}

ChatResult Endpoint::parse_success(const std::string& body) const {
  ChatFailure bad{ChatFailure::Kind::BadReply, {}, "", {}, 0};
  const Json j = Json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) {
    bad.message = "the reply is not JSON: " + utf8_excerpt(redact(body), 200);
    return bad;
  }
  if (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty() ||
      !j["choices"][0].is_object()) {
    bad.message = "the reply has no choices";
    return bad;
  }
  const Json& choice = j["choices"][0];
  const Json message = choice.value("message", Json::object());
  ChatReply r;
  if (message.contains("content") && message["content"].is_string()) {
    r.content = message["content"].get<std::string>();
  } else if (message.contains("content") && message["content"].is_array()) {
    // Some servers answer with content parts; the text parts, in order, are the answer.
    for (const Json& part : message["content"])
      if (part.is_object() && part.value("type", "") == "text") r.content += part.value("text", "");
  } else if (message.contains("refusal") && message["refusal"].is_string()) {
    bad.message = "the model refused: " + redact(message["refusal"].get<std::string>());
    return bad;
  }
  if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
    r.finish_reason = choice["finish_reason"].get<std::string>();
  if (j.contains("usage") && j["usage"].is_object()) {
    const Json& u = j["usage"];
    if (u.contains("prompt_tokens") && u["prompt_tokens"].is_number_integer())
      r.prompt_tokens = u["prompt_tokens"].get<int>();
    if (u.contains("completion_tokens") && u["completion_tokens"].is_number_integer())
      r.completion_tokens = u["completion_tokens"].get<int>();
  }
  r.content = redact(std::move(r.content));
  return r;
}

ChatResult Endpoint::attempt_once(const std::string& body, double& retry_after_hint) {
  retry_after_hint = -1;
  httplib::Headers headers = {{"Accept", "application/json"}};
  if (!api_key_.empty()) headers.emplace("Authorization", "Bearer " + api_key_);
  httplib::Result res = client_->Post(path_.c_str(), headers, body, "application/json");
  if (!res) {
    const httplib::Error err = res.error();
    const bool timeout = err == httplib::Error::Read || err == httplib::Error::Write ||
                         err == httplib::Error::ConnectionTimeout;
    ChatFailure f;
    f.kind = timeout ? ChatFailure::Kind::Timeout : ChatFailure::Kind::Connection;
    f.message = transport_what(err);
    const ConnectionSettings& c = spec_.connection;
    char limit[64] = "";
    if (err == httplib::Error::Read)
      std::snprintf(limit, sizeof limit, " (%.3g s)", c.read_timeout_s);
    if (err == httplib::Error::Write)
      std::snprintf(limit, sizeof limit, " (%.3g s)", c.write_timeout_s);
    if (err == httplib::Error::ConnectionTimeout)
      std::snprintf(limit, sizeof limit, " (%.3g s)", c.connect_timeout_s);
    f.message += limit;
    return f;
  }
  if (res->status == 200) {
    ChatResult parsed = parse_success(res->body);
    if (std::holds_alternative<ChatReply>(parsed) && spec_.cache)
      spec_.cache->store(url_, body, redact(res->body));
    return parsed;
  }
  ChatFailure f;
  f.kind = ChatFailure::Kind::Http;
  f.server = parse_error_body(res->status, redact(res->body));  // before any cut
  f.server.message = redact(f.server.message);
  if (auto wait = retry_after_ms(res->get_header_value("Retry-After"),
                                 res->get_header_value("retry-after-ms"), std::time(nullptr)))
    retry_after_hint = *wait;
  std::string what = "HTTP " + std::to_string(res->status);
  if (!f.server.type.empty()) what += " (" + f.server.type + ")";
  f.message = what + ": " + f.server.message;
  return f;
}

void Endpoint::open_circuit(ChatFailure& f) {
  ++refusals_;
  const double base_s = spec_.connection.circuit_open_s;
  const double open_s = std::min(base_s * std::pow(2.0, refusals_ - 1), base_s * 10);
  open_until_ = SteadyClock::now() + std::chrono::microseconds(int64_t(open_s * 1e6));
  char text[96];
  std::snprintf(text, sizeof text, "; not asking again for %.0f s", open_s);
  f.message += text;
  // Said once per opening: every role's step record carries the short "not asked" reason.
  if (refusals_ == 1) std::fprintf(stderr, "cogddn: model endpoint %s\n", f.message.c_str());
}

Endpoint::Circuit Endpoint::circuit() const {
  std::lock_guard<std::mutex> lock(mu_);
  Circuit c;
  c.refusals = refusals_;
  const auto now = SteadyClock::now();
  c.open = refusals_ > 0 && now < open_until_;
  if (c.open) c.retry_in_s = std::chrono::duration<double>(open_until_ - now).count();
  return c;
}

ChatResult Endpoint::complete(const Json& request) {
  const std::string body = request.dump();
  const auto t0 = SteadyClock::now();
  std::lock_guard<std::mutex> lock(mu_);
  if (spec_.cache)
    if (auto cached = spec_.cache->find(url_, body)) {
      ChatResult parsed = parse_success(*cached);
      if (auto* r = std::get_if<ChatReply>(&parsed)) {
        r->cached = true;
        r->attempts.clear();
        r->latency_ms = ms_since(t0);
        return parsed;
      }
    }
  const ConnectionSettings& c = spec_.connection;
  if (refusals_ > 0 && SteadyClock::now() < open_until_) {
    ChatFailure f;
    f.kind = ChatFailure::Kind::Connection;
    char text[160];
    std::snprintf(text, sizeof text, "not asked: it could not be reached, asking again in %.0f s",
                  std::chrono::duration<double>(open_until_ - SteadyClock::now()).count());
    f.message = redact("POST " + url_ + ": " + text);
    f.latency_ms = ms_since(t0);
    return f;
  }
  std::vector<ModelAttempt> attempts;
  for (int attempt = 1;; ++attempt) {
    double retry_after = -1;
    const auto sent = SteadyClock::now();
    ChatResult result = attempt_once(body, retry_after);
    if (auto* r = std::get_if<ChatReply>(&result)) {
      attempts.push_back({200, "", ms_since(sent)});
      r->attempts = std::move(attempts);
      r->latency_ms = ms_since(t0);
      refusals_ = 0;
      return result;
    }
    ChatFailure& f = std::get<ChatFailure>(result);
    const int status = f.kind == ChatFailure::Kind::Http       ? f.server.status
                       : f.kind == ChatFailure::Kind::BadReply ? 200
                                                               : 0;
    attempts.push_back({status, redact(f.message), ms_since(sent)});
    if (f.kind != ChatFailure::Kind::Connection) refusals_ = 0;
    const bool retryable =
        f.kind == ChatFailure::Kind::Timeout ||
        (f.kind == ChatFailure::Kind::Http && is_retryable_status(f.server.status));
    if (!retryable || attempt > c.max_retries) {
      f.attempts = std::move(attempts);
      f.latency_ms = ms_since(t0);
      f.message = redact("POST " + url_ + ": " + f.message + ", " + attempts_text(attempt));
      if (f.kind == ChatFailure::Kind::Connection) open_circuit(f);
      return result;
    }
    // Exponential backoff; a server's Retry-After replaces it (both capped).
    double wait_ms = c.backoff_initial_ms * std::pow(2.0, attempt - 1);
    if (retry_after >= 0) wait_ms = retry_after;
    wait_ms = std::min(wait_ms, c.backoff_max_ms);
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(wait_ms));
  }
}

}  // namespace cogddn::core
