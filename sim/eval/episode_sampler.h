// Deterministic episode sampling, following DDN's environment: a house of the scene split,
// a category present in it, an instruction for that category from the instruction split
// (the goals are every object of that instruction's categories), and a start pose on free
// floor with yaw in {0, 90, 180, 270} and horizon in {0, 30, -30}. As in DDN, an episode the
// expert cannot solve (no free pose within reach of a goal that sees it, reachable from the
// start) is kept and marked unsolvable; with `solvable_only` it is rejected, counted, and
// drawn again. A house without any category the split asks for is always drawn again.
// Integer draws from core::Rng only, one stream per (cell, round, episode): the same seed
// gives the same episodes on any machine, for any number of threads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/episodes_file.h"
#include "core/match/instruction_set.h"
#include "sim/eval/world_cache.h"
#include "sim/nav/start_poses.h"

namespace cogddn::sim {

struct CellSampling {
  std::string cell;  // "seen-unseen"
  int round = 1;
  int count = 0;            // episodes to draw
  int64_t first_index = 0;  // index of the cell's first episode in the evaluation
  uint64_t seed = 0;        // the evaluation's seed
  const std::vector<std::string>* houses = nullptr;    // the scene split
  const core::InstructionSet* instructions = nullptr;  // the instruction split
  int max_steps = 100;
  int max_draws_per_episode = 1000;
  bool solvable_only = false;
  StartPoseSpec start;
  int threads = 1;
};

struct CellDraws {
  std::vector<core::EvalEpisode> episodes;  // in index order
  core::RejectedDraws rejected;
  uint64_t cell_seed = 0;
};

// The seed of one cell's stream in one round.
uint64_t cell_stream_seed(uint64_t seed, const std::string& cell, int round);

// Draws one cell's episodes; an error when an episode finds nothing solvable within
// max_draws_per_episode (the split cannot serve this instruction set), or a house fails to load.
core::Result<CellDraws> sample_cell(const CellSampling& spec, WorldCache& worlds);

// "seen-unseen/0042" for round 1, "r2/seen-unseen/0042" after.
std::string episode_id(const std::string& cell, int round, int k);

}  // namespace cogddn::sim
