// A registry slot reserved for a run or an evaluation being built: handed back to the
// registry unless the handler disarms it after add(), so every early error return frees it.
#pragma once

#include <string>

namespace cogddn::web {

template <class Registry>
struct ReservedSlot {
  Registry& registry;
  std::string id;
  bool armed = true;
  ~ReservedSlot() {
    if (armed) registry.release(id);
  }
};

}  // namespace cogddn::web
