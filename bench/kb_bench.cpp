// Knowledge-base speed at 100K entries (DESIGN.md goals: top-8 retrieval < 1 ms, a durable
// insert < 2 ms). The store lives in a temporary file on the local disk (/tmp), in WAL mode
// with synchronous=NORMAL, as in production; entries carry D and R texts of realistic length.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "core/common/rng.h"
#include "core/kb/retrieval.h"
#include "core/kb/snapshot.h"
#include "core/kb/store.h"

namespace {

using namespace cogddn::core;

constexpr int kEntries = 100000;

KbEntry random_entry(Rng& rng, KbProcess process) {
  KbEntry e;
  e.source = KbSource::Expert;
  e.demand = "I would like something to drink while I read";
  Situation& s = e.situation;
  s.process = process;
  if (process == KbProcess::Exploit) {
    s.target_categories = {"Mug"};
    s.target_bearing_deg = rng.uniform(-60, 60);
    s.target_distance_m = rng.uniform(0.3, 6.0);
    e.target_position_m = Vec3{rng.uniform(-2, 2), -0.7, rng.uniform(0.3, 6)};
  }
  for (float& f : s.free_ahead_m) f = float(rng.uniform(0, 5));
  s.obstacle_flag = rng.uniform() < 0.1;
  s.horizon_deg = int(rng.below(3)) * 30 - 30;
  e.frame_path = "frames/" + std::to_string(rng.below(1000000)) + ".png";
  e.description =
      "A living room with a sofa on the left and a low table ahead; the mug stands on the "
      "table about two metres away, and the floor between is clear except for a rug.";
  e.reasoning =
      "The target is slightly to the right and within the field of view; the free space "
      "ahead is wide enough, so moving ahead keeps it in view and shortens the path.";
  e.decision = {Action::MoveAhead};
  e.tags = {"expert"};
  e.episode_id = "expert/" + std::to_string(rng.below(72000));
  e.step = int(rng.below(100));
  return e;
}

// One 100K-entry store shared by the read benchmarks, and a copy of it that the write
// benchmarks grow (so reads always see exactly 100K entries); removed at exit.
struct SharedStore {
  std::string dir;
  std::unique_ptr<KbStore> store;
  std::unique_ptr<KbStore> writes;
  SharedStore() {
    std::string pattern = "/tmp/cogddn_kb_bench_XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    dir = pattern;
    auto opened = KbStore::open(dir + "/kb.sqlite");
    if (!opened) throw std::runtime_error(opened.error().message());
    store = std::move(opened).value();
    Rng rng(2025);
    std::vector<KbEntry> batch;
    for (int i = 0; i < kEntries; ++i) {
      // Mostly exploit entries, as an expert knowledge base is.
      batch.push_back(random_entry(rng, i % 10 ? KbProcess::Exploit : KbProcess::Explore));
      if (batch.size() == 5000) {
        if (!store->insert_batch(batch)) throw std::runtime_error("batch insert failed");
        batch.clear();
      }
    }
    store.reset();  // the last connection checkpoints the WAL into the file, so a copy is whole
    std::filesystem::copy_file(dir + "/kb.sqlite", dir + "/writes.sqlite");
    store = std::move(KbStore::open(dir + "/kb.sqlite")).value();
    writes = std::move(KbStore::open(dir + "/writes.sqlite")).value();
  }
  ~SharedStore() {
    store.reset();
    writes.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

SharedStore& shared_store() {
  static SharedStore shared;
  return shared;
}

std::vector<Situation> queries(KbProcess process, int n) {
  Rng rng(99);
  std::vector<Situation> out;
  for (int i = 0; i < n; ++i) out.push_back(random_entry(rng, process).situation);
  return out;
}

// Worst case for the scan: all 100K entries in the queried bucket.
void BM_Top8_Index100K_OneBucket(benchmark::State& state) {
  Rng rng(5);
  RetrievalIndex index;
  for (int i = 0; i < kEntries; ++i) {
    KbEntry e = random_entry(rng, KbProcess::Exploit);
    e.id = i + 1;
    index.upsert(std::make_shared<const KbEntry>(std::move(e)));
  }
  const auto qs = queries(KbProcess::Exploit, 256);
  size_t q = 0;
  for (auto _ : state) {
    auto matches = index.nearest(qs[q++ % qs.size()], 8);
    benchmark::DoNotOptimize(matches.data());
  }
}
BENCHMARK(BM_Top8_Index100K_OneBucket)->Unit(benchmark::kMicrosecond);

// The live path the studio and the HTTP API use: data_version check, then the scan
// (90K exploit entries in the bucket).
void BM_Top8_Retriever100K(benchmark::State& state) {
  auto retriever = KbRetriever::open(*shared_store().store);
  if (!retriever) {
    state.SkipWithError(retriever.error().message().c_str());
    return;
  }
  const auto qs = queries(KbProcess::Exploit, 256);
  size_t q = 0;
  for (auto _ : state) {
    auto matches = (*retriever)->nearest(qs[q++ % qs.size()], 8);
    benchmark::DoNotOptimize(matches->data());
  }
}
BENCHMARK(BM_Top8_Retriever100K)->Unit(benchmark::kMicrosecond);

// A frozen snapshot, as evaluation workers read it.
void BM_Top8_Snapshot100K(benchmark::State& state) {
  auto snapshot = KbSnapshot::load(*shared_store().store);
  if (!snapshot) {
    state.SkipWithError(snapshot.error().message().c_str());
    return;
  }
  const auto qs = queries(KbProcess::Exploit, 256);
  size_t q = 0;
  for (auto _ : state) {
    auto matches = snapshot->nearest(qs[q++ % qs.size()], 8);
    benchmark::DoNotOptimize(matches.data());
  }
}
BENCHMARK(BM_Top8_Snapshot100K)->Unit(benchmark::kMicrosecond);

// One entry per transaction into the 100K file; durable when insert returns.
void BM_DurableInsert_100K(benchmark::State& state) {
  KbStore& store = *shared_store().writes;
  Rng rng(17);
  const KbEntry e = random_entry(rng, KbProcess::Exploit);
  for (auto _ : state) {
    auto stored = store.insert(e);
    if (!stored) state.SkipWithError(stored.error().message().c_str());
  }
}
BENCHMARK(BM_DurableInsert_100K)->Unit(benchmark::kMicrosecond);

// An update with an expected revision (the HTTP PATCH path).
void BM_UpdateWithRevision_100K(benchmark::State& state) {
  KbStore& store = *shared_store().writes;
  KbEntry e = *store.get(kEntries / 2);
  for (auto _ : state) {
    e.reasoning.back() = e.reasoning.back() == '.' ? '!' : '.';
    auto updated = store.update(e, e.revision);
    if (!updated) {
      state.SkipWithError(updated.error().message().c_str());
      break;
    }
    e.revision = updated->revision;
  }
}
BENCHMARK(BM_UpdateWithRevision_100K)->Unit(benchmark::kMicrosecond);

// Batches of 1000 entries in one transaction each (an evaluation's merge, kb build).
void BM_BatchInsert1000(benchmark::State& state) {
  KbStore& store = *shared_store().writes;
  Rng rng(23);
  std::vector<KbEntry> batch;
  for (int i = 0; i < 1000; ++i) batch.push_back(random_entry(rng, KbProcess::Exploit));
  for (auto _ : state) {
    auto ids = store.insert_batch(batch);
    if (!ids) state.SkipWithError(ids.error().message().c_str());
  }
  state.SetItemsProcessed(state.iterations() * int64_t(batch.size()));
}
BENCHMARK(BM_BatchInsert1000)->Unit(benchmark::kMillisecond);

// Loading every entry into a new index (start-up, and a snapshot without a live index).
void BM_LoadSnapshot100K(benchmark::State& state) {
  KbStore& store = *shared_store().store;
  for (auto _ : state) {
    auto snapshot = KbSnapshot::load(store);
    benchmark::DoNotOptimize(snapshot->size());
  }
}
BENCHMARK(BM_LoadSnapshot100K)->Unit(benchmark::kMillisecond)->Iterations(3);

// Freezing the live index (one per evaluation or reflection round).
void BM_FreezeSnapshot100K(benchmark::State& state) {
  auto retriever = KbRetriever::open(*shared_store().store);
  for (auto _ : state) {
    auto snapshot = KbSnapshot::freeze(**retriever);
    benchmark::DoNotOptimize(snapshot->size());
  }
}
BENCHMARK(BM_FreezeSnapshot100K)->Unit(benchmark::kMillisecond);

// One page of 50 with a category filter and the total (the studio's KB table).
void BM_ListFilteredPage_100K(benchmark::State& state) {
  KbStore& store = *shared_store().store;
  KbQuery q;
  q.category = "Mug";
  q.page = 20;
  for (auto _ : state) {
    auto page = store.list(q);
    benchmark::DoNotOptimize(page->total);
  }
}
BENCHMARK(BM_ListFilteredPage_100K)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
