// The SQLite knowledge-base store.
//
// [SECTION] statements and helpers
// [SECTION] open
// [SECTION] writes (insert, update, remove)
// [SECTION] reads (get, list, count)
// [SECTION] change tracking and checks
#include "core/kb/store.h"

#include <sqlite3.h>

#include <filesystem>

#include "core/common/clock.h"
#include "core/kb/entry_row.h"
#include "core/kb/schema.h"
#include "core/kb/sqlite_db.h"

namespace cogddn::core {

// ---------------------------------------------------------------------------------------
// [SECTION] statements and helpers
// ---------------------------------------------------------------------------------------

struct KbStore::Statements {
  SqliteStatement insert, update, get, revision_of, remove, bump_seq;
  SqliteStatement insert_tag, insert_category, delete_tags, delete_categories, tombstone;
  SqliteStatement data_version;
};

namespace {

// Parameter numbers after the content columns: insert binds ?1, ?2 then the content from ?3;
// update binds ?1 then the content from ?2.
constexpr int kInsertSeqParam = 3 + kEntryContentColumnCount;
constexpr int kUpdateSeqParam = 2 + kEntryContentColumnCount;
constexpr int kUpdateIdParam = kUpdateSeqParam + 1;
constexpr int kUpdateRevisionParam = kUpdateSeqParam + 2;

// Resets a statement when leaving scope: an un-reset SELECT would hold a read transaction
// open, pinning the WAL and hiding other processes' commits from this connection.
struct ResetOnExit {
  SqliteStatement& stmt;
  ~ResetOnExit() { stmt.reset(); }
};

std::string entry_where(int64_t id) {
  return "entry " + std::to_string(id);
}

KbError not_found(int64_t id) {
  return {KbErrorKind::NotFound, entry_where(id), "no such entry", 0};
}

// Escapes LIKE's wildcards so user text matches literally.
std::string like_pattern(const std::string& text) {
  std::string out = "%";
  for (char c : text) {
    if (c == '%' || c == '_' || c == '\\') out += '\\';
    out += c;
  }
  return out + "%";
}

}  // namespace

KbStore::KbStore(std::string path, sqlite3* db)
    : path_(std::move(path)), db_(db), stmts_(std::make_unique<Statements>()) {}

KbStore::~KbStore() {
  stmts_.reset();  // statements must be finalized before the connection closes
  sqlite3_close_v2(db_);
}

// ---------------------------------------------------------------------------------------
// [SECTION] open
// ---------------------------------------------------------------------------------------

KbResult<std::unique_ptr<KbStore>> KbStore::open(const std::string& path,
                                                 const KbOpenOptions& options) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (!exists && !options.create_if_missing)
    return KbError{KbErrorKind::NotFound, path, "no such knowledge-base file", 0};
  if (exists && std::filesystem::is_directory(path, ec))
    return KbError{KbErrorKind::Invalid, path, "is a directory, not a knowledge-base file", 0};

  sqlite3* db = nullptr;
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX |
                    (options.create_if_missing ? SQLITE_OPEN_CREATE : 0);
  const int rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    KbError err = sqlite_error(db, rc, path);
    sqlite3_close_v2(db);
    return err;
  }
  std::unique_ptr<KbStore> store(new KbStore(path, db));
  sqlite3_busy_timeout(db, options.busy_timeout_ms);
  sqlite3_extended_result_codes(db, 1);

  {
    // The first statement that reads the file: a damaged or foreign file fails here.
    auto mode = sqlite_prepare(db, "PRAGMA journal_mode = WAL", false);
    if (!mode) {
      KbError err = mode.error();
      err.where = path;
      return err;
    }
    const int step = mode->step();
    if (step != SQLITE_ROW) return sqlite_error(db, step, path);
    const std::string got = mode->column_text(0);
    if (got != "wal")
      return KbError{KbErrorKind::Io, path,
                     "could not enable WAL (journal mode is \"" + got +
                         "\"); the file must be on a local disk",
                     0};
  }
  if (auto s = sqlite_exec(db, "PRAGMA synchronous = NORMAL", path); !s) return s.error();
  if (auto s = migrate_kb_schema(db, path); !s) return s.error();
  if (auto s = store->prepare_statements(); !s) return s.error().within(path);
  return store;
}

KbStatus KbStore::prepare_statements() {
  struct Item {
    SqliteStatement* target;
    std::string sql;
  };
  const std::string content = entry_content_columns();
  const auto param = [](int n) { return "?" + std::to_string(n); };
  const std::string rev = param(kUpdateRevisionParam);
  const Item items[] = {
      {&stmts_->insert, "INSERT INTO kb_entries (created_ms, updated_ms, revision, " + content +
                            ", change_seq) VALUES (?1, ?2, 1, " + entry_content_placeholders(3) +
                            ", " + param(kInsertSeqParam) + ")"},
      {&stmts_->update, "UPDATE kb_entries SET updated_ms = ?1, revision = revision + 1, " +
                            entry_content_assignments(2) + ", change_seq = " +
                            param(kUpdateSeqParam) + " WHERE id = " + param(kUpdateIdParam) +
                            " AND (" + rev + " IS NULL OR revision = " + rev + ")"},
      {&stmts_->get, "SELECT " + entry_select_columns() + " FROM kb_entries WHERE id = ?1"},
      {&stmts_->revision_of, "SELECT revision FROM kb_entries WHERE id = ?1"},
      {&stmts_->remove, "DELETE FROM kb_entries WHERE id = ?1 AND (?2 IS NULL OR revision = ?2)"},
      {&stmts_->bump_seq,
       "UPDATE kb_meta SET value = value + 1 WHERE key = 'last_change_seq' RETURNING value"},
      {&stmts_->insert_tag, "INSERT OR IGNORE INTO kb_entry_tags (tag, entry_id) VALUES (?1, ?2)"},
      {&stmts_->insert_category,
       "INSERT OR IGNORE INTO kb_entry_categories (category, entry_id) VALUES (?1, ?2)"},
      {&stmts_->delete_tags, "DELETE FROM kb_entry_tags WHERE entry_id = ?1"},
      {&stmts_->delete_categories, "DELETE FROM kb_entry_categories WHERE entry_id = ?1"},
      {&stmts_->tombstone,
       "INSERT OR REPLACE INTO kb_tombstones (entry_id, change_seq) VALUES (?1, ?2)"},
      {&stmts_->data_version, "PRAGMA data_version"},
  };
  for (const Item& item : items) {
    auto stmt = sqlite_prepare(db_, item.sql, true);
    if (!stmt) return stmt.error();
    *item.target = std::move(stmt).value();
  }
  return Ok{};
}

// ---------------------------------------------------------------------------------------
// [SECTION] writes (insert, update, remove)
// ---------------------------------------------------------------------------------------

KbResult<int64_t> KbStore::next_change_seq() {
  ResetOnExit guard{stmts_->bump_seq};
  const int rc = stmts_->bump_seq.step();
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
  return stmts_->bump_seq.column_int(0);
}

KbStatus KbStore::write_filter_rows(int64_t id, const KbEntry& entry) {
  auto add = [&](SqliteStatement& stmt, const std::string& value) -> KbStatus {
    ResetOnExit guard{stmt};
    stmt.bind(1, std::string_view(value));
    stmt.bind(2, id);
    const int rc = stmt.step();
    if (rc != SQLITE_DONE) return sqlite_error(db_, rc, entry_where(id));
    return Ok{};
  };
  for (const std::string& tag : entry.tags)
    if (auto s = add(stmts_->insert_tag, tag); !s) return s;
  for (const std::string& category : entry.situation.target_categories)
    if (auto s = add(stmts_->insert_category, category); !s) return s;
  return Ok{};
}

KbStatus KbStore::delete_filter_rows(int64_t id) {
  for (SqliteStatement* stmt : {&stmts_->delete_tags, &stmts_->delete_categories}) {
    ResetOnExit guard{*stmt};
    stmt->bind(1, id);
    const int rc = stmt->step();
    if (rc != SQLITE_DONE) return sqlite_error(db_, rc, entry_where(id));
  }
  return Ok{};
}

KbResult<KbEntry> KbStore::insert_locked(const KbEntry& entry, int64_t now) {
  if (auto valid = validate_kb_entry(entry); !valid)
    return kb_error(KbErrorKind::Invalid, valid.error());
  auto seq = next_change_seq();
  if (!seq) return seq.error();
  KbEntry stored = entry;
  stored.created_ms = entry.created_ms != 0 ? entry.created_ms : now;
  stored.updated_ms = now;
  stored.revision = 1;
  {
    SqliteStatement& stmt = stmts_->insert;
    ResetOnExit guard{stmt};
    stmt.bind(1, stored.created_ms);
    stmt.bind(2, stored.updated_ms);
    bind_entry_content(stmt, stored, 3);
    stmt.bind(kInsertSeqParam, *seq);
    const int rc = stmt.step();
    if (rc != SQLITE_DONE) return sqlite_error(db_, rc, path_ + ": inserting an entry");
  }
  stored.id = sqlite3_last_insert_rowid(db_);
  if (auto s = write_filter_rows(stored.id, stored); !s) return s.error();
  return stored;
}

KbResult<KbEntry> KbStore::insert(const KbEntry& entry) {
  std::lock_guard lock(mu_);
  auto tx = SqliteTransaction::begin(db_, path_);
  if (!tx) return tx.error();
  auto stored = insert_locked(entry, unix_ms());
  if (!stored) return stored.error();
  if (auto s = tx->commit(path_); !s) return s.error();
  local_commits_.fetch_add(1, std::memory_order_release);
  return stored;
}

KbResult<std::vector<int64_t>> KbStore::insert_batch(const std::vector<KbEntry>& entries) {
  if (entries.empty()) return std::vector<int64_t>{};
  std::lock_guard lock(mu_);
  auto tx = SqliteTransaction::begin(db_, path_);
  if (!tx) return tx.error();
  const int64_t now = unix_ms();
  std::vector<int64_t> ids;
  ids.reserve(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    auto stored = insert_locked(entries[i], now);
    if (!stored) return stored.error().within("batch item " + std::to_string(i));
    ids.push_back(stored->id);
  }
  if (auto s = tx->commit(path_); !s) return s.error();
  local_commits_.fetch_add(1, std::memory_order_release);
  return ids;
}

KbError KbStore::stale_or_missing(int64_t id, int64_t expected_revision) const {
  SqliteStatement& stmt = stmts_->revision_of;
  ResetOnExit guard{stmt};
  stmt.bind(1, id);
  const int rc = stmt.step();
  if (rc == SQLITE_DONE) return not_found(id);
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, entry_where(id));
  const int64_t current = stmt.column_int(0);
  return {KbErrorKind::Conflict, entry_where(id),
          "revision " + std::to_string(expected_revision) + " is stale; the entry is at revision " +
              std::to_string(current) + " (someone else changed it)",
          current};
}

KbResult<KbEntry> KbStore::update(const KbEntry& entry, std::optional<int64_t> expected_revision) {
  if (auto valid = validate_kb_entry(entry); !valid)
    return kb_error(KbErrorKind::Invalid, valid.error()).within(entry_where(entry.id));
  std::lock_guard lock(mu_);
  auto tx = SqliteTransaction::begin(db_, path_);
  if (!tx) return tx.error();
  auto seq = next_change_seq();
  if (!seq) return seq.error();
  {
    SqliteStatement& stmt = stmts_->update;
    ResetOnExit guard{stmt};
    stmt.bind(1, unix_ms());
    bind_entry_content(stmt, entry, 2);
    stmt.bind(kUpdateSeqParam, *seq);
    stmt.bind(kUpdateIdParam, entry.id);
    if (expected_revision) stmt.bind(kUpdateRevisionParam, *expected_revision);
    const int rc = stmt.step();
    if (rc != SQLITE_DONE) return sqlite_error(db_, rc, entry_where(entry.id));
  }
  if (sqlite3_changes(db_) == 0) return stale_or_missing(entry.id, expected_revision.value_or(0));
  if (auto s = delete_filter_rows(entry.id); !s) return s.error();
  if (auto s = write_filter_rows(entry.id, entry); !s) return s.error();
  auto stored = get_locked(entry.id);
  if (!stored) return stored.error();
  if (auto s = tx->commit(path_); !s) return s.error();
  local_commits_.fetch_add(1, std::memory_order_release);
  return stored;
}

KbStatus KbStore::remove(int64_t id, std::optional<int64_t> expected_revision) {
  std::lock_guard lock(mu_);
  auto tx = SqliteTransaction::begin(db_, path_);
  if (!tx) return tx.error();
  {
    SqliteStatement& stmt = stmts_->remove;
    ResetOnExit guard{stmt};
    stmt.bind(1, id);
    if (expected_revision) stmt.bind(2, *expected_revision);
    const int rc = stmt.step();
    if (rc != SQLITE_DONE) return sqlite_error(db_, rc, entry_where(id));
  }
  if (sqlite3_changes(db_) == 0) return stale_or_missing(id, expected_revision.value_or(0));
  if (auto s = delete_filter_rows(id); !s) return s.error();
  auto seq = next_change_seq();
  if (!seq) return seq.error();
  {
    SqliteStatement& stmt = stmts_->tombstone;
    ResetOnExit guard{stmt};
    stmt.bind(1, id);
    stmt.bind(2, *seq);
    const int rc = stmt.step();
    if (rc != SQLITE_DONE) return sqlite_error(db_, rc, entry_where(id));
  }
  if (auto s = tx->commit(path_); !s) return s.error();
  local_commits_.fetch_add(1, std::memory_order_release);
  return Ok{};
}

// ---------------------------------------------------------------------------------------
// [SECTION] reads (get, list, count)
// ---------------------------------------------------------------------------------------

KbResult<KbEntry> KbStore::get_locked(int64_t id) const {
  SqliteStatement& stmt = stmts_->get;
  ResetOnExit guard{stmt};
  stmt.bind(1, id);
  const int rc = stmt.step();
  if (rc == SQLITE_DONE) return not_found(id);
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, entry_where(id));
  return read_entry_row(stmt);
}

KbResult<KbEntry> KbStore::get(int64_t id) const {
  std::lock_guard lock(mu_);
  return get_locked(id);
}

namespace {

// A listing's filters as SQL, with their parameters numbered ?1, ?2, ... in binding order.
struct ListSql {
  std::string where = " WHERE 1";
  std::vector<std::string> texts;
  std::vector<int64_t> ints;
  struct Param {
    bool is_text;
    size_t index;
  };
  std::vector<Param> params;

  std::string text_param(std::string v) {
    texts.push_back(std::move(v));
    params.push_back({true, texts.size() - 1});
    return "?" + std::to_string(params.size());
  }
  std::string int_param(int64_t v) {
    ints.push_back(v);
    params.push_back({false, ints.size() - 1});
    return "?" + std::to_string(params.size());
  }
  // Binds the first `n` parameters (the count binds the filters' only).
  void bind(SqliteStatement& stmt, size_t n) const {
    for (size_t i = 0; i < n; ++i) {
      if (params[i].is_text)
        stmt.bind(int(i + 1), std::string_view(texts[params[i].index]));
      else
        stmt.bind(int(i + 1), ints[params[i].index]);
    }
  }
};

// Filters, with their parameters bound in order.
ListSql list_filters(const KbQuery& q) {
  ListSql sql;
  std::string& where = sql.where;
  if (q.source) where += " AND source = " + sql.text_param(std::string(kb_source_name(*q.source)));
  if (q.process)
    where += " AND process = " + sql.text_param(std::string(kb_process_name(*q.process)));
  if (!q.category.empty())
    where += " AND EXISTS (SELECT 1 FROM kb_entry_categories c WHERE c.category = " +
             sql.text_param(q.category) + " AND c.entry_id = kb_entries.id)";
  if (!q.tag.empty())
    where += " AND EXISTS (SELECT 1 FROM kb_entry_tags t WHERE t.tag = " + sql.text_param(q.tag) +
             " AND t.entry_id = kb_entries.id)";
  if (!q.text.empty()) {
    const std::string p = sql.text_param(like_pattern(q.text));
    where += " AND (description LIKE " + p + " ESCAPE '\\' OR reasoning LIKE " + p +
             " ESCAPE '\\' OR demand LIKE " + p + " ESCAPE '\\')";
  }
  if (q.created_from_ms) where += " AND created_ms >= " + sql.int_param(*q.created_from_ms);
  if (q.created_to_ms) where += " AND created_ms < " + sql.int_param(*q.created_to_ms);
  return sql;
}

// The number of entries matching the filters (the first `filter_params` parameters).
KbResult<int64_t> count_matching(sqlite3* db, const std::string& path, const std::string& count_sql,
                                 const ListSql& sql, size_t filter_params) {
  auto stmt = sqlite_prepare(db, count_sql, false);
  if (!stmt) return stmt.error().within(path);
  sql.bind(*stmt, filter_params);
  const int rc = stmt->step();
  if (rc != SQLITE_ROW) return sqlite_error(db, rc, path);
  return stmt->column_int(0);
}

// Up to `limit` entries; `select` asks for one row more, whose presence sets the cursor.
KbResult<KbPage> read_page(sqlite3* db, const std::string& path, const std::string& select,
                           const ListSql& sql, int limit) {
  auto stmt = sqlite_prepare(db, select, false);
  if (!stmt) return stmt.error().within(path);
  sql.bind(*stmt, sql.params.size());
  KbPage page;
  bool more = false;
  for (;;) {
    const int rc = stmt->step();
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) return sqlite_error(db, rc, path);
    if (int(page.entries.size()) == limit) {
      more = true;
      break;
    }
    auto entry = read_entry_row(*stmt);
    if (!entry) return entry.error();
    page.entries.push_back(std::move(entry).value());
  }
  if (more) page.next_cursor = page.entries.back().id;
  return page;
}

}  // namespace

KbResult<KbPage> KbStore::list(const KbQuery& q) const {
  if (q.limit < 1 || q.limit > kMaxListLimit)
    return KbError{KbErrorKind::Invalid, "limit",
                   "must lie in [1, " + std::to_string(kMaxListLimit) + "]", 0};
  if (q.page < 1) return KbError{KbErrorKind::Invalid, "page", "must be >= 1", 0};

  ListSql sql = list_filters(q);
  const size_t filter_params = sql.params.size();
  std::string page_where = sql.where;
  if (q.after_id)
    page_where +=
        std::string(" AND id ") + (q.newest_first ? "<" : ">") + " " + sql.int_param(*q.after_id);
  const int64_t offset = q.after_id ? 0 : int64_t(q.page - 1) * q.limit;
  // One row more than a page tells whether another page follows.
  const std::string select = "SELECT " + entry_select_columns() + " FROM kb_entries" + page_where +
                             " ORDER BY id " + (q.newest_first ? "DESC" : "ASC") + " LIMIT " +
                             std::to_string(q.limit + 1) + " OFFSET " + std::to_string(offset);
  const std::string count_sql = "SELECT count(*) FROM kb_entries" + sql.where;

  std::lock_guard lock(mu_);
  // Both statements in one read transaction, so total and page agree.
  if (auto s = sqlite_exec(db_, "BEGIN", path_); !s) return s.error();
  struct EndRead {
    sqlite3* db;
    ~EndRead() { sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr); }
  } end_read{db_};

  auto total = count_matching(db_, path_, count_sql, sql, filter_params);
  if (!total) return total.error();
  auto page = read_page(db_, path_, select, sql, q.limit);
  if (!page) return page.error();
  page->total = *total;
  page->page = q.after_id ? 1 : q.page;
  page->limit = q.limit;
  return page;
}

KbResult<int64_t> KbStore::count() const {
  std::lock_guard lock(mu_);
  auto stmt = sqlite_prepare(db_, "SELECT count(*) FROM kb_entries", false);
  if (!stmt) return stmt.error().within(path_);
  const int rc = stmt->step();
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
  return stmt->column_int(0);
}

KbResult<int64_t> KbStore::count_from_houses() const {
  std::lock_guard lock(mu_);
  auto stmt = sqlite_prepare(db_, "SELECT count(*) FROM kb_entries WHERE source != 'user'", false);
  if (!stmt) return stmt.error().within(path_);
  const int rc = stmt->step();
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
  return stmt->column_int(0);
}

KbResult<std::optional<int64_t>> KbStore::meta(const std::string& key) const {
  std::lock_guard lock(mu_);
  auto stmt = sqlite_prepare(db_, "SELECT value FROM kb_meta WHERE key = ?1", false);
  if (!stmt) return stmt.error().within(path_);
  stmt->bind(1, std::string_view(key));
  const int rc = stmt->step();
  if (rc == SQLITE_DONE) return std::optional<int64_t>{};
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
  return std::optional<int64_t>{stmt->column_int(0)};
}

KbStatus KbStore::set_meta(const std::string& key, int64_t value) {
  std::lock_guard lock(mu_);
  auto stmt = sqlite_prepare(
      db_,
      "INSERT INTO kb_meta (key, value) VALUES (?1, ?2) ON CONFLICT(key) DO UPDATE SET value = ?2",
      false);
  if (!stmt) return stmt.error().within(path_);
  stmt->bind(1, std::string_view(key));
  stmt->bind(2, value);
  const int rc = stmt->step();
  if (rc != SQLITE_DONE) return sqlite_error(db_, rc, path_);
  local_commits_.fetch_add(1, std::memory_order_release);
  return Ok{};
}

// ---------------------------------------------------------------------------------------
// [SECTION] change tracking and checks
// ---------------------------------------------------------------------------------------

KbResult<int64_t> KbStore::data_version() const {
  std::lock_guard lock(mu_);
  SqliteStatement& stmt = stmts_->data_version;
  ResetOnExit guard{stmt};
  const int rc = stmt.step();
  if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
  return stmt.column_int(0);
}

KbResult<KbChanges> KbStore::changes_since(int64_t seq) const {
  std::lock_guard lock(mu_);
  if (auto s = sqlite_exec(db_, "BEGIN", path_); !s) return s.error();
  struct EndRead {
    sqlite3* db;
    ~EndRead() { sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr); }
  } end_read{db_};

  KbChanges changes;
  {
    auto stmt =
        sqlite_prepare(db_, "SELECT value FROM kb_meta WHERE key = 'last_change_seq'", false);
    if (!stmt) return stmt.error().within(path_);
    const int rc = stmt->step();
    if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
    changes.last_change_seq = stmt->column_int(0);
  }
  {
    // Reserving up front keeps a full load (seq 0) from moving 100K entries on every growth.
    auto count =
        sqlite_prepare(db_, "SELECT count(*) FROM kb_entries WHERE change_seq > ?1", false);
    if (!count) return count.error().within(path_);
    count->bind(1, seq);
    const int rc = count->step();
    if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
    changes.upserted.reserve(size_t(count->column_int(0)));
  }
  {
    auto stmt = sqlite_prepare(db_,
                               "SELECT " + entry_select_columns() +
                                   " FROM kb_entries WHERE change_seq > ?1 ORDER BY change_seq",
                               false);
    if (!stmt) return stmt.error().within(path_);
    stmt->bind(1, seq);
    for (;;) {
      const int rc = stmt->step();
      if (rc == SQLITE_DONE) break;
      if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
      auto entry = read_entry_row(*stmt);
      if (!entry) return entry.error();
      changes.upserted.push_back(std::move(entry).value());
    }
  }
  {
    auto stmt = sqlite_prepare(
        db_, "SELECT entry_id FROM kb_tombstones WHERE change_seq > ?1 ORDER BY change_seq", false);
    if (!stmt) return stmt.error().within(path_);
    stmt->bind(1, seq);
    for (;;) {
      const int rc = stmt->step();
      if (rc == SQLITE_DONE) break;
      if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
      changes.deleted.push_back(stmt->column_int(0));
    }
  }
  return changes;
}

KbStatus KbStore::integrity_check() const {
  std::lock_guard lock(mu_);
  auto stmt = sqlite_prepare(db_, "PRAGMA integrity_check", false);
  if (!stmt) return stmt.error().within(path_);
  std::string report;
  for (;;) {
    const int rc = stmt->step();
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) return sqlite_error(db_, rc, path_);
    const std::string line = stmt->column_text(0);
    if (line != "ok") report += (report.empty() ? "" : "; ") + line;
  }
  if (!report.empty())
    return KbError{KbErrorKind::Io, path_, "integrity check failed: " + report, 0};
  return Ok{};
}

std::string KbStore::resolve_frame_path(const KbEntry& entry) const {
  if (entry.frame_path.empty()) return "";
  const std::filesystem::path frame(entry.frame_path);
  if (frame.is_absolute()) return frame.string();
  return (std::filesystem::path(path_).parent_path() / frame).string();
}

}  // namespace cogddn::core
