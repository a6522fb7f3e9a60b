#include "core/common/clock.h"

#include <ctime>

namespace cogddn::core {

std::string utc_text(int64_t unix_ms, const char* strftime_format) {
  const std::time_t seconds = std::time_t(unix_ms / 1000);
  std::tm tm{};
  gmtime_r(&seconds, &tm);
  char text[64];
  std::strftime(text, sizeof text, strftime_format, &tm);
  return text;
}

}  // namespace cogddn::core
