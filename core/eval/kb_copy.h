// Copies a knowledge-base file, exactly (ids, revisions, timestamps), for an evaluation
// that must not change the user's base: every round reads a snapshot of the copy, and the
// round's new entries are merged into the copy, never into the source.
#pragma once

#include <string>

#include "core/common/result.h"

namespace cogddn::core {

// Copies the SQLite database at `source` (including what its write-ahead log holds) to
// `target`, replacing `target` if it exists. The source is read in one consistent snapshot
// while other connections may go on writing to it. Errors name the file.
Status copy_kb_file(const std::string& source, const std::string& target);

}  // namespace cogddn::core
