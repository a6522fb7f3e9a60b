// What a benchmark evaluation runs: the agent, the scene and instruction splits, the cells,
// how many episodes, the knowledge base, reflection rounds, sharding and where results go.
// The CLI (`cogddn eval`), the HTTP API (POST /v1/evals) and the studio fill the same
// struct; its JSON goes into every summary's provenance.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/json_view.h"
#include "core/common/result.h"
#include "core/runtime/agent_config.h"

namespace cogddn::sim {

struct EvalConfig {
  core::AgentConfig agent;  // core/runtime/agent_config.h
  std::string seen_scenes =
      "gen:0-199";  // seed range, a folder of ProcTHOR .json, or a .jsonl[.gz]
  std::string unseen_scenes = "gen:100000-100199";
  std::string seen_instructions;    // "" = <assets>/demands.json:seen
  std::string unseen_instructions;  // "" = <assets>/demands.json:unseen
  std::vector<std::string>
      cells;  // empty = all four: seen-seen, seen-unseen, unseen-seen, unseen-unseen
  int episodes_per_cell = 50;
  int jobs = 1;
  uint64_t seed = 0;
  std::string kb_path;  // "" = no knowledge base (kb_use must then be none or the KB is empty)
  int reflection_rounds = 0;                // 0: a plain evaluation
  std::string episodes_file, episodes_out;  // paired comparisons
  int shard_index = 0, shard_count = 1;
  std::string out_dir;  // results.jsonl, summary.json/.md/.csv
  std::string asset_db;
  bool resume = false;  // continue from out_dir/results.jsonl

  int max_steps = 100;  // per episode (DDN's limit)
  // Redraw episodes no pose that sees a goal can be reached in. Off by default: DDN keeps
  // them, as failures, and the summary reports the solvable share per cell.
  bool solvable_only = false;
  // Generated houses with some small objects shut in fridges and boxes, as ProcTHOR's
  // (false: ":nohidden" houses, generator version 1).
  bool hidden_objects = true;
  bool primitives = false;  // draw objects as primitives (fast start-up; tests)
  std::string label;        // the row name in tables; "" = from the agent configuration
};

// The cells an evaluation runs, in table order (config.cells, or all four).
std::vector<std::string> eval_cells(const EvalConfig& config);
// Reflection rounds actually run: max(1, reflection_rounds).
int eval_rounds(const EvalConfig& config);
// The instruction spec an instruction split reads ("" resolves to assets/demands.json:part).
std::string instruction_spec(const EvalConfig& config, bool unseen);
// What the matcher learns from: the agent's train_instructions, else the seen instructions.
std::string effective_train_instructions(const EvalConfig& config);
// "CogDDN (builtin)", "Random", "Oracle", with the ablations a config switches on.
std::string eval_label(const EvalConfig& config);

// Checks ranges and combinations; errors name the field and say what is allowed.
core::Status validate_eval_config(const EvalConfig& config);

core::Json eval_config_to_json(const EvalConfig& config);
// Reads the fields present over the defaults, then validates.
core::Result<EvalConfig> eval_config_from_json(const core::JsonView& j);

}  // namespace cogddn::sim
