#include "core/kb/context_prior.h"

#include <algorithm>
#include <set>

#include "core/kb/stop_calibration.h"

namespace cogddn::core {

std::string context_tag(const std::string& category) {
  return kContextTagPrefix + category;
}

std::vector<std::string> context_of(const KbEntry& e) {
  std::vector<std::string> out;
  const std::string prefix = kContextTagPrefix;
  for (const std::string& t : e.tags)
    if (t.size() > prefix.size() && t.compare(0, prefix.size(), prefix) == 0)
      out.push_back(t.substr(prefix.size()));
  return out;
}

ContextPrior::ContextPrior(const std::vector<std::shared_ptr<const KbEntry>>& entries) {
  for (const auto& e : entries)
    if (e) add(*e);
}

void ContextPrior::add(const KbEntry& e) {
  if (stop_outcome_of(e) != true) return;
  const std::string& goal = e.situation.target_categories.front();
  Counts& c = by_perception_[e.situation.perception];
  ++c.finds;
  ++c.goal_finds[goal];
  const std::vector<std::string> context = context_of(e);
  for (const std::string& lm : std::set<std::string>(context.begin(), context.end())) {
    if (lm == goal) continue;
    ++c.landmark_finds[lm];
    c.together[{goal, lm}].push_back(e.id);
  }
}

long ContextPrior::finds(const std::string& perception) const {
  auto it = by_perception_.find(perception);
  return it == by_perception_.end() ? 0 : it->second.finds;
}

std::optional<LandmarkEvidence> ContextPrior::best(const std::string& perception,
                                                   const std::vector<std::string>& goals,
                                                   const std::vector<std::string>& visible,
                                                   const ContextParams& p) const {
  auto pit = by_perception_.find(perception);
  if (pit == by_perception_.end()) return std::nullopt;
  const Counts& c = pit->second;
  std::optional<LandmarkEvidence> best;
  double best_score = 0;
  for (size_t rank = 0; rank < goals.size(); ++rank) {
    const std::string& goal = goals[rank];
    auto g = c.goal_finds.find(goal);
    if (g == c.goal_finds.end()) continue;
    for (const std::string& lm : std::set<std::string>(visible.begin(), visible.end())) {
      if (std::find(goals.begin(), goals.end(), lm) != goals.end()) continue;
      auto t = c.together.find({goal, lm});
      if (t == c.together.end() || int(t->second.size()) < p.min_together) continue;
      const double together = double(t->second.size());
      const double lift =
          (together / double(g->second)) / (double(c.landmark_finds.at(lm)) / double(c.finds));
      const double score = lift / (1.0 + double(rank));
      if (lift < p.min_lift || score <= best_score) continue;
      best_score = score;
      LandmarkEvidence ev{lm, goal, int(together), int(g->second), lift, {}};
      ev.entries.assign(t->second.begin(),
                        t->second.begin() + std::min<size_t>(4, t->second.size()));
      best = std::move(ev);
    }
  }
  return best;
}

}  // namespace cogddn::core
