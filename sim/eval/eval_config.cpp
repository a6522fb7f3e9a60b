#include "sim/eval/eval_config.h"

#include <algorithm>

#include "core/catalog/category_table.h"
#include "core/eval/eval_episode.h"

namespace cogddn::sim {

std::vector<std::string> eval_cells(const EvalConfig& config) {
  if (config.cells.empty()) return core::all_cells();
  std::vector<std::string> out = config.cells;
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
    return core::cell_position(a) < core::cell_position(b);
  });
  return out;
}

int eval_rounds(const EvalConfig& config) {
  return std::max(1, config.reflection_rounds);
}

std::string instruction_spec(const EvalConfig& config, bool unseen) {
  const std::string& s = unseen ? config.unseen_instructions : config.seen_instructions;
  if (!s.empty()) return s;
  return core::assets_dir() + "/demands.json:" + (unseen ? "unseen" : "seen");
}

std::string effective_train_instructions(const EvalConfig& config) {
  if (!config.agent.train_instructions.empty()) return config.agent.train_instructions;
  return config.seen_instructions;  // "" is the matcher's embedded default, demands.json:seen
}

std::string eval_label(const EvalConfig& config) {
  if (!config.label.empty()) return config.label;
  const core::AgentConfig& a = config.agent;
  if (a.agent == "random") return "Random";
  if (a.agent == "oracle") return "Oracle (shortest path)";
  std::string out = "CogDDN (" + a.reasoner + ")";
  std::vector<std::string> changes;
  if (a.kb_use == core::KbUse::None) changes.push_back("without KB fast path");
  if (a.kb_use == core::KbUse::All) changes.push_back("KB for every process");
  if (!a.exploit_single_action) changes.push_back("exploit sequences");
  if (!a.reflection) changes.push_back("without reflection");
  if (a.memory == core::MemoryMode::Map) changes.push_back("memory map");
  if (a.oracle_matcher) changes.push_back("oracle matcher");
  if (a.perception.mode == core::PerceptionSpec::Mode::Oracle)
    changes.push_back("oracle perception");
  for (size_t i = 0; i < changes.size(); ++i) out += (i ? ", " : " ") + changes[i];
  return out;
}

core::Status validate_eval_config(const EvalConfig& c) {
  using core::Error;
  if (c.episodes_per_cell < 1 || c.episodes_per_cell > 1000000)
    return Error{"episodes_per_cell",
                 "must be between 1 and 1000000 (got " + std::to_string(c.episodes_per_cell) + ")"};
  if (c.jobs < 1 || c.jobs > 256)
    return Error{"jobs", "must be between 1 and 256 (got " + std::to_string(c.jobs) + ")"};
  if (c.shard_count < 1)
    return Error{"shard_count", "must be at least 1 (got " + std::to_string(c.shard_count) + ")"};
  if (c.shard_index < 0 || c.shard_index >= c.shard_count)
    return Error{"shard_index", "must be in 0.." + std::to_string(c.shard_count - 1) + " (got " +
                                    std::to_string(c.shard_index) + ")"};
  if (c.reflection_rounds < 0 || c.reflection_rounds > 1000)
    return Error{"reflection_rounds",
                 "must be between 0 and 1000 (got " + std::to_string(c.reflection_rounds) + ")"};
  if (c.reflection_rounds > 1 && c.shard_count > 1)
    return Error{"reflection_rounds",
                 "a round reads what every episode of the round before wrote, so reflection rounds "
                 "cannot be "
                 "sharded: run them with --shard 0/1"};
  if (c.max_steps < 1 || c.max_steps > 10000)
    return Error{"max_steps",
                 "must be between 1 and 10000 (got " + std::to_string(c.max_steps) + ")"};
  for (size_t i = 0; i < c.cells.size(); ++i) {
    if (core::cell_position(c.cells[i]) < 0)
      return Error{"cells[" + std::to_string(i) + "]",
                   "unknown cell \"" + c.cells[i] +
                       "\" (seen-seen, seen-unseen, unseen-seen or unseen-unseen)"};
    for (size_t j = 0; j < i; ++j)
      if (c.cells[j] == c.cells[i])
        return Error{"cells[" + std::to_string(i) + "]", "\"" + c.cells[i] + "\" twice"};
  }
  if (c.episodes_file.empty()) {
    bool seen = false, unseen = false;
    for (const std::string& cell : eval_cells(c))
      (cell.rfind("seen-", 0) == 0 ? seen : unseen) = true;
    if (seen && c.seen_scenes.empty()) return Error{"seen_scenes", "must not be empty"};
    if (unseen && c.unseen_scenes.empty()) return Error{"unseen_scenes", "must not be empty"};
  }
  if (c.resume && c.out_dir.empty())
    return Error{"resume", "needs out_dir (the results to continue)"};
  if (!c.episodes_file.empty() && c.episodes_file == c.episodes_out)
    return Error{"episodes_out", "must differ from episodes_file"};
  if (c.agent.agent != "cogddn" && c.agent.agent != "random" && c.agent.agent != "oracle")
    return Error{"agent.agent",
                 "unknown agent \"" + c.agent.agent + "\" (cogddn, random or oracle)"};
  if (auto ok = core::validate(c.agent.perception); !ok)
    return ok.error().within("agent.perception");
  return core::Ok{};
}

core::Json eval_config_to_json(const EvalConfig& c) {
  // The matcher's actual training data, so that provenance never names the default when
  // the seen instructions were used.
  core::AgentConfig agent = c.agent;
  agent.train_instructions = effective_train_instructions(c);
  return {{"agent", core::agent_config_to_json(agent)},
          {"seen_scenes", c.seen_scenes},
          {"unseen_scenes", c.unseen_scenes},
          {"seen_instructions", c.seen_instructions},
          {"unseen_instructions", c.unseen_instructions},
          {"cells", eval_cells(c)},
          {"episodes_per_cell", c.episodes_per_cell},
          {"jobs", c.jobs},
          {"seed", c.seed},
          {"kb_path", c.kb_path},
          {"reflection_rounds", c.reflection_rounds},
          {"episodes_file", c.episodes_file},
          {"episodes_out", c.episodes_out},
          {"shard_index", c.shard_index},
          {"shard_count", c.shard_count},
          {"out_dir", c.out_dir},
          {"asset_db", c.asset_db},
          {"resume", c.resume},
          {"max_steps", c.max_steps},
          {"solvable_only", c.solvable_only},
          {"hidden_objects", c.hidden_objects},
          {"primitives", c.primitives},
          {"label", eval_label(c)}};
}

core::Result<EvalConfig> eval_config_from_json(const core::JsonView& j) {
  EvalConfig c;
  try {
    if (!j.is_object()) j.fail("expected an object");
    if (auto v = j.get("agent")) {
      auto a = core::agent_config_from_json(*v);
      if (!a) return a.error();
      c.agent = std::move(a).value();
    }
    auto text = [&](const char* key, std::string& field) {
      if (auto v = j.get(key)) field = v->str();
    };
    auto integer = [&](const char* key, int& field, double lo, double hi) {
      if (auto v = j.get(key)) {
        const double x = v->number_in(lo, hi);
        if (x != double(long(x))) v->fail("expected a whole number");
        field = int(x);
      }
    };
    auto flag = [&](const char* key, bool& field) {
      if (auto v = j.get(key)) field = v->boolean();
    };
    text("seen_scenes", c.seen_scenes);
    text("unseen_scenes", c.unseen_scenes);
    text("seen_instructions", c.seen_instructions);
    text("unseen_instructions", c.unseen_instructions);
    if (auto v = j.get("cells")) {
      if (v->raw().is_string()) {
        const std::string s = v->str();
        if (s != "all") c.cells = {s};
      } else {
        for (size_t i = 0; i < v->size(); ++i) c.cells.push_back(v->at(i).str());
        if (c.cells == core::all_cells()) c.cells.clear();
      }
    }
    integer("episodes_per_cell", c.episodes_per_cell, 1, 1e6);
    integer("jobs", c.jobs, 1, 256);
    if (auto v = j.get("seed")) {
      if (v->raw().is_number_unsigned())
        c.seed = v->raw().get<uint64_t>();
      else if (v->raw().is_number_integer() && v->raw().get<int64_t>() >= 0)
        c.seed = uint64_t(v->raw().get<int64_t>());
      else
        v->fail("expected a non-negative whole number");
    }
    text("kb_path", c.kb_path);
    integer("reflection_rounds", c.reflection_rounds, 0, 1000);
    text("episodes_file", c.episodes_file);
    text("episodes_out", c.episodes_out);
    integer("shard_index", c.shard_index, 0, 1e6);
    integer("shard_count", c.shard_count, 1, 1e6);
    text("out_dir", c.out_dir);
    text("asset_db", c.asset_db);
    flag("resume", c.resume);
    integer("max_steps", c.max_steps, 1, 10000);
    flag("solvable_only", c.solvable_only);
    flag("hidden_objects", c.hidden_objects);
    flag("primitives", c.primitives);
    text("label", c.label);
  } catch (const core::JsonError& e) {
    return e.error();
  }
  if (auto ok = validate_eval_config(c); !ok) return ok.error();
  return c;
}

}  // namespace cogddn::sim
