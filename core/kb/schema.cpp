// Schema DDL and the migration ladder. Never edit a released step: add a new one.
#include "core/kb/schema.h"

#include <iterator>

#include "core/kb/sqlite_db.h"

namespace cogddn::core {

namespace {

// Version 1: the entries table as first released.
constexpr const char* kCreateV1 = R"sql(
CREATE TABLE kb_schema (version INTEGER NOT NULL);
INSERT INTO kb_schema (version) VALUES (1);
CREATE TABLE kb_entries (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  created_ms INTEGER NOT NULL,
  updated_ms INTEGER NOT NULL,
  revision INTEGER NOT NULL,
  source TEXT NOT NULL,
  demand TEXT NOT NULL,
  categories TEXT NOT NULL,
  process TEXT NOT NULL,
  target_bearing_deg REAL NOT NULL,
  target_distance_m REAL NOT NULL,
  free_ahead_m BLOB NOT NULL,
  obstacle_flag INTEGER NOT NULL,
  horizon_deg INTEGER NOT NULL,
  target_position_m TEXT,
  frame_path TEXT NOT NULL,
  description TEXT NOT NULL,
  reasoning TEXT NOT NULL,
  decision TEXT NOT NULL,
  done_box TEXT,
  tags TEXT NOT NULL,
  episode_id TEXT NOT NULL,
  episode_step INTEGER NOT NULL
);
CREATE INDEX kb_entries_created ON kb_entries (created_ms);
)sql";

// Version 1 -> 2: change tracking and indexed filter tables.
constexpr const char* kMigrateV1ToV2 = R"sql(
ALTER TABLE kb_entries ADD COLUMN change_seq INTEGER NOT NULL DEFAULT 0;
UPDATE kb_entries SET change_seq = id;
CREATE INDEX kb_entries_change_seq ON kb_entries (change_seq);
CREATE INDEX kb_entries_source ON kb_entries (source, id);
CREATE TABLE kb_entry_tags (
  tag TEXT NOT NULL COLLATE NOCASE,
  entry_id INTEGER NOT NULL,
  PRIMARY KEY (tag, entry_id)
) WITHOUT ROWID;
CREATE INDEX kb_entry_tags_entry ON kb_entry_tags (entry_id);
CREATE TABLE kb_entry_categories (
  category TEXT NOT NULL COLLATE NOCASE,
  entry_id INTEGER NOT NULL,
  PRIMARY KEY (category, entry_id)
) WITHOUT ROWID;
CREATE INDEX kb_entry_categories_entry ON kb_entry_categories (entry_id);
INSERT OR IGNORE INTO kb_entry_tags (tag, entry_id)
  SELECT j.value, e.id FROM kb_entries e, json_each(e.tags) j;
INSERT OR IGNORE INTO kb_entry_categories (category, entry_id)
  SELECT j.value, e.id FROM kb_entries e, json_each(e.categories) j;
CREATE TABLE kb_tombstones (entry_id INTEGER PRIMARY KEY, change_seq INTEGER NOT NULL);
CREATE INDEX kb_tombstones_change_seq ON kb_tombstones (change_seq);
CREATE TABLE kb_meta (key TEXT PRIMARY KEY, value INTEGER NOT NULL);
INSERT INTO kb_meta (key, value)
  SELECT 'last_change_seq', coalesce(max(id), 0) FROM kb_entries;
UPDATE kb_schema SET version = 2;
)sql";

// Version 2 -> 3: what each situation was perceived from. Entries of earlier versions were
// made with oracle or noisy perception (the only kinds then), except a person's.
constexpr const char* kMigrateV2ToV3 = R"sql(
ALTER TABLE kb_entries ADD COLUMN perception TEXT NOT NULL DEFAULT '';
UPDATE kb_entries SET perception = 'RGB-D + exact ids' WHERE source != 'user';
UPDATE kb_schema SET version = 3;
)sql";

struct Migration {
  int from;
  const char* sql;
};
// kMigrations[i] takes version i + 1 to i + 2.
constexpr Migration kMigrations[] = {{1, kMigrateV1ToV2}, {2, kMigrateV2ToV3}};
static_assert(std::size(kMigrations) + 1 == size_t(kKbSchemaVersion));

KbResult<int64_t> single_int(sqlite3* db, const char* sql, const std::string& where) {
  auto stmt = sqlite_prepare(db, sql, false);
  if (!stmt) return stmt.error().within(where);
  const int rc = stmt->step();
  if (rc != SQLITE_ROW) return sqlite_error(db, rc, where);
  return stmt->column_int(0);
}

}  // namespace

KbResult<int> read_kb_schema_version(sqlite3* db, const std::string& where) {
  auto tables = single_int(db, "SELECT count(*) FROM sqlite_schema WHERE type = 'table'", where);
  if (!tables) return tables.error();
  if (*tables == 0) return 0;
  auto has_schema = single_int(
      db, "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = 'kb_schema'", where);
  if (!has_schema) return has_schema.error();
  if (*has_schema == 0)
    return KbError{KbErrorKind::Invalid, where,
                   "an SQLite database, but not a CogDDN knowledge base (no kb_schema table)", 0};
  auto version = single_int(db, "SELECT max(version) FROM kb_schema", where);
  if (!version) return version.error();
  if (*version < 1)
    return KbError{KbErrorKind::Invalid, where, "kb_schema holds no valid version", 0};
  return int(*version);
}

KbStatus migrate_kb_schema(sqlite3* db, const std::string& where) {
  // The common case, an up-to-date file, needs no write lock.
  auto seen = read_kb_schema_version(db, where);
  if (!seen) return seen.error();
  if (*seen == kKbSchemaVersion) return Ok{};

  auto tx = SqliteTransaction::begin(db, where);
  if (!tx) return tx.error();
  auto version = read_kb_schema_version(db, where);
  if (!version) return version.error();
  if (*version > kKbSchemaVersion)
    return KbError{KbErrorKind::Invalid, where,
                   "schema version " + std::to_string(*version) +
                       " is newer than this build supports (" + std::to_string(kKbSchemaVersion) +
                       "); update cogddn",
                   0};
  int at = *version;
  if (at == 0) {
    if (auto s = sqlite_exec(db, kCreateV1, where + ": creating schema v1"); !s) return s;
    at = 1;
  }
  for (const Migration& m : kMigrations) {
    if (m.from != at) continue;
    const std::string step = where + ": migrating schema v" + std::to_string(m.from) + " to v" +
                             std::to_string(m.from + 1);
    if (auto s = sqlite_exec(db, m.sql, step); !s) return s;
    ++at;
  }
  return tx->commit(where);
}

}  // namespace cogddn::core
