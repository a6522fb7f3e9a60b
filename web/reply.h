// What a route answers: a Reply (status, body, headers) or an ApiError. Routes never write
// the HTTP response themselves; the router does, so every answer has the same shapes.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/utf8.h"
#include "web/api_error.h"

namespace cogddn::web {

struct Reply {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;

  // A JSON document (pretty-printed bodies cost more than they help clients). Strings that
  // echo the request, such as a path in an error, may not be UTF-8 (core::json_text).
  static Reply json(const core::Json& j, int status = 200) {
    return Reply{status, core::json_text(j), "application/json", {}};
  }
  static Reply bytes(std::string body, std::string content_type, int status = 200) {
    return Reply{status, std::move(body), std::move(content_type), {}};
  }
  static Reply png(const std::vector<uint8_t>& png) {
    Reply r{200, std::string(png.begin(), png.end()), "image/png", {}};
    r.headers.emplace_back("Cache-Control", "no-store");
    return r;
  }
  static Reply no_content() { return Reply{204, "", "", {}}; }
  Reply& with_header(std::string name, std::string value) {
    headers.emplace_back(std::move(name), std::move(value));
    return *this;
  }
};

inline std::string error_message(const ApiError& e) {
  return e.message;
}

// A T or an ApiError. Accessing the wrong alternative throws (a programmer error, which the
// server's exception handler still answers as a JSON 500).
template <class T>
using ApiResult = core::Expected<T, ApiError>;

using Answer = ApiResult<Reply>;

}  // namespace cogddn::web
