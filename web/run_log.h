// Writes a live run into run directories through sim::RunRecorder (run.json, trace.jsonl,
// frames/NNNN.png and topdown.png, as `cogddn run` does) while it goes: each record once its
// action is known, the last one when the episode ends. A reset starts a fresh directory for
// the new episode. sync() runs on the session's worker (its listener), so writing never
// happens on a handler thread.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/kb/entry.h"
#include "core/session/session.h"
#include "sim/env/run_recorder.h"

namespace cogddn::web {

class RunLog {
 public:
  // Creates the first episode's directory under `root` (the server's runs folder) for a run
  // in `house`.
  static core::Result<std::unique_ptr<RunLog>> open(const std::string& root,
                                                    const std::string& slug,
                                                    std::shared_ptr<const sim::House> house);

  // run.json of this and later episodes' directories.
  void set_header(const core::Json& header);
  // Writes whatever the session completed since the last call.
  void sync(const core::Session& session);
  // Where the first episode's frames go ("<dir>/frames/"): the agent's frame_path_prefix.
  const std::string& first_frame_prefix() const { return first_prefix_; }
  // Points entries' frames at the directory of the episode being written: the agent names
  // frames after the first episode's folder, and a reset moved on to another.
  void rebase_frame_paths(std::vector<core::KbEntry>& entries) const;
  // The directory of the current episode.
  std::string dir() const;
  // Removes the first episode's directory: for a run whose creation failed after opening it.
  void discard();
  // The first write error, if any (later ones are dropped: the run goes on in memory).
  std::string error() const;

 private:
  RunLog(std::string root, std::string slug, std::shared_ptr<const sim::House> house)
      : root_(std::move(root)), slug_(std::move(slug)), house_(std::move(house)) {}
  core::Status open_dir();
  void fail(const std::string& message);

  const std::string root_, slug_;
  const std::shared_ptr<const sim::House> house_;
  core::Json header_ = core::Json::object();
  std::string first_prefix_;
  std::unique_ptr<sim::RunRecorder> writer_;
  std::shared_ptr<const core::Frame> frame0_;  // identifies the episode being written
  int next_ = 0;                               // the next record to write
  bool finished_ = false;
  mutable std::mutex mu_;  // guards dir_ and error_ (read from handler threads)
  std::string dir_, error_;
};

}  // namespace cogddn::web
