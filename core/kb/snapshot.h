// The knowledge base as an evaluation sees it. Every episode of an evaluation (or of one
// reflection round) reads the same frozen KbSnapshot, without locks; what an episode
// writes stays in its EpisodeKb until the evaluation ends, and merge_episode_writes then
// inserts all episodes' entries in episode order. Results therefore do not depend on the
// number of workers, on which finished first, or on sharding.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/kb/context_prior.h"
#include "core/kb/holder_lessons.h"
#include "core/kb/kb_result.h"
#include "core/kb/retrieval.h"
#include "core/kb/stop_calibration.h"

namespace cogddn::core {

class KbStore;

// An immutable copy of a retrieval index; cheap to copy and safe to read from any number
// of threads at once. Later writes to the store never show up in it.
class KbSnapshot {
 public:
  // An empty knowledge base (--kb-use none, or no file).
  KbSnapshot();
  // Freezes the live index (after applying pending changes).
  static KbResult<KbSnapshot> freeze(KbRetriever& retriever);
  // Loads every entry of a store into a new frozen index.
  static KbResult<KbSnapshot> load(const KbStore& store);

  std::vector<KbMatch> nearest(const Situation& query, int k) const {
    return index_->nearest(query, k);
  }
  std::shared_ptr<const KbEntry> find(int64_t id) const { return index_->find(id); }
  size_t size() const { return index_->size(); }
  // 16 hex digits identifying the content (ids, sources, situations, D, R, S, tags; not
  // timestamps): for an evaluation's provenance. Computed on first use.
  std::string fingerprint() const;
  // The stop entries, for calibrated stopping. Computed on first use.
  const StopCalibration& stops() const;
  // What was in view where categories were found, for the exploration prior. On first use.
  const ContextPrior& context() const;
  // How detours to receptacles went, for looking around before those that seldom pay. On
  // first use.
  const HolderLessons& holders() const;

 private:
  explicit KbSnapshot(RetrievalIndex index);
  struct Frozen;
  std::shared_ptr<const Frozen> frozen_;
  const RetrievalIndex* index_ = nullptr;
};

// One episode's knowledge base: the shared snapshot plus the entries this episode wrote,
// which its own later steps retrieve too (other episodes never see them). Local entries
// get ids -1, -2, ... until they are merged. One EpisodeKb per episode, one thread each.
class EpisodeKb {
 public:
  explicit EpisodeKb(KbSnapshot snapshot) : snapshot_(std::move(snapshot)) {}

  // The k nearest over the snapshot and this episode's own entries (ties: smaller id).
  std::vector<KbMatch> nearest(const Situation& query, int k) const;
  // Keeps an entry for the merge; Invalid (and nothing kept) when the store would refuse it.
  // Returns its local id.
  KbResult<int64_t> add(KbEntry entry);
  // The entries written so far, in order (their ids are the local ones).
  const std::vector<KbEntry>& written() const { return written_; }
  const KbSnapshot& snapshot() const { return snapshot_; }
  // The snapshot's stop entries (an episode writes its own only when it ends).
  const StopCalibration& stops() const { return snapshot_.stops(); }
  const ContextPrior& context() const { return snapshot_.context(); }
  const HolderLessons& holders() const { return snapshot_.holders(); }
  // Reads the shared part from a newer snapshot (a live store moved on); own entries stay.
  void set_snapshot(KbSnapshot snapshot) { snapshot_ = std::move(snapshot); }

 private:
  KbSnapshot snapshot_;
  RetrievalIndex local_;
  std::vector<KbEntry> written_;
};

// What one episode wrote, tagged with the episode's position in the evaluation.
struct EpisodeWrites {
  int64_t episode_index = 0;     // order of the episode in the evaluation's episode list
  std::vector<KbEntry> entries;  // in the order the episode wrote them; ids are ignored
};

// Inserts every episode's entries into the store in one transaction, ordered by
// episode_index and then by write order, whatever order they are given in. Returns the
// new ids in that order. Invalid when two items share an episode_index; all or nothing.
KbResult<std::vector<int64_t>> merge_episode_writes(KbStore& store,
                                                    std::vector<EpisodeWrites> writes);

}  // namespace cogddn::core
