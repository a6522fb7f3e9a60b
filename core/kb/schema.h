// The knowledge base's SQLite schema and its migrations. A new file is created at version
// 1 and migrated up like any old file, so fresh and upgraded files share one code path.
//   v1  kb_schema, kb_entries (content columns; JSON text for lists; free space as a
//       9 x float32 little-endian blob)
//   v2  change tracking for the retrieval index (kb_entries.change_seq, kb_tombstones,
//       kb_meta.last_change_seq) and indexed tag / category tables for list filters,
//       back-filled from v1's JSON columns
#pragma once

#include <sqlite3.h>

#include <string>

#include "core/kb/kb_result.h"

namespace cogddn::core {

inline constexpr int kKbSchemaVersion = 3;

// The schema version of an open database; 0 when it holds no tables at all.
// Invalid when it has tables but is not a knowledge base.
KbResult<int> read_kb_schema_version(sqlite3* db, const std::string& where);

// Brings the database to kKbSchemaVersion in one transaction (creating it when empty).
// Refuses a file written by a newer version. Safe when several processes open the same
// old file at once: the version is re-read under the write lock.
KbStatus migrate_kb_schema(sqlite3* db, const std::string& where);

}  // namespace cogddn::core
