// Clock helpers every module shares: elapsed milliseconds on the steady clock (timings in
// records and benchmarks) and wall-clock time since the Unix epoch (timestamps in files).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace cogddn::core {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds elapsed since `start` on the steady clock.
inline double ms_since(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

// Milliseconds since the Unix epoch (wall clock).
inline int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Nanoseconds on the steady clock, for idle timers kept in atomics.
inline int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now().time_since_epoch())
      .count();
}

// A Unix time in milliseconds as UTC text in a strftime format (to the second).
std::string utc_text(int64_t unix_ms, const char* strftime_format = "%Y-%m-%d %H:%M:%S");

}  // namespace cogddn::core
