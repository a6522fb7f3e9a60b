#include "sim/env/kb_binding.h"

#include "core/kb/retrieval.h"
#include "core/kb/store.h"

namespace cogddn::sim {

KbBinding KbBinding::frozen(core::KbSnapshot snapshot) {
  KbBinding b;
  b.reader = core::KbReader(std::move(snapshot));
  return b;
}

KbBinding KbBinding::live(std::shared_ptr<core::KbStore> store,
                          std::shared_ptr<core::KbRetriever> retriever, KbWriteReport report) {
  KbBinding b;
  b.reader = core::KbReader::live(std::move(retriever));
  if (store)
    b.sink = [store = std::move(store),
              report = std::move(report)](std::vector<core::KbEntry> entries) {
      auto ids = store->insert_batch(entries);
      if (report) report(ids);
    };
  return b;
}

}  // namespace cogddn::sim
