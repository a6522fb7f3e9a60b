#include "core/eval/kb_copy.h"

#include <sqlite3.h>

#include <filesystem>

namespace cogddn::core {

namespace {

struct Connection {
  sqlite3* db = nullptr;
  ~Connection() {
    if (db) sqlite3_close(db);
  }
};

}  // namespace

Status copy_kb_file(const std::string& source, const std::string& target) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(source, ec))
    return Error{source, "no such knowledge-base file"};
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(target + suffix, ec);
  Connection from, to;
  if (sqlite3_open_v2(source.c_str(), &from.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
    return Error{source, std::string("cannot open: ") + sqlite3_errmsg(from.db)};
  sqlite3_busy_timeout(from.db, 5000);
  if (sqlite3_open_v2(target.c_str(), &to.db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK)
    return Error{target, std::string("cannot create: ") + sqlite3_errmsg(to.db)};
  sqlite3_backup* backup = sqlite3_backup_init(to.db, "main", from.db, "main");
  if (!backup)
    return Error{target, std::string("cannot copy the knowledge base: ") + sqlite3_errmsg(to.db)};
  int rc = sqlite3_backup_step(backup, -1);
  sqlite3_backup_finish(backup);
  if (rc != SQLITE_DONE)
    return Error{source, std::string("copying to ") + target + " failed: " + sqlite3_errstr(rc)};
  return Ok{};
}

}  // namespace cogddn::core
