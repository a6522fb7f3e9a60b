#include "core/reason/builtin/geometry_text.h"

#include <cmath>
#include <cstdio>

namespace cogddn::core {

std::string describe_bearing(double bearing_deg) {
  if (std::abs(bearing_deg) < 5) return "straight ahead";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f deg to the %s", std::abs(bearing_deg),
                bearing_deg > 0 ? "right" : "left");
  return buf;
}

std::string describe_distance(double distance_m) {
  return fixed1(distance_m) + " m";
}

std::string fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace cogddn::core
