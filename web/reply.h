// What a route answers: a Reply (status, body, headers) or an ApiError. Routes never write
// the HTTP response themselves; the router does, so every answer has the same shapes.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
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

// Either a T or an ApiError, like core::Result. Accessing the wrong alternative throws (a
// programmer error, which the server's exception handler still answers as a JSON 500).
template <class T>
class ApiResult {
 public:
  ApiResult(T value) : v_(std::move(value)) {}
  ApiResult(ApiError error) : v_(std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return check(), std::get<0>(v_); }
  const T& value() const& { return check(), std::get<0>(v_); }
  T&& value() && { return check(), std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  T& operator*() & { return value(); }
  const ApiError& error() const {
    if (ok()) throw std::logic_error("ApiResult::error() on a value");
    return std::get<1>(v_);
  }

 private:
  void check() const {
    if (!ok()) throw std::logic_error("ApiResult::value() on an error: " + std::get<1>(v_).message);
  }
  std::variant<T, ApiError> v_;
};

using Answer = ApiResult<Reply>;

}  // namespace cogddn::web
