// The learned exploration prior: what was in view where a goal category was found. Every
// stop entry that succeeded (the analytic process's after a Done, the expert's at the end of
// its path) carries "context:<Category>" tags for the other categories in that frame; here
// they become, per perception, how much more often a landmark was in view where a category
// was found than at finds in general (the lift). Exploring, the fast process goes toward the
// landmark in view with the highest lift for what it looks for, and says which entries
// taught it so (docs/knowledge_base.md).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/kb/entry.h"

namespace cogddn::core {

inline constexpr const char* kContextTagPrefix = "context:";

// "context:CounterTop".
std::string context_tag(const std::string& category);
// The categories an entry's context tags name.
std::vector<std::string> context_of(const KbEntry& entry);

struct LandmarkEvidence {
  std::string landmark;  // in view now
  std::string goal;      // what it was found with
  int together = 0;      // finds of `goal` with `landmark` in view
  int goal_finds = 0;    // finds of `goal`
  double lift = 0;       // P(landmark in view | goal found) / P(landmark in view | any find)
  std::vector<int64_t> entries;  // the finds with both, smallest id first (a few)
};

struct ContextParams {
  int min_together = 2;   // fewer finds teach nothing
  double min_lift = 1.5;  // a landmark seen at finds of anything says nothing in particular
};

class ContextPrior {
 public:
  ContextPrior() = default;
  explicit ContextPrior(const std::vector<std::shared_ptr<const KbEntry>>& entries);
  void add(const KbEntry& entry);

  // The strongest association between a landmark in `visible` and a goal in `goals` (best
  // first; a goal's rank weighs its lift down by 1 / (1 + rank)); nullopt when none is
  // strong enough.
  std::optional<LandmarkEvidence> best(const std::string& perception,
                                       const std::vector<std::string>& goals,
                                       const std::vector<std::string>& visible,
                                       const ContextParams& p = {}) const;
  long finds(const std::string& perception) const;

 private:
  struct Counts {
    long finds = 0;
    std::map<std::string, long> goal_finds;      // goal -> finds
    std::map<std::string, long> landmark_finds;  // landmark -> finds
    std::map<std::pair<std::string, std::string>, std::vector<int64_t>> together;  // goal, lm
  };
  std::map<std::string, Counts> by_perception_;
};

}  // namespace cogddn::core
