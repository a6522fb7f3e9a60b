// Where results came from: the source revision, the generator version, the GL renderer,
// the machine's thread count. Goes into every summary beside the configuration and seeds.
#pragma once

#include <string>

#include "core/common/json_view.h"

namespace cogddn::sim {

struct SourceRevision {
  std::string commit = "unknown";  // `git rev-parse HEAD` of the source tree
  bool dirty = false;              // tracked files differ from that commit
};

// Asks git about the tree the program was built from (the folder above assets/); "unknown"
// when git or the tree is not there (an installed binary). Computed once.
const SourceRevision& source_revision();

// {"git_commit", "git_dirty", "generator_version", "llvmpipe_threads", "hardware_threads", "host"}
core::Json build_provenance();

// The current UTC time as "2026-12-12T17:22:05Z".
std::string utc_now();

}  // namespace cogddn::sim
