// What an episode is: a house, a demand, its goal categories and a start pose.
#pragma once

#include <string>
#include <vector>

#include "core/agent/pose.h"

namespace cogddn::core {

inline constexpr int kDefaultMaxSteps = 100;

struct EpisodeSpec {
  std::string id;      // stable within an evaluation ("unseen-unseen/0042")
  std::string house;   // a house reference: "gen:17", "a.json", "b.jsonl.gz#12"
  std::string demand;  // the instruction in plain words
  std::vector<std::string> goal_categories;  // every object of these categories is a goal
  Pose start;
  int max_steps = kDefaultMaxSteps;
};

}  // namespace cogddn::core
