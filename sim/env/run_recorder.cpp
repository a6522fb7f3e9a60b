#include "sim/env/run_recorder.h"

#include <filesystem>

#include "sim/render/topdown.h"

namespace cogddn::sim {

core::Json episode_json(const core::EpisodeSpec& spec, bool goals_inferred) {
  return {{"house", spec.house},
          {"demand", spec.demand},
          {"goal_categories", spec.goal_categories},
          {"goals_inferred", goals_inferred},
          {"start", core::pose_to_json(spec.start)},
          {"max_steps", spec.max_steps},
          {"episode_id", spec.id}};
}

core::Json run_header(const core::EpisodeSpec& spec, bool goals_inferred,
                      const core::AgentConfig& config) {
  return {{"episode", episode_json(spec, goals_inferred)},
          {"config", core::agent_config_to_json(config)}};
}

core::Result<std::unique_ptr<RunRecorder>> RunRecorder::create(const std::string& dir,
                                                               std::shared_ptr<const House> house) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(dir, ec);
  auto writer = core::RunWriter::create(dir);
  if (!writer) return writer.error();
  return std::unique_ptr<RunRecorder>(
      new RunRecorder(std::move(writer).value(), std::move(house), !existed));
}

std::string RunRecorder::frame_prefix_of(const std::string& dir) {
  return std::filesystem::absolute(std::filesystem::path(dir) / "frames").string() + "/";
}

void RunRecorder::discard() {
  const std::filesystem::path dir = writer_->dir();
  writer_.reset();  // closes trace.jsonl
  std::error_code ec;
  if (made_dir_) {
    std::filesystem::remove_all(dir, ec);
    return;
  }
  for (const char* name : {"frames", "trace.jsonl", "run.json", "topdown.png"})
    std::filesystem::remove_all(dir / name, ec);
}

core::Status RunRecorder::start(const core::Json& header) {
  return writer_->write_header(header);
}

core::Status RunRecorder::record(const core::StepRecord& r) {
  trajectory_.push_back(r.pose);
  if (r.frame)
    if (auto st = writer_->write_frame(r.step, *r.frame); !st) return st;
  return writer_->write_step(r);
}

core::Status RunRecorder::finish(const std::vector<std::string>& goal_categories,
                                 const core::Json& outcome) {
  if (house_)
    if (auto st = core::write_png(trajectory_topdown(*house_, trajectory_, goal_categories),
                                  writer_->dir() + "/topdown.png");
        !st)
      return st;
  return writer_->finish(outcome);
}

}  // namespace cogddn::sim
