// Assembles runs: a house reference, a demand, an agent configuration and a knowledge-base
// binding become the parts of a core::Session (environment, agent, oracle, where
// reflections go). `cogddn run`, `eval --replay`, the HTTP server and the studio all build
// their runs here (and write their run directories with sim::RunRecorder), so a run means
// the same thing everywhere.
#pragma once

#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/runtime/agent_config.h"
#include "core/session/session.h"
#include "sim/env/kb_binding.h"
#include "sim/env/world.h"

namespace cogddn::sim {

struct RunRequest {
  std::string house = "gen:0";  // "gen:17", a file, "b.jsonl.gz#3"
  std::string demand;
  std::vector<std::string> goals;   // empty: looked up in the demand sets, else inferred
  std::optional<core::Pose> start;  // empty: the house's start, else a sampled pose
  int max_steps = core::kDefaultMaxSteps;
  uint64_t seed = 0;
  core::AgentConfig agent;
  std::string episode_id;
  std::string frame_path_prefix;  // where the run's frames go (for reflection entries)
};

struct PreparedRun {
  core::SessionParts parts;
  World world;
  bool goals_inferred = false;  // no demand set lists this demand: goals are the matcher's guess
};

struct RunFactorySpec {
  std::string asset_db;     // ProcTHOR's asset-database.json, optional
  bool mesh_models = true;  // false: primitives only (faster start-up)
  CameraSpec camera;
  bool single_threaded_gl = false;
  size_t cached_worlds = 8;  // houses kept built for reuse
};

class RunFactory {
 public:
  static core::Result<std::shared_ptr<RunFactory>> create(const RunFactorySpec& spec);

  // Everything a Session needs; errors say what was wrong with the request. The agent reads
  // the binding's knowledge base (none with --kb-use none) and the session hands the
  // episode's reflections to its sink.
  core::Result<PreparedRun> prepare(const RunRequest& request, const KbBinding& kb);
  // The world of a house reference, built once and cached.
  core::Result<World> world(const std::string& house_ref);
  // A world for a house given inline (the HTTP API's {"procthor": {...}}).
  core::Result<World> world_from_json(const core::Json& house, const std::string& source);
  core::Result<PreparedRun> prepare_in(const World& world, const RunRequest& request,
                                       const KbBinding& kb);

  const AssetResolver& assets() const { return assets_; }
  std::shared_ptr<const MeshLibrary> meshes() const { return meshes_; }
  const RunFactorySpec& spec() const { return spec_; }

 private:
  RunFactory() = default;
  RunFactorySpec spec_;
  AssetResolver assets_;
  std::shared_ptr<const MeshLibrary> meshes_;
  std::mutex mu_;
  std::list<std::pair<std::string, World>> worlds_;  // most recent first
};

}  // namespace cogddn::sim
