#include "core/reason/openai/server_error.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/common/utf8.h"

namespace cogddn::core {

namespace {

using Json = nlohmann::json;

std::string text_of(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

std::string status_meaning(int status) {
  switch (status) {
    case 400:
      return "bad request";
    case 401:
      return "unauthorised (check the API key variable)";
    case 403:
      return "forbidden";
    case 404:
      return "not found (check the base URL and the model name)";
    case 408:
      return "request timeout";
    case 413:
      return "request too large";
    case 422:
      return "unprocessable request";
    case 429:
      return "rate limited";
    case 500:
      return "internal server error";
    case 502:
      return "bad gateway";
    case 503:
      return "service unavailable";
    case 504:
      return "gateway timeout";
    default:
      return "HTTP status " + std::to_string(status);
  }
}

void read_fields(const Json& o, ServerError& e) {
  if (o.contains("message")) e.message = text_of(o["message"]);
  if (o.contains("type")) e.type = text_of(o["type"]);
  if (o.contains("code")) e.code = text_of(o["code"]);
}

bool contains(std::string_view hay, std::string_view needle) {
  return hay.find(needle) != std::string_view::npos;
}

}  // namespace

ServerError parse_error_body(int status, std::string_view body) {
  ServerError e;
  e.status = status;
  const Json j = Json::parse(body.begin(), body.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_object()) {
    if (j.contains("error") && j["error"].is_object()) {
      read_fields(j["error"], e);
    } else if (j.contains("error") && j["error"].is_string()) {
      e.message = j["error"].get<std::string>();
    } else if (j.value("object", "") == "error" || j.contains("message")) {
      read_fields(j, e);
    } else if (j.contains("detail")) {
      e.message = text_of(j["detail"]);
    }
  }
  if (e.message.empty() && !j.is_object()) {
    std::string text = utf8_excerpt(body, 300);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    e.message = text;
  }
  if (e.message.empty()) e.message = status_meaning(status);
  return e;
}

bool is_retryable_status(int status) {
  return status == 429 || status == 500 || status == 502 || status == 503 || status == 504;
}

bool rejects_json_schema(const ServerError& e) {
  return e.status == 400 && contains(e.message, "response_format") &&
         (contains(e.message, "json_object") || contains(e.message, "json_schema"));
}

std::optional<double> retry_after_ms(std::string_view retry_after, std::string_view retry_after_ms,
                                     std::time_t now) {
  auto number = [](std::string_view s) -> std::optional<double> {
    std::string text(s);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end == text.c_str() || !std::isfinite(v)) return std::nullopt;
    while (*end == ' ') ++end;
    if (*end != '\0') return std::nullopt;
    return std::max(0.0, v);
  };
  if (!retry_after_ms.empty())
    if (auto ms = number(retry_after_ms)) return *ms;
  if (retry_after.empty()) return std::nullopt;
  if (auto s = number(retry_after)) return *s * 1000.0;
  std::tm tm{};
  const std::string text(retry_after);
  const char* end = strptime(text.c_str(), "%a, %d %b %Y %H:%M:%S GMT", &tm);
  if (!end) return std::nullopt;
  const std::time_t at = timegm(&tm);
  return std::max(0.0, std::difftime(at, now) * 1000.0);
}

}  // namespace cogddn::core
