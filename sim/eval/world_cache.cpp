#include "sim/eval/world_cache.h"

namespace cogddn::sim {

core::Result<World> WorldCache::get(const std::string& house_ref) {
  std::promise<core::Result<World>> promise;
  std::shared_future<core::Result<World>> future;
  bool build = false;
  {
    std::lock_guard lock(mu_);
    auto it = worlds_.find(house_ref);
    if (it == worlds_.end()) {
      future = promise.get_future().share();
      worlds_.emplace(house_ref, future);
      build = true;
    } else {
      future = it->second;
    }
  }
  if (build) promise.set_value(load_world(house_ref, assets_));
  return future.get();
}

void WorldCache::clear() {
  std::lock_guard lock(mu_);
  worlds_.clear();
}

size_t WorldCache::size() const {
  std::lock_guard lock(mu_);
  return worlds_.size();
}

}  // namespace cogddn::sim
