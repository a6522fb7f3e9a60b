#include "core/kb/kb_reader.h"

#include <mutex>

#include "core/kb/retrieval.h"

namespace cogddn::core {

struct KbReader::Live {
  std::shared_ptr<KbRetriever> retriever;
  std::mutex mu;  // guards the fields below
  KbSnapshot snapshot;
  uint64_t frozen_revision = 0;
  bool frozen_once = false;
  std::string error;
};

KbReader KbReader::live(std::shared_ptr<KbRetriever> retriever) {
  KbReader s;
  if (!retriever) return s;
  s.live_ = std::make_shared<Live>();
  s.live_->retriever = std::move(retriever);
  return s;
}

KbSnapshot KbReader::now() const {
  if (!live_) return frozen_;
  std::lock_guard lock(live_->mu);
  Live& l = *live_;
  if (auto st = l.retriever->refresh(); !st) {
    l.error = st.error().message();
    return l.snapshot;
  }
  // Freezing copies the index: only when the store changed since the last copy.
  if (!l.frozen_once || l.retriever->revision() != l.frozen_revision) {
    const uint64_t revision = l.retriever->revision();
    auto snap = KbSnapshot::freeze(*l.retriever);
    if (!snap) {
      l.error = snap.error().message();
      return l.snapshot;
    }
    l.snapshot = std::move(snap).value();
    l.frozen_revision = revision;
    l.frozen_once = true;
  }
  l.error.clear();
  return l.snapshot;
}

std::string KbReader::last_error() const {
  if (!live_) return "";
  std::lock_guard lock(live_->mu);
  return live_->error;
}

}  // namespace cogddn::core
