// Brute-force top-k over weighted situation features, and the store-backed live index.
#include "core/kb/retrieval.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/kb/store.h"

namespace cogddn::core {

namespace {

// Entries scored per pass: their partial distances stay in L1 while the feature columns
// are streamed. Columns are padded to whole blocks, so the kernels below have a fixed trip
// count and GCC vectorises them at -O2 (its cheap cost model refuses remainder loops).
constexpr size_t kScanBlock = 64;
// After this many features (heaviest first) a block whose partial distances all exceed
// the current k-th best is dropped: partial sums of squares only grow as features are
// added (also in floating point), so no entry of it could still enter the top k.
constexpr size_t kPruneChecks[] = {2, 5};

inline void accumulate_block(float* __restrict partial, const float* __restrict column, float qf) {
  for (size_t j = 0; j < kScanBlock; ++j) {
    const float d = column[j] - qf;
    partial[j] += d * d;
  }
}

// True when no partial distance of the block is within `bound`.
inline bool block_exceeds(const float* __restrict partial, float bound) {
  int within = 0;
  for (size_t j = 0; j < kScanBlock; ++j) within |= partial[j] <= bound ? 1 : 0;
  return within == 0;
}

// The features a process weighs (the others are 0 in every weighted vector), heaviest
// first so that pruning happens early.
std::vector<int> weighed_features(KbProcess process) {
  std::vector<int> out;
  const SituationFeatures& w = situation_weights(process);
  for (int f = 0; f < kSituationFeatureDims; ++f)
    if (w[f] > 0) out.push_back(f);
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return w[a] > w[b]; });
  return out;
}

const std::vector<int>& weighed_features_of(KbProcess process) {
  static const std::array<std::vector<int>, kKbProcessCount> features = {
      weighed_features(KbProcess::Explore), weighed_features(KbProcess::Exploit)};
  return features[size_t(process)];
}

}  // namespace

// ---------------------------------------------------------------------------------------
// RetrievalIndex
// ---------------------------------------------------------------------------------------

void RetrievalIndex::upsert(std::shared_ptr<const KbEntry> entry) {
  const KbProcess process = entry->situation.process;
  erase(entry->id);
  BucketKey key{process, entry->situation.perception};
  Bucket& bucket = buckets_[key];
  const SituationFeatures f = weighted_situation_features(entry->situation, process);
  const size_t at = bucket.entries.size();
  for (int d = 0; d < kSituationFeatureDims; ++d) {
    std::vector<float>& column = bucket.columns[size_t(d)];
    if (at == column.size()) column.resize(column.size() + kScanBlock, 0.0f);
    column[at] = f[size_t(d)];
  }
  slots_[entry->id] = Slot{std::move(key), at};
  bucket.entries.push_back(std::move(entry));
}

void RetrievalIndex::remove_slot(const Slot& slot) {
  Bucket& bucket = buckets_.at(slot.bucket);
  const size_t last = bucket.entries.size() - 1;
  if (slot.index != last) {
    // Move the last entry into the hole; order inside a bucket carries no meaning.
    for (auto& column : bucket.columns) column[slot.index] = column[last];
    bucket.entries[slot.index] = std::move(bucket.entries[last]);
    slots_[bucket.entries[slot.index]->id].index = slot.index;
  }
  bucket.entries.pop_back();
  for (auto& column : bucket.columns) {
    column[last] = 0.0f;
    if (last % kScanBlock == 0) column.resize(last);
  }
  if (bucket.entries.empty()) buckets_.erase(slot.bucket);
}

bool RetrievalIndex::erase(int64_t id) {
  auto it = slots_.find(id);
  if (it == slots_.end()) return false;
  const Slot slot = std::move(it->second);
  slots_.erase(it);
  remove_slot(slot);
  return true;
}

size_t RetrievalIndex::size(KbProcess process) const {
  size_t n = 0;
  for (const auto& [key, bucket] : buckets_)
    if (key.first == process) n += bucket.entries.size();
  return n;
}

std::vector<KbMatch> RetrievalIndex::nearest(const Situation& query, int k) const {
  const KbProcess process = query.process;
  if (k <= 0) return {};
  std::vector<const Bucket*> scanned;
  size_t n_all = 0;
  for (const auto& [key, bucket] : buckets_)
    if (key.first == process &&
        (query.perception.empty() || key.second.empty() || key.second == query.perception)) {
      scanned.push_back(&bucket);
      n_all += bucket.entries.size();
    }
  const size_t keep = std::min(size_t(k), n_all);
  if (keep == 0) return {};
  const SituationFeatures q = weighted_situation_features(query, process);
  const std::vector<int>& features = weighed_features_of(process);

  // The best `keep` so far, sorted by (squared distance, id); candidates enter by insertion.
  std::vector<float> best_d(keep, std::numeric_limits<float>::infinity());
  std::vector<int64_t> best_id(keep, std::numeric_limits<int64_t>::max());
  std::vector<const std::shared_ptr<const KbEntry>*> best_entry(keep, nullptr);
  float partial[kScanBlock];
  for (const Bucket* bucket : scanned) {
    const size_t n = bucket->entries.size();
    for (size_t start = 0; start < n; start += kScanBlock) {
      const size_t m = std::min(kScanBlock, n - start);
      std::fill_n(partial, kScanBlock, 0.0f);
      bool pruned = false;
      for (size_t c = 0; c < features.size() && !pruned; ++c) {
        const int f = features[c];
        accumulate_block(partial, bucket->columns[size_t(f)].data() + start, q[size_t(f)]);
        for (size_t check : kPruneChecks)
          if (c + 1 == check && c + 1 < features.size())
            pruned = block_exceeds(partial, best_d[keep - 1]);
      }
      if (pruned) continue;
      for (size_t j = 0; j < m; ++j) {
        const float d = partial[j];
        if (d > best_d[keep - 1]) continue;
        const std::shared_ptr<const KbEntry>& entry = bucket->entries[start + j];
        const int64_t id = entry->id;
        if (d == best_d[keep - 1] && id > best_id[keep - 1]) continue;
        size_t at = keep - 1;
        while (at > 0 && (d < best_d[at - 1] || (d == best_d[at - 1] && id < best_id[at - 1]))) {
          best_d[at] = best_d[at - 1];
          best_id[at] = best_id[at - 1];
          best_entry[at] = best_entry[at - 1];
          --at;
        }
        best_d[at] = d;
        best_id[at] = id;
        best_entry[at] = &entry;
      }
    }
  }
  std::vector<KbMatch> out;
  out.reserve(keep);
  for (size_t j = 0; j < keep; ++j) out.push_back({*best_entry[j], std::sqrt(double(best_d[j]))});
  return out;
}

std::shared_ptr<const KbEntry> RetrievalIndex::find(int64_t id) const {
  auto it = slots_.find(id);
  if (it == slots_.end()) return nullptr;
  return buckets_.at(it->second.bucket).entries[it->second.index];
}

std::vector<std::shared_ptr<const KbEntry>> RetrievalIndex::entries() const {
  std::vector<std::shared_ptr<const KbEntry>> out;
  out.reserve(size());
  for (const auto& [key, b] : buckets_) out.insert(out.end(), b.entries.begin(), b.entries.end());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a->id < b->id; });
  return out;
}

// ---------------------------------------------------------------------------------------
// KbRetriever
// ---------------------------------------------------------------------------------------

KbResult<std::unique_ptr<KbRetriever>> KbRetriever::open(KbStore& store) {
  std::unique_ptr<KbRetriever> retriever(new KbRetriever(store));
  if (auto s = retriever->refresh(); !s) return s.error();
  return retriever;
}

KbStatus KbRetriever::refresh_locked() {
  // Read the change markers before the changes: a commit in between is then either in
  // this batch or flagged for the next refresh, never lost.
  auto version = store_.data_version();
  if (!version) return version.error();
  const uint64_t local = store_.local_commits();
  if (*version == seen_data_version_ && local == seen_local_commits_) return Ok{};
  auto changes = store_.changes_since(seen_change_seq_);
  if (!changes) return changes.error();
  for (int64_t id : changes->deleted) index_.erase(id);
  for (KbEntry& e : changes->upserted) index_.upsert(std::make_shared<const KbEntry>(std::move(e)));
  if (!changes->deleted.empty() || !changes->upserted.empty()) ++revision_;
  seen_change_seq_ = changes->last_change_seq;
  seen_data_version_ = *version;
  seen_local_commits_ = local;
  return Ok{};
}

KbStatus KbRetriever::refresh() {
  std::lock_guard lock(mu_);
  return refresh_locked();
}

KbResult<std::vector<KbMatch>> KbRetriever::nearest(const Situation& query, int k) {
  std::lock_guard lock(mu_);
  if (auto s = refresh_locked(); !s) return s.error();
  return index_.nearest(query, k);
}

KbResult<RetrievalIndex> KbRetriever::copy_index() {
  std::lock_guard lock(mu_);
  if (auto s = refresh_locked(); !s) return s.error();
  return index_;
}

uint64_t KbRetriever::revision() const {
  std::lock_guard lock(mu_);
  return revision_;
}

size_t KbRetriever::size() const {
  std::lock_guard lock(mu_);
  return index_.size();
}

}  // namespace cogddn::core
