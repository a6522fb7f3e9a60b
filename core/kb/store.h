// The knowledge base on disk: one SQLite file in WAL mode with synchronous=NORMAL, so every
// committed transaction survives a crash of the process (not of the machine), readers never
// block the writer, and the studio, the HTTP API and an evaluation can share one file.
// WAL needs a local disk: never put the file on NFS or another network file system.
//
// Thread safety: a KbStore holds one connection guarded by a mutex; any number of threads
// of one process may call it. Other processes open their own KbStore on the same file.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/kb/entry.h"
#include "core/kb/kb_result.h"

struct sqlite3;

namespace cogddn::core {

struct KbOpenOptions {
  bool create_if_missing = true;  // false: a missing file is NotFound (CLI reads)
  int busy_timeout_ms = 5000;     // how long a write waits for another writer before Busy
};

// Filters and paging for KbStore::list. Empty strings and nullopt mean "any".
struct KbQuery {
  std::optional<KbSource> source;
  std::optional<KbProcess> process;
  std::string category;  // one of the entry's target categories; case-insensitive
  std::string tag;       // case-insensitive
  std::string text;  // substring of the description, reasoning or demand (ASCII case-insensitive)
  std::optional<int64_t> created_from_ms;  // inclusive
  std::optional<int64_t> created_to_ms;    // exclusive
  int page = 1;                            // 1-based; ignored when after_id is set
  int limit = 50;                          // 1 .. kMaxListLimit
  // Keyset cursor: entries strictly after this id in listing order (stable under inserts).
  std::optional<int64_t> after_id;
  bool newest_first = false;  // order by id descending
};

inline constexpr int kMaxListLimit = 1000;

struct KbPage {
  std::vector<KbEntry> entries;
  int64_t total = 0;  // entries matching the filters, over all pages
  int page = 1;
  int limit = 0;
  std::optional<int64_t> next_cursor;  // pass as after_id to continue; nullopt on the last page
};

// What changed since a change sequence number (for the retrieval index).
struct KbChanges {
  std::vector<KbEntry> upserted;  // inserted or updated, in change order
  std::vector<int64_t> deleted;
  int64_t last_change_seq = 0;  // pass to the next changes_since
};

class KbStore {
 public:
  // Opens (or creates) a knowledge base, enabling WAL and migrating an older schema.
  // NotFound for a missing file when !create_if_missing; Invalid for a file that is not a
  // knowledge base or was written by a newer version; Io for an unreadable or corrupt file.
  static KbResult<std::unique_ptr<KbStore>> open(const std::string& path,
                                                 const KbOpenOptions& options = {});
  ~KbStore();
  KbStore(const KbStore&) = delete;
  KbStore& operator=(const KbStore&) = delete;

  const std::string& path() const { return path_; }

  // Adds an entry: assigns id, revision 1, updated_ms, and created_ms when it is 0.
  // The entry's id and revision are ignored. Durable when it returns.
  KbResult<KbEntry> insert(const KbEntry& entry);
  // Adds entries in the given order in one transaction (all or none); returns their ids,
  // which increase in that order.
  KbResult<std::vector<int64_t>> insert_batch(const std::vector<KbEntry>& entries);

  KbResult<KbEntry> get(int64_t id) const;

  // Replaces entry.id's content (created_ms is kept) and increments its revision. With an
  // expected revision that is no longer current, nothing changes and the error is Conflict
  // (current_revision says what it is now); NotFound for an unknown id.
  KbResult<KbEntry> update(const KbEntry& entry, std::optional<int64_t> expected_revision);
  // Deletes an entry; Conflict / NotFound as for update. Ids are never reused.
  KbStatus remove(int64_t id, std::optional<int64_t> expected_revision);

  KbResult<KbPage> list(const KbQuery& query) const;
  KbResult<int64_t> count() const;
  // Entries whose source is not User: written from houses (the A* expert, reflection).
  KbResult<int64_t> count_from_houses() const;

  // A named integer the store keeps beside its entries ("generator_version": the house
  // generator the expert and reflection entries came from); nullopt when never set.
  KbResult<std::optional<int64_t>> meta(const std::string& key) const;
  KbStatus set_meta(const std::string& key, int64_t value);

  // SQLite's PRAGMA data_version: changes when another connection (any process) committed.
  KbResult<int64_t> data_version() const;
  // Commits made through this KbStore (data_version does not see a connection's own writes).
  uint64_t local_commits() const { return local_commits_.load(std::memory_order_acquire); }
  // Entries inserted or updated, and ids deleted, after change sequence number `seq`
  // (0: everything), read in one consistent transaction.
  KbResult<KbChanges> changes_since(int64_t seq) const;

  // PRAGMA integrity_check; Io with SQLite's report when the file is damaged.
  KbStatus integrity_check() const;
  // The PNG file an entry's frame_path names: relative paths are relative to the KB file's
  // folder. "" when the entry has no frame.
  std::string resolve_frame_path(const KbEntry& entry) const;

 private:
  struct Statements;
  KbStore(std::string path, sqlite3* db);
  KbStatus prepare_statements();
  KbResult<KbEntry> insert_locked(const KbEntry& entry, int64_t now_ms);
  KbResult<int64_t> next_change_seq();
  KbStatus write_filter_rows(int64_t id, const KbEntry& entry);
  KbStatus delete_filter_rows(int64_t id);
  KbResult<KbEntry> get_locked(int64_t id) const;
  KbError stale_or_missing(int64_t id, int64_t expected_revision) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  std::unique_ptr<Statements> stmts_;
  mutable std::mutex mu_;
  std::atomic<uint64_t> local_commits_{0};
};

}  // namespace cogddn::core
