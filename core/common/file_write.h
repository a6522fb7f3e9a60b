// Replacing a file so that a reader sees the old content or the new, never half of either:
// write a temporary file beside it, then rename it into place.
#pragma once

#include <string>
#include <string_view>

#include "core/common/result.h"

namespace cogddn::core {

// Writes `text` to `path` through a temporary file in the same folder (named after this
// process, so concurrent writers do not share it). The folder must exist. Errors name the
// file and what failed; no temporary file is left behind.
Status write_file_atomic(const std::string& path, std::string_view text);

}  // namespace cogddn::core
