// The knowledge base of one evaluation. The user's base (kb_path) is copied once into the
// evaluation's own file and never changed; every round reads one frozen snapshot of the
// copy, and at the round's end the entries its episodes wrote are merged into the copy in
// episode order. Each episode's writes are also logged (kb_writes.jsonl) as it finishes, so
// a resumed evaluation, a replay and `report merge --kb` rebuild exactly the same base.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/kb/entry.h"
#include "core/kb/snapshot.h"
#include "core/kb/store.h"

namespace cogddn::sim {

// What one episode wrote, as the log keeps it.
struct LoggedWrites {
  int round = 1;
  std::vector<core::KbEntry> entries;
};
using WritesByEpisode = std::map<int64_t, LoggedWrites>;

// Appends one line per episode: {"index", "round", "entries": [...]}. Thread-safe.
class KbWritesLog {
 public:
  static core::Result<std::unique_ptr<KbWritesLog>> open(const std::string& path);
  ~KbWritesLog();
  core::Status append(int64_t index, int round, const std::vector<core::KbEntry>& entries);

 private:
  std::mutex mu_;
  std::FILE* file_ = nullptr;
  std::string path_;
};

// Reads a log (a missing file is an empty log; a cut-off last line is skipped). A later
// line for the same episode replaces an earlier one.
core::Result<WritesByEpisode> read_kb_writes(const std::string& path);

// The evaluation's own base at `target`: a copy of `source` ("" = an empty base).
core::Result<std::unique_ptr<core::KbStore>> open_eval_kb(const std::string& source,
                                                          const std::string& target);

// Merges the writes of the episodes in `indices` (those that have any) in episode order.
core::Status merge_logged_writes(core::KbStore& store, const WritesByEpisode& writes,
                                 const std::vector<int64_t>& indices);

// The snapshot round `round` read: the source plus the logged writes of earlier rounds,
// rebuilt in `scratch_path` (for replays of later rounds).
core::Result<core::KbSnapshot> snapshot_for_round(const std::string& source,
                                                  const WritesByEpisode& writes, int round,
                                                  const std::string& scratch_path);

}  // namespace cogddn::sim
