// The one error shape of the HTTP API, {"error": {"code", "type", "message"}}, and the
// statuses the routes answer with. Handlers return an ApiError instead of writing a
// response, so that no route can answer an error in another shape.
#pragma once

#include <optional>
#include <string>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/kb/kb_result.h"

namespace cogddn::web {

struct ApiError {
  int status = 500;
  std::string type;     // "not_found", "conflict", ... (api_error_type of the status by default)
  std::string message;  // says what and where ("body.max_steps: must be between 1 and 10000")
  core::Json details =
      core::Json::object();  // merged into the error object (current_revision, ...)
};

// The type name a status gets when a route does not choose one.
const char* api_error_type(int status);

ApiError bad_request(std::string message);            // 400: the body cannot be read
ApiError unauthorized(std::string message);           // 401
ApiError not_found(std::string message);              // 404
ApiError conflict(std::string message);               // 409
ApiError payload_too_large(std::string message);      // 413
ApiError unprocessable(std::string message);          // 422: a field or parameter has a bad value
ApiError precondition_failed(std::string message);    // 412
ApiError precondition_required(std::string message);  // 428
ApiError unavailable(std::string message);            // 503
ApiError internal_error(std::string message);         // 500

// A request error from the runtime (a field with a bad value): 422 with its "where: what".
ApiError from_error(const core::Error& error, const std::string& within = "");
// Knowledge-base errors: NotFound 404, Conflict 409 (with current_revision), Invalid 422,
// Busy 503, Io 500.
ApiError from_kb_error(const core::KbError& error);

// The response body of an error.
core::Json error_body(const ApiError& error);

}  // namespace cogddn::web
