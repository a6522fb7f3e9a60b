#include "web/run_log.h"

#include <cstdio>

namespace cogddn::web {

core::Result<std::unique_ptr<RunLog>> RunLog::open(const std::string& root, const std::string& slug,
                                                   std::shared_ptr<const sim::House> house) {
  std::unique_ptr<RunLog> log(new RunLog(root, slug, std::move(house)));
  if (auto st = log->open_dir(); !st) return st.error();
  log->first_prefix_ = log->writer_->frame_prefix();
  return log;
}

std::string RunLog::dir() const {
  std::lock_guard<std::mutex> lock(mu_);
  return dir_;
}

std::string RunLog::error() const {
  std::lock_guard<std::mutex> lock(mu_);
  return error_;
}

void RunLog::fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(mu_);
  if (error_.empty()) {
    error_ = message;
    std::fprintf(stderr, "cogddn serve: run directory: %s\n", message.c_str());
  }
}

core::Status RunLog::open_dir() {
  writer_.reset();
  auto w = sim::RunRecorder::create(core::new_run_dir(root_, slug_), house_);
  if (!w) return w.error();
  writer_ = std::move(w).value();
  if (!header_.empty())
    if (auto st = writer_->start(header_); !st) return st.error();
  std::lock_guard<std::mutex> lock(mu_);
  dir_ = writer_->dir();
  return core::Ok{};
}

void RunLog::discard() {
  if (writer_) writer_->discard();
  writer_.reset();
  std::lock_guard<std::mutex> lock(mu_);
  dir_.clear();
}

void RunLog::set_header(const core::Json& header) {
  header_ = header;
  if (writer_)
    if (auto st = writer_->start(header_); !st) fail(st.error().message());
}

void RunLog::rebase_frame_paths(std::vector<core::KbEntry>& entries) const {
  if (!writer_) return;
  const std::string now = writer_->frame_prefix();
  if (now == first_prefix_) return;
  for (core::KbEntry& e : entries)
    if (e.frame_path.rfind(first_prefix_, 0) == 0)
      e.frame_path = now + e.frame_path.substr(first_prefix_.size());
}

void RunLog::sync(const core::Session& session) {
  const std::shared_ptr<const core::Frame> frame0 = session.frame(0);
  if (frame0 != frame0_) {  // the first call, or a reset began a new episode
    const bool wrote_any = next_ > 0 || finished_;
    frame0_ = frame0;
    next_ = 0;
    finished_ = false;
    if (!writer_ || wrote_any)  // an episode that wrote nothing keeps its folder
      if (auto st = open_dir(); !st) fail(st.error().message());
  }
  if (!writer_ || finished_) return;
  const core::SessionStatus status = session.status();
  const bool over = status.state == core::RunState::Finished;
  // Record n is complete once observation n + 1 exists, or when the episode is over.
  const int complete = over ? status.steps + 1 : status.steps;
  for (const core::StepRecord& r : session.records(next_, complete)) {
    if (auto st = writer_->record(r); !st) fail(st.error().message());
    next_ = r.step + 1;
  }
  if (over && next_ >= complete) {
    finished_ = true;
    const core::Json outcome = {{"outcome",
                                 {{"steps", status.steps},
                                  {"called_done", status.called_done},
                                  {"nsr", status.score.navigation_success},
                                  {"ssr", status.score.selection_success},
                                  {"spl", status.score.spl},
                                  {"path_length_m", status.path_length_m},
                                  {"shortest_length_m", status.shortest_length_m},
                                  {"nearest_goal_m", status.nearest_goal_m},
                                  {"error", status.last_error}}}};
    if (auto st = writer_->finish(session.spec().goal_categories, outcome); !st)
      fail(st.error().message());
  }
}

}  // namespace cogddn::web
