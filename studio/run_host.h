// Owns the studio's run. Building one takes seconds (the house, its occupancy, the matcher,
// the knowledge-base snapshot) and closing one destroys its renderer, so both happen on a
// helper thread: the window keeps drawing, and the run's headless GL context (OSMesa) is
// never made current on the thread that owns the window's context.
#pragma once

#include <cstdint>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/kb/retrieval.h"
#include "core/kb/store.h"
#include "core/session/session.h"
#include "sim/env/run_factory.h"
#include "studio/run_setup.h"

namespace cogddn::studio {

// One run as the studio shows it.
struct LoadedRun {
  RunSetup setup;
  std::unique_ptr<core::Session> session;
  sim::World world;
  core::EpisodeSpec spec;
  bool goals_inferred = false;  // no demand set lists the demand: goals are the matcher's guess
  std::vector<size_t> goal_objects;  // indices into world.house->objects
  size_t kb_entries = 0;             // entries of the live store when the run was built
  double load_ms = 0;
};

// Changes a run's parts before its Session is built (tests wrap the agent to count decisions).
using PartsHook = std::function<void(core::SessionParts&)>;

// What finished episodes stored in the knowledge base (reflections), written from the
// session's worker thread and read by the UI.
class ExperienceLog {
 public:
  void stored(size_t n);
  void failed(const std::string& message);
  size_t total_stored() const;
  std::string last_error() const;

 private:
  mutable std::mutex mu_;
  size_t stored_ = 0;
  std::string last_error_;
};

struct RunHostSpec {
  std::shared_ptr<sim::RunFactory> factory;
  // Read live by the run's decisions and fed its reflections; may be null.
  std::shared_ptr<core::KbStore> kb;
  PartsHook parts_hook;
};

class RunHost {
 public:
  explicit RunHost(RunHostSpec spec);
  // Waits for a load in progress, then closes the run on a helper thread.
  ~RunHost();
  RunHost(const RunHost&) = delete;
  RunHost& operator=(const RunHost&) = delete;

  // Starts building a run for `setup`, closing the current one first (off this thread).
  // False, and nothing changes, while another load is in progress.
  bool load(const RunSetup& setup);
  // Call once per frame; true when a load finished during this call.
  bool poll();
  bool loading() const { return loading_.valid(); }
  LoadedRun* run() { return run_.get(); }
  const LoadedRun* run() const { return run_.get(); }
  // Why the last load failed ("" after a successful one).
  const std::string& error() const { return error_; }
  const ExperienceLog& experiences() const { return *experiences_; }
  const std::shared_ptr<core::KbStore>& kb() const { return spec_.kb; }

 private:
  RunHostSpec spec_;
  std::shared_ptr<core::KbRetriever> retriever_;  // over spec_.kb, shared by every run
  std::shared_ptr<ExperienceLog> experiences_ = std::make_shared<ExperienceLog>();
  std::unique_ptr<LoadedRun> run_;
  std::future<core::Result<std::unique_ptr<LoadedRun>>> loading_;
  std::string error_;
};

}  // namespace cogddn::studio
