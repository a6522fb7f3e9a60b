#include "web/router.h"

namespace cogddn::web {

namespace {

std::vector<std::string_view> split_path(std::string_view path) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i <= path.size()) {
    const size_t j = path.find('/', i);
    const size_t end = j == std::string_view::npos ? path.size() : j;
    if (end > i) out.push_back(path.substr(i, end - i));
    if (j == std::string_view::npos) break;
    i = j + 1;
  }
  return out;
}

bool is_param(std::string_view segment) {
  return segment.size() > 2 && segment.front() == '{' && segment.back() == '}';
}

}  // namespace

void Router::add(std::string method, std::string pattern, Route route) {
  Entry e;
  for (std::string_view s : split_path(pattern)) e.segments.emplace_back(s);
  e.info = {std::move(method), std::move(pattern)};
  e.route = std::move(route);
  entries_.push_back(std::move(e));
}

bool Router::match(const Entry& e, const std::vector<std::string_view>& path,
                   std::vector<std::string>& params) {
  if (e.segments.size() != path.size()) return false;
  params.clear();
  for (size_t i = 0; i < path.size(); ++i) {
    if (is_param(e.segments[i])) {
      params.emplace_back(path[i]);
    } else if (e.segments[i] != path[i]) {
      return false;
    }
  }
  return true;
}

Answer Router::dispatch(const httplib::Request& req) const {
  const std::vector<std::string_view> path = split_path(req.path);
  const std::string method = req.method == "HEAD" ? "GET" : req.method;
  std::string allowed;
  std::vector<std::string> params;
  for (const Entry& e : entries_) {
    if (!match(e, path, params)) continue;
    if (e.info.method == method) return e.route(Call{req, params});
    if (allowed.find(e.info.method) == std::string::npos)
      allowed += (allowed.empty() ? "" : ", ") + e.info.method;
  }
  if (!allowed.empty()) {
    ApiError e{405, api_error_type(405),
               req.method + " is not allowed on " + req.path + " (allowed: " + allowed + ")",
               core::Json::object()};
    e.details["allow"] = allowed;
    return e;
  }
  return not_found("no route " + req.method + " " + req.path);
}

std::vector<RouteInfo> Router::routes() const {
  std::vector<RouteInfo> out;
  for (const Entry& e : entries_) out.push_back(e.info);
  return out;
}

void write_answer(const Answer& answer, httplib::Response& res) {
  if (answer.ok()) {
    const Reply& r = answer.value();
    res.status = r.status;
    for (const auto& [name, value] : r.headers) res.set_header(name, value);
    if (!r.body.empty() || !r.content_type.empty()) res.set_content(r.body, r.content_type.c_str());
    return;
  }
  const ApiError& e = answer.error();
  res.status = e.status;
  if (e.status == 405 && e.details.contains("allow"))
    res.set_header("Allow", e.details["allow"].get<std::string>());
  res.set_content(core::json_text(error_body(e)), "application/json");
}

}  // namespace cogddn::web
