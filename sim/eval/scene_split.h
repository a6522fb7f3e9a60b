// Scene splits: which houses an evaluation draws from. A split is named by
//   "gen:A-B" or "gen:A-B:R"  generated houses with seeds A..B (inclusive), R rooms each
//                             (default: the generator's own choice per seed)
//   "gen:N"                   one generated house
//   a folder                  every *.json house file in it, in name order
//   "houses.jsonl[.gz]"       every house of a ProcTHOR-10K style collection ("file#i")
//   "house.json"              one house file
// and expands to house references ("gen:17", "dir/a.json", "houses.jsonl.gz#3").
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"

namespace cogddn::sim {

// The house references of a split; errors say what is wrong with the spec (an empty range,
// a missing folder, a folder without .json files).
core::Result<std::vector<std::string>> expand_scene_split(const std::string& spec);

// How many references two splits share (an evaluation warns when seen and unseen overlap).
size_t shared_houses(const std::vector<std::string>& a, const std::vector<std::string>& b);

}  // namespace cogddn::sim
