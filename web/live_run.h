// One run the server holds: its Session (built by sim::RunFactory), the world it runs in
// (for the top-down map), what the client asked for, and the run directory it writes.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "core/eval/episode.h"
#include "core/runtime/agent_config.h"
#include "core/session/session.h"
#include "sim/env/run_factory.h"
#include "web/run_log.h"

namespace cogddn::web {

// What a run was made from; fixed for its lifetime.
struct RunDescription {
  std::string id;
  std::string name;   // the client's name for it, else its demand
  std::string house;  // the reference ("gen:17"), or "inline" for a posted house
  core::EpisodeSpec episode;
  bool goals_inferred = false;
  core::AgentConfig config;
  int64_t created_ms = 0;  // Unix epoch
};

class LiveRun {
 public:
  // Starts the session; `log` may be null (runs kept in memory only).
  LiveRun(RunDescription description, sim::PreparedRun prepared, std::unique_ptr<RunLog> log);
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  core::Session& session() { return *session_; }
  const core::Session& session() const { return *session_; }
  const RunDescription& description() const { return description_; }
  const sim::World& world() const { return world_; }
  // The current episode's run directory, "" when the server writes none.
  std::string run_dir() const { return log_ ? log_->dir() : ""; }
  std::string run_dir_error() const { return log_ ? log_->error() : ""; }

  // How many times the episode restarted (resets). Counted on the worker after a reset is
  // applied, so a reader may see it late but never early.
  int episode_index() const { return episode_index_.load(std::memory_order_acquire); }

  // Marks the run as in use now (a request or a step of its own).
  void touch();
  // Seconds since it was last in use.
  double idle_s() const;

 private:
  RunDescription description_;
  sim::World world_;
  std::unique_ptr<RunLog> log_;
  std::atomic<int64_t> last_active_ns_{0};
  std::atomic<int> episode_index_{0};
  std::shared_ptr<const core::Frame> frame0_;  // the current episode's first frame (worker only)
  // Declared last so it is destroyed first: its worker calls into the log until it stops.
  std::unique_ptr<core::Session> session_;
};

}  // namespace cogddn::web
