// Top-k retrieval of past experiences by situation. RetrievalIndex is a plain value: an
// exact brute-force scan over compact weighted features, one bucket per process and
// perception input (situation.h), stored
// feature-major (one float column per feature) so the scan vectorises over entries, skips
// features a process does not weigh, and drops blocks of entries whose heaviest features
// already put them out of the top k; bench/kb_bench.cpp measures it. KbRetriever
// keeps an index in step with a KbStore that other connections and processes also write.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/kb/entry.h"
#include "core/kb/kb_result.h"
#include "core/kb/situation.h"

namespace cogddn::core {

class KbStore;

struct KbMatch {
  std::shared_ptr<const KbEntry> entry;  // immutable: later edits make a new entry object
  double distance = 0;                   // situation_distance to the query
};

// Exact k-nearest-neighbour index. Copying it is cheap enough to freeze snapshots (the
// entries are shared, not copied). Not synchronised: KbRetriever and KbSnapshot wrap it.
class RetrievalIndex {
 public:
  // Adds an entry or replaces the one with its id.
  void upsert(std::shared_ptr<const KbEntry> entry);
  // Removes an id; false when it was not there.
  bool erase(int64_t id);
  // The k entries of the query's process nearest to it, nearest first, ties broken by the
  // smaller id so the answer never depends on insertion order. Only entries perceived as the
  // query was, or of no stated perception, answer (all of them when the query states none).
  // Empty when k <= 0.
  std::vector<KbMatch> nearest(const Situation& query, int k) const;
  std::shared_ptr<const KbEntry> find(int64_t id) const;
  size_t size() const { return slots_.size(); }
  size_t size(KbProcess process) const;
  // Every entry, by increasing id.
  std::vector<std::shared_ptr<const KbEntry>> entries() const;

 private:
  struct Bucket {
    // columns[f][i]: weighted feature f of entries[i]; padded with zeros to whole scan blocks
    std::array<std::vector<float>, kSituationFeatureDims> columns;
    std::vector<std::shared_ptr<const KbEntry>> entries;
  };
  using BucketKey = std::pair<KbProcess, std::string>;  // process, perception
  struct Slot {
    BucketKey bucket;
    size_t index;
  };
  void remove_slot(const Slot& slot);

  std::map<BucketKey, Bucket> buckets_;
  std::unordered_map<int64_t, Slot> slots_;
};

// The live index of a store. Loads every entry when created; before each query it asks the
// store for PRAGMA data_version (about a microsecond) and, when another connection or this
// store committed, applies just the changed and deleted entries. Thread-safe; the store
// must outlive it.
class KbRetriever {
 public:
  static KbResult<std::unique_ptr<KbRetriever>> open(KbStore& store);

  // Refreshes, then answers as RetrievalIndex::nearest.
  KbResult<std::vector<KbMatch>> nearest(const Situation& query, int k);
  // Applies whatever was committed since the last refresh.
  KbStatus refresh();
  // Refreshes, then copies the index (KbSnapshot::freeze makes a snapshot of it).
  KbResult<RetrievalIndex> copy_index();
  size_t size() const;
  // Counts the refreshes that changed the index: equal revisions, equal content.
  uint64_t revision() const;

 private:
  explicit KbRetriever(KbStore& store) : store_(store) {}
  KbStatus refresh_locked();

  KbStore& store_;
  mutable std::mutex mu_;
  RetrievalIndex index_;
  int64_t seen_change_seq_ = 0;
  int64_t seen_data_version_ = -1;
  uint64_t seen_local_commits_ = 0;
  uint64_t revision_ = 0;
};

}  // namespace cogddn::core
