// Episodes files: the episodes an evaluation drew, written by --episodes-out and run again
// exactly by --episodes-file, so two configurations are compared on the same episodes.
//   {"format": "cogddn-episodes", "version": 1, "sampling": {...how they were drawn...},
//    "rejected_draws": {"seen-seen": {"unsolvable": n, "no_category": n}, ...},
//    "episodes": [EvalEpisode, ...]}
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/eval/eval_episode.h"

namespace cogddn::core {

// Draws rejected while sampling one cell, by reason.
struct RejectedDraws {
  long unsolvable = 0;   // no free pose within reach of a goal object sees it (from the start)
  long no_category = 0;  // the house has no category the instruction split can ask for
  long total() const { return unsolvable + no_category; }
};

struct EpisodeSet {
  std::vector<EvalEpisode> episodes;              // by index
  std::map<std::string, RejectedDraws> rejected;  // by cell (summed over rounds)
  Json sampling = Json::object();                 // seed, splits, per-cell seeds
};

Json episode_set_to_json(const EpisodeSet& set);
// Errors name the file and the episode; indices must be distinct.
Result<EpisodeSet> episode_set_from_json(const Json& j, const std::string& source);
Status write_episode_set(const EpisodeSet& set, const std::string& path);
Result<EpisodeSet> read_episode_set(const std::string& path);

Json rejected_draws_to_json(const std::map<std::string, RejectedDraws>& rejected);

}  // namespace cogddn::core
