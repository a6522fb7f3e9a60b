// Frozen snapshots, episode-local writes and the ordered merge.
#include "core/kb/snapshot.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <mutex>

#include "core/kb/store.h"

namespace cogddn::core {

namespace {

// FNV-1a, 64 bit: stable across machines and library versions, unlike std::hash.
class Fnv1a {
 public:
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ull;
    }
  }
  void u64(uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  // Length-prefixed, so ("ab", "c") and ("a", "bc") differ.
  void str(std::string_view s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;
};

void hash_entry(Fnv1a& h, const KbEntry& e) {
  h.u64(uint64_t(e.id));
  h.str(kb_source_name(e.source));
  h.str(e.demand);
  const Situation& s = e.situation;
  h.str(kb_process_name(s.process));
  h.u64(s.target_categories.size());
  for (const std::string& c : s.target_categories) h.str(c);
  h.f64(s.target_bearing_deg);
  h.f64(s.target_distance_m);
  for (float f : s.free_ahead_m) h.f64(f);
  h.u64(s.obstacle_flag ? 1 : 0);
  h.u64(uint64_t(int64_t(s.horizon_deg)));
  if (!s.perception.empty()) h.str(s.perception);  // so earlier fingerprints stay
  h.u64(e.target_position_m ? 1 : 0);
  if (e.target_position_m) {
    h.f64(e.target_position_m->x);
    h.f64(e.target_position_m->y);
    h.f64(e.target_position_m->z);
  }
  h.str(e.frame_path);
  h.str(e.description);
  h.str(e.reasoning);
  h.u64(e.decision.size());
  for (Action a : e.decision) h.str(action_name(a));
  h.u64(e.done_box ? 1 : 0);
  if (e.done_box) {
    for (int v : {e.done_box->x0, e.done_box->y0, e.done_box->x1, e.done_box->y1})
      h.u64(uint64_t(int64_t(v)));
  }
  h.u64(e.tags.size());
  for (const std::string& t : e.tags) h.str(t);
  h.str(e.episode_id);
  h.u64(uint64_t(int64_t(e.step)));
}

// Merges two nearest-first lists into the k best by (distance, id).
std::vector<KbMatch> merge_matches(std::vector<KbMatch> a, const std::vector<KbMatch>& b, int k) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end(), [](const KbMatch& x, const KbMatch& y) {
    if (x.distance != y.distance) return x.distance < y.distance;
    return x.entry->id < y.entry->id;
  });
  if (a.size() > size_t(std::max(k, 0))) a.resize(size_t(std::max(k, 0)));
  return a;
}

}  // namespace

struct KbSnapshot::Frozen {
  RetrievalIndex index;
  mutable std::once_flag fingerprint_once;
  mutable std::string fingerprint;
  mutable std::once_flag stops_once;
  mutable StopCalibration stops;
  mutable std::once_flag context_once;
  mutable ContextPrior context;
  mutable std::once_flag holders_once;
  mutable HolderLessons holders;
};

KbSnapshot::KbSnapshot() : KbSnapshot(RetrievalIndex{}) {}

KbSnapshot::KbSnapshot(RetrievalIndex index) {
  auto frozen = std::make_shared<Frozen>();
  frozen->index = std::move(index);
  index_ = &frozen->index;
  frozen_ = std::move(frozen);
}

KbResult<KbSnapshot> KbSnapshot::freeze(KbRetriever& retriever) {
  auto index = retriever.copy_index();
  if (!index) return index.error();
  return KbSnapshot(std::move(index).value());
}

KbResult<KbSnapshot> KbSnapshot::load(const KbStore& store) {
  auto all = store.changes_since(0);
  if (!all) return all.error();
  RetrievalIndex index;
  for (KbEntry& e : all->upserted) index.upsert(std::make_shared<const KbEntry>(std::move(e)));
  return KbSnapshot(std::move(index));
}

const StopCalibration& KbSnapshot::stops() const {
  std::call_once(frozen_->stops_once,
                 [this] { frozen_->stops = StopCalibration(frozen_->index.entries()); });
  return frozen_->stops;
}

const ContextPrior& KbSnapshot::context() const {
  std::call_once(frozen_->context_once,
                 [this] { frozen_->context = ContextPrior(frozen_->index.entries()); });
  return frozen_->context;
}

const HolderLessons& KbSnapshot::holders() const {
  std::call_once(frozen_->holders_once,
                 [this] { frozen_->holders = HolderLessons(frozen_->index.entries()); });
  return frozen_->holders;
}

std::string KbSnapshot::fingerprint() const {
  std::call_once(frozen_->fingerprint_once, [this] {
    Fnv1a h;
    for (const auto& e : frozen_->index.entries()) hash_entry(h, *e);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value()));
    frozen_->fingerprint = hex;
  });
  return frozen_->fingerprint;
}

std::vector<KbMatch> EpisodeKb::nearest(const Situation& query, int k) const {
  if (local_.size() == 0) return snapshot_.nearest(query, k);
  return merge_matches(snapshot_.nearest(query, k), local_.nearest(query, k), k);
}

KbResult<int64_t> EpisodeKb::add(KbEntry entry) {
  if (auto valid = validate_kb_entry(entry); !valid)
    return kb_error(KbErrorKind::Invalid, valid.error());
  entry.id = -int64_t(written_.size()) - 1;
  entry.revision = 0;
  local_.upsert(std::make_shared<const KbEntry>(entry));
  written_.push_back(std::move(entry));
  return written_.back().id;
}

KbResult<std::vector<int64_t>> merge_episode_writes(KbStore& store,
                                                    std::vector<EpisodeWrites> writes) {
  std::stable_sort(writes.begin(), writes.end(),
                   [](const EpisodeWrites& a, const EpisodeWrites& b) {
                     return a.episode_index < b.episode_index;
                   });
  for (size_t i = 1; i < writes.size(); ++i) {
    if (writes[i].episode_index == writes[i - 1].episode_index)
      return KbError{KbErrorKind::Invalid, "merge",
                     "episode index " + std::to_string(writes[i].episode_index) + " appears twice",
                     0};
  }
  std::vector<KbEntry> ordered;
  for (EpisodeWrites& w : writes)
    for (KbEntry& e : w.entries) ordered.push_back(std::move(e));
  return store.insert_batch(ordered);
}

}  // namespace cogddn::core
