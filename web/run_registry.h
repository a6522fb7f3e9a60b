// The runs a server holds: a cap on how many live at once, ids, idle expiry, and disposal
// on a thread of its own. Closing a run stops its session's worker, which waits for the
// decision in flight; that wait never happens on a handler thread.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "web/live_run.h"

namespace cogddn::web {

struct RegistrySpec {
  size_t max_runs = 16;          // live runs plus runs being built
  double idle_timeout_s = 1800;  // a run nobody used for this long is closed
  double sweep_interval_s = 1;   // how often idle runs are looked for
};

class RunRegistry {
 public:
  explicit RunRegistry(RegistrySpec spec);
  ~RunRegistry();  // closes every run
  RunRegistry(const RunRegistry&) = delete;
  RunRegistry& operator=(const RunRegistry&) = delete;

  // A fresh id with a slot held for the run being built; nullopt when the registry is full.
  // Every reserved id must end in add() or release().
  std::optional<std::string> reserve();
  void release(const std::string& id);
  // Takes the run whose id was reserved.
  void add(std::unique_ptr<LiveRun> run);

  // The run with that id (marked as in use), or null.
  std::shared_ptr<LiveRun> get(const std::string& id);
  // Closes a run; false when there is none with that id.
  bool remove(const std::string& id);
  // All live runs, oldest first.
  std::vector<std::shared_ptr<LiveRun>> list() const;
  size_t live() const;
  const RegistrySpec& spec() const { return spec_; }

 private:
  struct Disposal {
    std::mutex mu;
    std::deque<LiveRun*> queue;
    bool closed = false;
  };
  void janitor();
  void sweep();
  void drain();

  const RegistrySpec spec_;
  std::shared_ptr<Disposal> disposal_ = std::make_shared<Disposal>();
  mutable std::mutex mu_;  // guards runs_, order_, pending_, stop_
  std::map<std::string, std::shared_ptr<LiveRun>> runs_;
  std::vector<std::string> order_;  // ids by creation
  size_t pending_ = 0;
  bool stop_ = false;
  std::condition_variable wake_;
  std::thread janitor_;
};

}  // namespace cogddn::web
