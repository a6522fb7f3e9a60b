#include "web/request_io.h"

#include <algorithm>
#include <charconv>

namespace cogddn::web {

namespace {

std::optional<long> parse_long(std::string_view s) {
  long v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || s.empty()) return std::nullopt;
  return v;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

ApiResult<core::Json> json_object_body(const httplib::Request& req, bool empty_ok) {
  if (trim(req.body).empty()) {
    if (empty_ok) return core::Json::object();
    return bad_request("body: expected a JSON object, got an empty body");
  }
  auto j = core::parse_json_text(req.body, "body");
  if (!j) return bad_request(j.error().message());
  if (!j->is_object())
    return bad_request("body: expected a JSON object, got " + std::string(j->type_name()));
  return std::move(j).value();
}

ApiResult<std::optional<long>> int_param(const httplib::Request& req, const char* name, long lo,
                                         long hi) {
  if (!req.has_param(name)) return std::optional<long>{};
  const std::string text = req.get_param_value(name);
  const auto v = parse_long(text);
  if (!v)
    return unprocessable(std::string("query parameter ") + name + ": \"" + text +
                         "\" is not an integer");
  if (*v < lo || *v > hi)
    return unprocessable(std::string("query parameter ") + name + ": " + text + " is outside [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return std::optional<long>{*v};
}

std::string text_param(const httplib::Request& req, const char* name) {
  return req.has_param(name) ? req.get_param_value(name) : std::string();
}

ApiResult<bool> flag_param(const httplib::Request& req, const char* name, bool fallback) {
  if (!req.has_param(name)) return fallback;
  const std::string v = req.get_param_value(name);
  if (v == "true" || v == "1" || v.empty()) return true;
  if (v == "false" || v == "0") return false;
  return unprocessable(std::string("query parameter ") + name + ": \"" + v +
                       "\" is not true or false");
}

ApiResult<int64_t> id_segment(const std::string& segment, const char* what, int64_t min) {
  const auto v = parse_long(segment);
  if (!v || *v < min) return not_found(std::string("no ") + what + " \"" + segment + "\"");
  return int64_t(*v);
}

ApiResult<IfMatch> if_match_revision(const httplib::Request& req) {
  if (!req.has_header("If-Match"))
    return precondition_required(
        "this change needs an If-Match header with the entry's ETag (its revision), so that a "
        "stale edit cannot overwrite another one");
  // get_header_value returns a copy: keep it alive while the views look into it.
  const std::string header = req.get_header_value("If-Match");
  if (trim(header) == "*") return IfMatch{};
  // HTTP allows a list of ETags ("1", "2"): the condition holds when any of them is current.
  IfMatch out;
  std::string_view rest = header;
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    std::string_view tag = trim(rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    const std::string shown(tag);
    if (tag.substr(0, 2) == "W/") tag.remove_prefix(2);
    if (tag.size() >= 2 && tag.front() == '"' && tag.back() == '"')
      tag = tag.substr(1, tag.size() - 2);
    const auto rev = parse_long(tag);
    if (!rev || *rev < 1)
      return bad_request("If-Match: " + shown + " is not an entry revision such as \"3\"");
    out.revisions.push_back(int64_t(*rev));
  }
  if (out.revisions.empty())
    return bad_request("If-Match: empty; give the entry's ETag, e.g. \"3\"");
  return out;
}

bool IfMatch::allows(int64_t revision) const {
  return revisions.empty() ||
         std::find(revisions.begin(), revisions.end(), revision) != revisions.end();
}

std::string revision_etag(int64_t revision) {
  return "\"" + std::to_string(revision) + "\"";
}

}  // namespace cogddn::web
