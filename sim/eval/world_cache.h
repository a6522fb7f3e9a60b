// The worlds (house, occupancy, oracle) an evaluation needs, each built once however many
// episodes or workers ask for it, and built by the first thread that asks (others wait for
// that build instead of repeating it). Renderers are not here: they belong to one worker's
// GL context each.
#pragma once

#include <future>
#include <map>
#include <mutex>
#include <string>

#include "sim/env/world.h"

namespace cogddn::sim {

class WorldCache {
 public:
  explicit WorldCache(AssetResolver assets) : assets_(std::move(assets)) {}

  // The world of a house reference; errors name the house. Thread-safe.
  core::Result<World> get(const std::string& house_ref);
  // Forgets every world (between reflection rounds, whose houses differ).
  void clear();
  size_t size() const;

 private:
  AssetResolver assets_;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_future<core::Result<World>>> worlds_;
};

}  // namespace cogddn::sim
