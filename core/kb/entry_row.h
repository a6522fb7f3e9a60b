// How an entry maps to a kb_entries row: the column lists and the bind / read code the
// store's statements share. Lists are JSON text; free space is 9 float32 little-endian.
#pragma once

#include <string>

#include "core/kb/entry.h"
#include "core/kb/kb_result.h"
#include "core/kb/sqlite_db.h"

namespace cogddn::core {

// "id, created_ms, updated_ms, revision, <content columns>" in read_entry_row's order.
const std::string& entry_select_columns();
// The content columns, comma-separated, in bind_entry_content's order.
const std::string& entry_content_columns();
// "col = ?N, ..." for an UPDATE, with the content parameters starting at `first_param`.
std::string entry_content_assignments(int first_param);
// "?N, ..." for an INSERT, starting at `first_param`.
std::string entry_content_placeholders(int first_param);
inline constexpr int kEntryContentColumnCount = 19;

// Binds the content columns to parameters first_param .. first_param + 17.
void bind_entry_content(SqliteStatement& stmt, const KbEntry& entry, int first_param);
// Reads a row selected with kEntrySelectColumns; Io naming the entry when a stored value
// cannot be decoded (a damaged or hand-edited file).
KbResult<KbEntry> read_entry_row(const SqliteStatement& stmt);

}  // namespace cogddn::core
