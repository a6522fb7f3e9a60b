#include "web/api_error.h"

namespace cogddn::web {

const char* api_error_type(int status) {
  switch (status) {
    case 400:
      return "bad_request";
    case 401:
      return "unauthorized";
    case 403:
      return "forbidden";
    case 404:
      return "not_found";
    case 405:
      return "method_not_allowed";
    case 408:
      return "request_timeout";
    case 409:
      return "conflict";
    case 411:
      return "length_required";
    case 412:
      return "precondition_failed";
    case 413:
      return "payload_too_large";
    case 414:
      return "uri_too_long";
    case 415:
      return "unsupported_media_type";
    case 416:
      return "range_not_satisfiable";
    case 422:
      return "invalid";
    case 428:
      return "precondition_required";
    case 429:
      return "too_many_requests";
    case 431:
      return "headers_too_large";
    case 503:
      return "unavailable";
    default:
      return status >= 500 ? "internal" : "bad_request";
  }
}

namespace {
ApiError make(int status, std::string message) {
  return ApiError{status, api_error_type(status), std::move(message), core::Json::object()};
}
}  // namespace

ApiError bad_request(std::string message) {
  return make(400, std::move(message));
}
ApiError unauthorized(std::string message) {
  return make(401, std::move(message));
}
ApiError not_found(std::string message) {
  return make(404, std::move(message));
}
ApiError conflict(std::string message) {
  return make(409, std::move(message));
}
ApiError payload_too_large(std::string message) {
  return make(413, std::move(message));
}
ApiError unprocessable(std::string message) {
  return make(422, std::move(message));
}
ApiError precondition_failed(std::string message) {
  return make(412, std::move(message));
}

ApiError precondition_required(std::string message) {
  return make(428, std::move(message));
}
ApiError unavailable(std::string message) {
  return make(503, std::move(message));
}
ApiError internal_error(std::string message) {
  return make(500, std::move(message));
}

ApiError from_error(const core::Error& error, const std::string& within) {
  return unprocessable(error.within(within).message());
}

ApiError from_kb_error(const core::KbError& error) {
  switch (error.kind) {
    case core::KbErrorKind::NotFound:
      return not_found(error.message());
    case core::KbErrorKind::Conflict: {
      ApiError e = conflict(error.message());
      e.details["current_revision"] = error.current_revision;
      return e;
    }
    case core::KbErrorKind::Invalid:
      return unprocessable(error.message());
    case core::KbErrorKind::Busy: {
      ApiError e = unavailable(error.message());
      e.type = "busy";
      return e;
    }
    case core::KbErrorKind::Io:
      return internal_error(error.message());
  }
  return internal_error(error.message());
}

core::Json error_body(const ApiError& error) {
  core::Json inner = {{"code", error.status},
                      {"type", error.type.empty() ? api_error_type(error.status) : error.type},
                      {"message", error.message}};
  for (auto it = error.details.begin(); it != error.details.end(); ++it)
    inner[it.key()] = it.value();
  return {{"error", inner}};
}

}  // namespace cogddn::web
