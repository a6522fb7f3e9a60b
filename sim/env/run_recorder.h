// The run directory of one episode, written the same way by `cogddn run`, `eval --replay`
// and the HTTP server (core/session/run_writer.h gives the layout): run.json with the
// episode and the configuration, each record with its frame as it completes, and at the end
// topdown.png (the trajectory over the house, the goal objects highlighted) and the outcome.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/eval/episode.h"
#include "core/runtime/agent_config.h"
#include "core/session/run_writer.h"
#include "sim/house/house.h"

namespace cogddn::sim {

// run.json's "episode": what was run, as every run directory and the HTTP API state it.
core::Json episode_json(const core::EpisodeSpec& spec, bool goals_inferred);
// run.json's header: {"episode": ..., "config": ...}; callers add their own fields.
core::Json run_header(const core::EpisodeSpec& spec, bool goals_inferred,
                      const core::AgentConfig& config);

class RunRecorder {
 public:
  // Creates `dir` (an error when it exists and is not empty) for an episode in `house`.
  static core::Result<std::unique_ptr<RunRecorder>> create(const std::string& dir,
                                                           std::shared_ptr<const House> house);

  const std::string& dir() const { return writer_->dir(); }
  // Absolute "<dir>/frames/": the agent's frame_path_prefix, so reflections name real files.
  std::string frame_prefix() const { return frame_prefix_of(dir()); }
  // The same for a directory not created yet (a run is assembled before its folder exists).
  static std::string frame_prefix_of(const std::string& dir);
  // Removes what create() made (the folder itself when it did not exist before): for a run
  // that failed before its first step.
  void discard();
  // Writes run.json before the first step.
  core::Status start(const core::Json& header);
  // Appends a completed record to trace.jsonl and its frame to frames/.
  core::Status record(const core::StepRecord& record);
  // Draws topdown.png from the recorded poses and adds `outcome` to run.json.
  core::Status finish(const std::vector<std::string>& goal_categories, const core::Json& outcome);

 private:
  RunRecorder(std::unique_ptr<core::RunWriter> writer, std::shared_ptr<const House> house,
              bool made_dir)
      : writer_(std::move(writer)), house_(std::move(house)), made_dir_(made_dir) {}
  std::unique_ptr<core::RunWriter> writer_;
  std::shared_ptr<const House> house_;
  bool made_dir_ = false;
  std::vector<core::Pose> trajectory_;
};

}  // namespace cogddn::sim
