// Where an agent's decisions read the knowledge base from. One rule for every caller:
//   - an evaluation reads one frozen KbSnapshot, the same for every episode of a round, so
//     results do not depend on workers, order or sharding;
//   - an interactive run (`cogddn run`, the studios, the HTTP API) reads the live store, so
//     an entry added or edited in a KB editor (this process or another) is retrieved by the
//     run's next decision.
// Either way an episode's own reflections stay in its EpisodeKb until the episode ends.
#pragma once

#include <memory>
#include <string>

#include "core/kb/snapshot.h"

namespace cogddn::core {

class KbRetriever;

class KbReader {
 public:
  // An empty knowledge base.
  KbReader() = default;
  // A frozen snapshot (evaluations and replay).
  KbReader(KbSnapshot frozen) : frozen_(std::move(frozen)) {}  // NOLINT: implicit on purpose
  // The live store behind `retriever` (interactive runs); it must stay open while used.
  static KbReader live(std::shared_ptr<KbRetriever> retriever);

  // The knowledge base as of now: the frozen snapshot, or what the store has committed.
  // A live source that cannot refresh (a locked or vanished file) keeps its last state and
  // says why in last_error().
  KbSnapshot now() const;
  bool is_live() const { return live_ != nullptr; }
  std::string last_error() const;

 private:
  struct Live;
  KbSnapshot frozen_;
  std::shared_ptr<Live> live_;
};

}  // namespace cogddn::core
