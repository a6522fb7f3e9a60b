// The evaluations a server started: sim::Evaluation objects by id, with a cap on how many
// run at once. Finished ones stay so their results can still be read.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "sim/eval/evaluation.h"

namespace cogddn::web {

struct EvalEntry {
  std::string id;
  int64_t created_ms = 0;  // Unix epoch
  std::string out_dir;
  std::unique_ptr<sim::Evaluation> evaluation;
};

class EvalRegistry {
 public:
  explicit EvalRegistry(int max_running) : max_running_(max_running) {}

  // A fresh id with a slot held; nullopt when `max_running` evaluations are running.
  // Every reserved id ends in add() or release().
  std::optional<std::string> reserve();
  void release(const std::string& id);
  void add(std::shared_ptr<EvalEntry> entry);
  std::shared_ptr<EvalEntry> get(const std::string& id) const;
  // Oldest first.
  std::vector<std::shared_ptr<EvalEntry>> list() const;
  int max_running() const { return max_running_; }

 private:
  int running_locked() const;
  const int max_running_;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<EvalEntry>> evals_;
  std::vector<std::string> order_;
  int pending_ = 0;
  int next_ = 1;
};

}  // namespace cogddn::web
