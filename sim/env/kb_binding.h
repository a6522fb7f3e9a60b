// How a run meets the knowledge base: what its decisions read (core/kb/kb_reader.h states
// the rule: evaluations a frozen snapshot, interactive runs the live store) and where what
// the episode learnt (its reflections) goes. RunFactory::prepare takes one.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/kb/kb_reader.h"
#include "core/kb/kb_result.h"

namespace cogddn::core {
class KbStore;
class KbRetriever;
}  // namespace cogddn::core

namespace cogddn::sim {

// How a write of an episode's reflections went (ids stored, or why not).
using KbWriteReport = std::function<void(const core::KbResult<std::vector<int64_t>>&)>;

struct KbBinding {
  core::KbReader reader;
  // Takes the episode's reflections when it ends or is reset; empty: the caller keeps them
  // (an evaluation merges every episode's writes in order at the end).
  std::function<void(std::vector<core::KbEntry>)> sink;

  // No knowledge base: nothing read, nothing written.
  static KbBinding none() { return {}; }
  // An evaluation's (and a replay's): one frozen snapshot; writes stay with the caller.
  static KbBinding frozen(core::KbSnapshot snapshot);
  // An interactive run's: reads the live store through `retriever` and inserts the episode's
  // reflections into `store` in one transaction. `report` hears each write (may be empty).
  static KbBinding live(std::shared_ptr<core::KbStore> store,
                        std::shared_ptr<core::KbRetriever> retriever, KbWriteReport report = {});
};

}  // namespace cogddn::sim
