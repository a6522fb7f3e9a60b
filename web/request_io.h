// Reading what clients send: JSON bodies (syntax errors say where), query parameters and
// the If-Match precondition. Errors come back in the API's shape with the status to use.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <httplib.h>

#include "core/common/json_view.h"
#include "web/reply.h"

namespace cogddn::web {

// The body as a JSON object. 400 when it is not JSON (the message names the byte) or not
// an object; an empty body is {} when `empty_ok`, else 400.
ApiResult<core::Json> json_object_body(const httplib::Request& req, bool empty_ok = false);

// An integer query parameter in [lo, hi]; nullopt when absent, 422 when malformed.
ApiResult<std::optional<long>> int_param(const httplib::Request& req, const char* name, long lo,
                                         long hi);
// A string query parameter; "" when absent.
std::string text_param(const httplib::Request& req, const char* name);
// A flag query parameter: "true"/"1"/"false"/"0"; `fallback` when absent, 422 otherwise.
ApiResult<bool> flag_param(const httplib::Request& req, const char* name, bool fallback);

// An id path segment as an integer >= `min`; 404 (naming `what`) when it is not one.
ApiResult<int64_t> id_segment(const std::string& segment, const char* what, int64_t min = 1);

// The revisions an If-Match header names: one ("3", "\"3\"", W/"3") or a list ("1", "2");
// none for "*" (any revision).
struct IfMatch {
  std::vector<int64_t> revisions;  // empty: any
  // Whether an entry at `revision` meets the condition.
  bool allows(int64_t revision) const;
};
// 428 when the header is missing, 400 when a part of it is not a revision.
ApiResult<IfMatch> if_match_revision(const httplib::Request& req);

// The ETag of a revision: "\"3\"".
std::string revision_etag(int64_t revision);

}  // namespace cogddn::web
