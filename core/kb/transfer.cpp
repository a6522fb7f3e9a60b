#include "core/kb/transfer.h"

#include <algorithm>

namespace cogddn::core {

std::string house_tag(const std::string& house) {
  return "house:" + house;
}

bool transfers_to(const KbEntry& entry, const std::string& house, bool across_houses) {
  if (entry.source != KbSource::Reflection || across_houses) return true;
  if (house.empty()) return false;
  const std::string tag = house_tag(house);
  return std::find(entry.tags.begin(), entry.tags.end(), tag) != entry.tags.end();
}

}  // namespace cogddn::core
