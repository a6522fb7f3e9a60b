// Runs a list of episodes on K worker threads. Each worker owns one headless GL context
// (llvmpipe single-threaded, so K workers use K cores) and takes whole houses: it builds a
// renderer for a house once (uploading the scene) and runs every episode of that house on
// it, instead of building a renderer per episode. Every episode's agent reads the same
// frozen knowledge-base snapshot; what it writes is handed back with its result, for the
// caller to merge in episode order. So results depend on neither K nor scheduling.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/eval/eval_episode.h"
#include "core/kb/snapshot.h"
#include "core/loop/episode_runner.h"
#include "core/runtime/agent_config.h"
#include "sim/eval/world_cache.h"
#include "sim/render/camera.h"
#include "sim/render/mesh_library.h"

namespace cogddn::sim {

struct PoolSpec {
  int jobs = 1;
  core::AgentConfig agent;  // train_instructions already resolved
  core::KbSnapshot kb;
  std::shared_ptr<const MeshLibrary> meshes;
  CameraSpec camera;
};

// What the pool measured.
struct PoolStats {
  std::string gl_renderer;       // the GL_RENDERER string of the workers' contexts
  long renderers_built = 0;      // one per (worker, house)
  double renderer_build_ms = 0;  // summed over workers
  double episode_ms = 0;         // summed wall time inside run_episode
  long episodes_run = 0;
};

// Called on a worker thread for every finished episode, with the entries it wrote.
using EpisodeSink =
    std::function<void(core::EpisodeResult result, std::vector<core::KbEntry> writes)>;

// The result line of episode `e` from its outcome (metrics, failure reason, usage, modality).
core::EpisodeResult episode_result(const core::EvalEpisode& e, const core::EpisodeOutcome& out);

// Runs `episodes` (any order; grouped by house internally). Stops taking new episodes once
// `cancel` is set; the episodes in flight finish and are reported. Errors: a GL context or
// renderer that cannot be made, an agent that cannot be built (e.g. bad training data).
core::Result<PoolStats> run_episode_pool(const std::vector<core::EvalEpisode>& episodes,
                                         const PoolSpec& spec, WorldCache& worlds,
                                         const EpisodeSink& sink, const std::atomic<bool>& cancel);

}  // namespace cogddn::sim
