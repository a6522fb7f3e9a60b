// Text from outside the process (a model server's body, a request path, a command-line
// argument) may hold bytes that are not UTF-8, and nlohmann::json throws when it writes
// such a string. These make that text safe to quote and to write.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace cogddn::core {

// At most `max_bytes` of `text`, cut at a character boundary, each byte that does not
// start a valid UTF-8 sequence replaced by U+FFFD.
std::string utf8_excerpt(std::string_view text, size_t max_bytes = std::string_view::npos);

// Compact (indent -1) or indented JSON text; invalid UTF-8 in strings becomes U+FFFD
// instead of an exception.
inline std::string json_text(const nlohmann::json& j, int indent = -1) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace cogddn::core
