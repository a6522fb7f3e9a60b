#include "web/live_run.h"

#include "core/common/clock.h"

namespace cogddn::web {

LiveRun::LiveRun(RunDescription description, sim::PreparedRun prepared, std::unique_ptr<RunLog> log)
    : description_(std::move(description)), world_(prepared.world), log_(std::move(log)) {
  touch();
  session_ = std::make_unique<core::Session>(std::move(prepared.parts));
  // No command has been submitted yet, so this first sync cannot race the worker's.
  if (log_) log_->sync(*session_);
  frame0_ = session_->frame(0);
  session_->set_listener([this](const core::SessionEvent&) {
    touch();
    // Holding the first frame keeps its address from being reused by the next episode's.
    if (auto f = session_->frame(0); f != frame0_) {
      frame0_ = f;
      episode_index_.fetch_add(1, std::memory_order_release);
    }
    if (log_) log_->sync(*session_);
  });
}

void LiveRun::touch() {
  last_active_ns_.store(core::steady_ns(), std::memory_order_relaxed);
}

double LiveRun::idle_s() const {
  return double(core::steady_ns() - last_active_ns_.load(std::memory_order_relaxed)) * 1e-9;
}

}  // namespace cogddn::web
