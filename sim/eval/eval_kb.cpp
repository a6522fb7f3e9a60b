#include "sim/eval/eval_kb.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/common/json_view.h"
#include "core/eval/kb_copy.h"
#include "core/kb/entry_json.h"

namespace cogddn::sim {

core::Result<std::unique_ptr<KbWritesLog>> KbWritesLog::open(const std::string& path) {
  std::unique_ptr<KbWritesLog> log(new KbWritesLog());
  log->path_ = path;
  // A kill inside a write leaves a torn last line: cut it off so that the next line starts
  // on a line of its own (read_kb_writes already ignored the torn one).
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return core::Error{path, "cannot read"};
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t last = text.rfind('\n');
    const size_t keep = last == std::string::npos ? 0 : last + 1;
    if (keep != text.size()) {
      std::filesystem::resize_file(path, keep, ec);
      if (ec) return core::Error{path, "cannot cut off the torn last line: " + ec.message()};
    }
  }
  log->file_ = std::fopen(path.c_str(), "ab");
  if (!log->file_) return core::Error{path, "cannot open for appending"};
  return log;
}

KbWritesLog::~KbWritesLog() {
  if (file_) std::fclose(file_);
}

core::Status KbWritesLog::append(int64_t index, int round,
                                 const std::vector<core::KbEntry>& entries) {
  core::Json list = core::Json::array();
  for (const core::KbEntry& e : entries) list.push_back(core::kb_entry_to_json(e));
  const std::string line =
      core::Json{{"index", index}, {"round", round}, {"entries", list}}.dump() + "\n";
  std::lock_guard lock(mu_);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    return core::Error{path_, "cannot append"};
  return core::Ok{};
}

core::Result<WritesByEpisode> read_kb_writes(const std::string& path) {
  WritesByEpisode out;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return out;
  std::ifstream in(path);
  if (!in) return core::Error{path, "cannot read"};
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ": line " + std::to_string(i + 1);
    auto json = core::parse_json_text(lines[i], where);
    if (!json) {
      if (i + 1 == lines.size()) break;  // cut short by an interrupted run
      return json.error();
    }
    try {
      core::JsonView j(*json, "");
      LoggedWrites w;
      const int64_t index = j["index"].integer();
      w.round = int(j["round"].number_in(1, 1e6));
      core::JsonView entries = j["entries"];
      for (size_t k = 0; k < entries.size(); ++k) {
        auto e = core::kb_entry_from_json(entries.at(k).raw());
        if (!e) return e.error().within(where + ": entries[" + std::to_string(k) + "]");
        w.entries.push_back(std::move(e).value());
      }
      out[index] = std::move(w);
    } catch (const core::JsonError& e) {
      return e.error().within(where);
    }
  }
  return out;
}

core::Result<std::unique_ptr<core::KbStore>> open_eval_kb(const std::string& source,
                                                          const std::string& target) {
  std::error_code ec;
  if (!source.empty()) {
    if (auto s = core::copy_kb_file(source, target); !s) return s.error();
  } else {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(target + suffix, ec);
  }
  auto store = core::KbStore::open(target);
  if (!store) return store.error().as_error();
  return std::move(store).value();
}

core::Status merge_logged_writes(core::KbStore& store, const WritesByEpisode& writes,
                                 const std::vector<int64_t>& indices) {
  std::vector<core::EpisodeWrites> batch;
  for (int64_t index : indices) {
    auto it = writes.find(index);
    if (it == writes.end() || it->second.entries.empty()) continue;
    batch.push_back({index, it->second.entries});
  }
  if (batch.empty()) return core::Ok{};
  auto ids = core::merge_episode_writes(store, std::move(batch));
  if (!ids) return ids.error().as_error().within("merging the episodes' knowledge-base entries");
  return core::Ok{};
}

core::Result<core::KbSnapshot> snapshot_for_round(const std::string& source,
                                                  const WritesByEpisode& writes, int round,
                                                  const std::string& scratch_path) {
  auto store = open_eval_kb(source, scratch_path);
  if (!store) return store.error();
  // Rounds merge one after another, each in episode order: the same inserts, in the same
  // order, as the evaluation made.
  for (int r = 1; r < round; ++r) {
    std::vector<int64_t> indices;
    for (const auto& [index, w] : writes)
      if (w.round == r) indices.push_back(index);
    if (auto s = merge_logged_writes(**store, writes, indices); !s) return s.error();
  }
  auto snap = core::KbSnapshot::load(**store);
  if (!snap) return snap.error().as_error();
  return std::move(snap).value();
}

}  // namespace cogddn::sim
