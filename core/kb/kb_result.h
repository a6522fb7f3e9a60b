// Value-or-error for the knowledge base. A core::Expected whose error carries a kind
// so that callers can react to it: the HTTP routes map NotFound to 404, Conflict (a stale
// revision) to 409, Invalid to 400, Busy to 503 and Io to 500.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "core/common/result.h"

namespace cogddn::core {

enum class KbErrorKind {
  NotFound,  // no entry with that id, or no knowledge-base file at that path
  Conflict,  // the caller's expected revision is stale: someone else changed the entry
  Invalid,   // bad input: a field out of range, a malformed filter, not a knowledge base
  Busy,      // another connection held the write lock longer than the busy timeout
  Io,        // SQLite or the file system failed (disk full, corrupt file, ...)
};

// "not_found", "conflict", "invalid", "busy", "io": the error "type" of the HTTP API.
inline std::string_view kb_error_kind_name(KbErrorKind kind) {
  switch (kind) {
    case KbErrorKind::NotFound:
      return "not_found";
    case KbErrorKind::Conflict:
      return "conflict";
    case KbErrorKind::Invalid:
      return "invalid";
    case KbErrorKind::Busy:
      return "busy";
    case KbErrorKind::Io:
      return "io";
  }
  return "io";
}

struct KbError {
  KbErrorKind kind = KbErrorKind::Io;
  std::string where;  // "kb.sqlite", "entry 17", "situation.free_ahead_m[3]"; may be empty
  std::string what;
  // For Conflict: the revision the entry has now (0 otherwise), so a client can re-read.
  int64_t current_revision = 0;

  std::string message() const { return where.empty() ? what : where + ": " + what; }
  Error as_error() const { return {where, what}; }
  KbError within(const std::string& outer) const {
    KbError e = *this;
    if (!outer.empty()) e.where = where.empty() ? outer : outer + ": " + where;
    return e;
  }
};

// Wraps a plain core::Error (from JSON parsing or validation) as a knowledge-base error.
inline KbError kb_error(KbErrorKind kind, const Error& error) {
  return {kind, error.where, error.what, 0};
}

inline std::string error_message(const KbError& e) {
  return e.message();
}

template <class T>
using KbResult = Expected<T, KbError>;

using KbStatus = KbResult<Ok>;

}  // namespace cogddn::core
