#include "web/run_registry.h"

#include <algorithm>
#include <chrono>
#include <random>

namespace cogddn::web {

namespace {
std::string random_id() {
  static std::mutex mu;
  static std::mt19937_64 gen{std::random_device{}()};
  std::lock_guard<std::mutex> lock(mu);
  static const char* hex = "0123456789abcdef";
  uint64_t v = gen();
  std::string out = "r";
  for (int i = 0; i < 12; ++i, v >>= 4) out += hex[v & 15];
  return out;
}
}  // namespace

RunRegistry::RunRegistry(RegistrySpec spec) : spec_(spec) {
  janitor_ = std::thread([this] { janitor(); });
}

RunRegistry::~RunRegistry() {
  std::map<std::string, std::shared_ptr<LiveRun>> runs;
  {
    std::lock_guard<std::mutex> lock(mu_);
    runs.swap(runs_);
    order_.clear();
  }
  runs.clear();  // hands the runs nobody else holds to the janitor
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  janitor_.join();
  drain();
  std::lock_guard<std::mutex> lock(disposal_->mu);
  disposal_->closed = true;  // a run still held elsewhere is deleted by its last holder
}

std::optional<std::string> RunRegistry::reserve() {
  std::lock_guard<std::mutex> lock(mu_);
  if (runs_.size() + pending_ >= spec_.max_runs) return std::nullopt;
  ++pending_;
  std::string id;
  do id = random_id();
  while (runs_.count(id));
  return id;
}

void RunRegistry::release(const std::string&) {
  std::lock_guard<std::mutex> lock(mu_);
  if (pending_ > 0) --pending_;
}

void RunRegistry::add(std::unique_ptr<LiveRun> run) {
  std::weak_ptr<Disposal> disposal = disposal_;
  const std::string id = run->description().id;
  std::shared_ptr<LiveRun> shared(run.release(), [disposal](LiveRun* p) {
    if (auto d = disposal.lock()) {
      std::lock_guard<std::mutex> lock(d->mu);
      if (!d->closed) {
        d->queue.push_back(p);
        return;
      }
    }
    delete p;
  });
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (pending_ > 0) --pending_;
    runs_[id] = shared;
    order_.push_back(id);
  }
}

std::shared_ptr<LiveRun> RunRegistry::get(const std::string& id) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = runs_.find(id);
  if (it == runs_.end()) return nullptr;
  it->second->touch();
  return it->second;
}

bool RunRegistry::remove(const std::string& id) {
  std::shared_ptr<LiveRun> run;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = runs_.find(id);
    if (it == runs_.end()) return false;
    run = std::move(it->second);
    runs_.erase(it);
    order_.erase(std::find(order_.begin(), order_.end(), id));
  }
  run.reset();
  wake_.notify_all();
  return true;
}

std::vector<std::shared_ptr<LiveRun>> RunRegistry::list() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<std::shared_ptr<LiveRun>> out;
  for (const std::string& id : order_) out.push_back(runs_.at(id));
  return out;
}

size_t RunRegistry::live() const {
  std::lock_guard<std::mutex> lock(mu_);
  return runs_.size();
}

void RunRegistry::sweep() {
  std::vector<std::shared_ptr<LiveRun>> expired;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (auto it = runs_.begin(); it != runs_.end();) {
      if (it->second->idle_s() > spec_.idle_timeout_s && !it->second->session().status().busy) {
        order_.erase(std::find(order_.begin(), order_.end(), it->first));
        expired.push_back(std::move(it->second));
        it = runs_.erase(it);
      } else {
        ++it;
      }
    }
  }
  expired.clear();
}

void RunRegistry::drain() {
  while (true) {
    LiveRun* run = nullptr;
    {
      std::lock_guard<std::mutex> lock(disposal_->mu);
      if (disposal_->queue.empty()) return;
      run = disposal_->queue.front();
      disposal_->queue.pop_front();
    }
    delete run;
  }
}

void RunRegistry::janitor() {
  const auto interval = std::chrono::duration<double>(spec_.sweep_interval_s);
  std::unique_lock<std::mutex> lock(mu_);
  while (!stop_) {
    wake_.wait_for(lock, interval);
    if (stop_) break;
    lock.unlock();
    sweep();
    drain();
    lock.lock();
  }
}

}  // namespace cogddn::web
