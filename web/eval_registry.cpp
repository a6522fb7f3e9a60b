#include "web/eval_registry.h"

#include "core/common/clock.h"

namespace cogddn::web {

int EvalRegistry::running_locked() const {
  int n = pending_;
  for (const auto& [id, e] : evals_)
    if (e->evaluation->progress().state == sim::EvalState::Running) ++n;
  return n;
}

std::optional<std::string> EvalRegistry::reserve() {
  std::lock_guard<std::mutex> lock(mu_);
  if (running_locked() >= max_running_) return std::nullopt;
  ++pending_;
  // Ids count up and carry the start time, so they stay unique across server restarts.
  return "e" + std::to_string(core::unix_ms()) + "-" + std::to_string(next_++);
}

void EvalRegistry::release(const std::string&) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pending_ > 0) --pending_;
}

void EvalRegistry::add(std::shared_ptr<EvalEntry> entry) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pending_ > 0) --pending_;
  order_.push_back(entry->id);
  evals_[entry->id] = std::move(entry);
}

std::shared_ptr<EvalEntry> EvalRegistry::get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = evals_.find(id);
  return it == evals_.end() ? nullptr : it->second;
}

std::vector<std::shared_ptr<EvalEntry>> EvalRegistry::list() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<std::shared_ptr<EvalEntry>> out;
  for (const std::string& id : order_) out.push_back(evals_.at(id));
  return out;
}

}  // namespace cogddn::web
