// Method + path routing over cpp-httplib: patterns like "/v1/runs/{id}/steps/{n}/rgb.png"
// where {name} matches one path segment. Unknown paths answer 404, known paths with
// another method 405 (with Allow), both in the API's error shape. The route table is also
// what the OpenAPI test checks the document against.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <httplib.h>

#include "web/reply.h"

namespace cogddn::web {

// One request as a route sees it.
struct Call {
  const httplib::Request& req;
  std::vector<std::string> params;  // the {name} segments, in pattern order

  const std::string& param(size_t i) const { return params.at(i); }
};

using Route = std::function<Answer(const Call&)>;

struct RouteInfo {
  std::string method;   // GET, POST, PATCH, DELETE
  std::string pattern;  // as registered
};

class Router {
 public:
  void add(std::string method, std::string pattern, Route route);
  // Answers the request (HEAD is answered by the GET route).
  Answer dispatch(const httplib::Request& req) const;
  std::vector<RouteInfo> routes() const;

 private:
  struct Entry {
    RouteInfo info;
    std::vector<std::string> segments;
    Route route;
  };
  static bool match(const Entry& e, const std::vector<std::string_view>& path,
                    std::vector<std::string>& params);
  std::vector<Entry> entries_;
};

// Writes an answer into an httplib response (JSON errors via error_body).
void write_answer(const Answer& answer, httplib::Response& res);

}  // namespace cogddn::web
