#include "sim/eval/table.h"

#include <chrono>
#include <filesystem>
#include <thread>

#include "core/common/file_write.h"
#include "core/eval/episodes_file.h"
#include "sim/eval/summary.h"

namespace cogddn::sim {

namespace fs = std::filesystem;

std::vector<TableRowSpec> table_rows(const core::AgentConfig& base) {
  core::AgentConfig cog = base;
  cog.agent = "cogddn";
  std::vector<TableRowSpec> rows;
  auto add = [&](std::string key, std::string method, core::AgentConfig a) {
    rows.push_back({std::move(key), std::move(method), std::move(a), true, ""});
  };
  core::AgentConfig a = base;
  a.agent = "random";
  add("random", "Random", a);
  a = base;
  a.agent = "oracle";
  add("oracle", "Oracle (shortest path)", a);
  add("cogddn", "CogDDN (builtin)", cog);
  a = cog;
  a.kb_use = core::KbUse::None;
  add("no-kb", "CogDDN without KB fast path", a);
  a = cog;
  a.exploit_single_action = false;
  add("exploit-sequences", "CogDDN, exploit emits sequences", a);
  a = cog;
  a.reflection = false;
  add("no-reflection", "CogDDN without reflection", a);
  a = cog;
  a.memory = core::MemoryMode::Map;
  add("memory-map", "CogDDN with memory map", a);
  a = cog;
  a.oracle_matcher = true;
  add("oracle-matcher", "CogDDN with oracle matcher", a);
  rows.push_back({"no-cot", "CogDDN without chain of thought", cog, false,
                  "not applicable for the builtin reasoner: it has no chain of thought to remove"});
  return rows;
}

core::Result<std::vector<TableRowSpec>> select_table_rows(const core::AgentConfig& base,
                                                          const std::string& keys) {
  const std::vector<TableRowSpec> all = table_rows(base);
  if (keys.empty() || keys == "all") return all;
  std::vector<TableRowSpec> out;
  std::string known;
  for (const TableRowSpec& r : all) known += (known.empty() ? "" : ", ") + r.key;
  size_t start = 0;
  while (start <= keys.size()) {
    const size_t comma = keys.find(',', start);
    const std::string key =
        keys.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    start = comma == std::string::npos ? keys.size() + 1 : comma + 1;
    if (key.empty()) continue;
    bool found = false;
    for (const TableRowSpec& r : all)
      if (r.key == key) {
        for (const TableRowSpec& o : out)
          if (o.key == key) return core::Error{"--rows", "\"" + key + "\" twice"};
        out.push_back(r);
        found = true;
      }
    if (!found) return core::Error{"--rows", "unknown row \"" + key + "\" (" + known + ")"};
  }
  if (out.empty()) return core::Error{"--rows", "no rows named"};
  return out;
}

core::Result<TableOutcome> run_table(const EvalConfig& base, const std::vector<TableRowSpec>& rows,
                                     const TableProgress& on_progress,
                                     const std::atomic<bool>& cancel) {
  if (base.out_dir.empty()) return core::Error{"out_dir", "the table needs an output folder"};
  if (auto ok = validate_eval_config(base); !ok) return ok.error();
  std::error_code ec;
  fs::create_directories(base.out_dir, ec);
  std::string episodes = base.episodes_file;
  if (episodes.empty()) {
    episodes = base.out_dir + "/episodes.json";
    if (!(base.resume && fs::exists(episodes))) {
      auto set = sample_episode_set(base, base.jobs);
      if (!set) return set.error();
      if (auto w = core::write_episode_set(*set, episodes); !w) return w.error();
    }
  }
  if (!base.episodes_out.empty() && base.episodes_out != episodes)
    fs::copy_file(episodes, base.episodes_out, fs::copy_options::overwrite_existing, ec);

  TableOutcome out;
  core::Json json_rows = core::Json::array();
  std::vector<std::string> cells = eval_cells(base);
  for (size_t i = 0; i < rows.size(); ++i) {
    const TableRowSpec& spec = rows[i];
    if (!spec.applicable) {
      core::TableRow row;
      row.method = spec.method;
      row.modality = "-";
      row.memory = "-";
      row.applicable = false;
      row.note = spec.note;
      out.rows.push_back(row);
      json_rows.push_back(
          {{"key", spec.key}, {"method", spec.method}, {"applicable", false}, {"note", spec.note}});
      continue;
    }
    if (cancel) return core::Error{"table", "cancelled"};
    EvalConfig c = base;
    c.agent = spec.agent;
    c.label = spec.method;
    c.episodes_file = episodes;
    c.episodes_out.clear();
    c.out_dir = base.out_dir + "/rows/" + spec.key;
    c.resume = base.resume && fs::exists(c.out_dir + "/eval.json");
    auto eval = Evaluation::start(c);
    if (!eval) return eval.error().within("row " + spec.key);
    EvalProgress p;
    for (;;) {
      p = (*eval)->progress();
      if (on_progress) on_progress(spec, i + 1, p);
      if (p.state != EvalState::Running) break;
      if (cancel) (*eval)->cancel();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    (*eval)->wait();
    p = (*eval)->progress();
    if (p.state == EvalState::Failed) return core::Error{"row " + spec.key, p.error};
    if (p.state == EvalState::Cancelled)
      return core::Error{"table", "cancelled during row " + spec.key};
    const core::Json summary = (*eval)->summary_json();
    const std::vector<core::EpisodeResult> results = (*eval)->results();
    const core::EvalMetrics m = core::aggregate(results);
    SummaryInputs in;
    in.config = c;
    in.results = results;
    core::TableRow row = summary_row(in, m);
    out.rows.push_back(row);
    json_rows.push_back({{"key", spec.key},
                         {"method", row.method},
                         {"modality", row.modality},
                         {"memory", row.memory},
                         {"applicable", true},
                         {"dir", c.out_dir},
                         {"cells", summary["cells"]},
                         {"overall", summary["overall"]},
                         {"timing", summary["timing"]}});
  }
  out.json = {{"format", "cogddn-eval-table"},
              {"version", 1},
              {"cells", cells},
              {"episodes_file", episodes},
              {"rows", json_rows}};
  if (auto s = core::write_file_atomic(base.out_dir + "/table.json", out.json.dump(2) + "\n"); !s)
    return s.error();
  const std::string md = "# Results table\n\nAll rows ran on the same episodes (" + episodes +
                         ").\n\n" + core::table_markdown(out.rows, cells) +
                         "\n## With 95 % intervals\n\n" + core::intervals_markdown(out.rows, cells);
  if (auto s = core::write_file_atomic(base.out_dir + "/table.md", md); !s) return s.error();
  if (auto s =
          core::write_file_atomic(base.out_dir + "/table.csv", core::table_csv(out.rows, cells));
      !s)
    return s.error();
  return out;
}

}  // namespace cogddn::sim
