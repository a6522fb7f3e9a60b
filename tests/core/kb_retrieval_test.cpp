// Situation features and retrieval: exact top-k against brute force, the live index
// following other connections and processes, frozen snapshots, episode-local writes and
// the merge in episode order.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <thread>

#include "core/kb/kb_use.h"
#include "core/kb/retrieval.h"
#include "core/kb/snapshot.h"
#include "core/kb/store.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::core {
namespace {

using test::random_kb_entry;
using test::sample_kb_entry;
using test::TempDir;

std::unique_ptr<KbStore> open_store(const std::string& path) {
  auto store = KbStore::open(path);
  if (!store) throw std::runtime_error(store.error().message());
  return std::move(store).value();
}

Situation exploit_at(double bearing_deg, double distance_m) {
  Situation s = sample_kb_entry().situation;
  s.target_bearing_deg = bearing_deg;
  s.target_distance_m = distance_m;
  return s;
}

std::vector<int64_t> ids_of(const std::vector<KbMatch>& matches) {
  std::vector<int64_t> out;
  for (const KbMatch& m : matches) out.push_back(m.entry->id);
  return out;
}

// ---------------------------------------------------------------------------------------
// Features and distance
// ---------------------------------------------------------------------------------------

TEST(Situation, FeaturesFollowTheDocumentedLayout) {
  Situation s = exploit_at(-45, 3.5);
  s.free_ahead_m[0] = 7.0f;  // beyond the 5 m cap
  s.free_ahead_m[8] = 2.5f;
  s.obstacle_flag = true;
  s.horizon_deg = 60;
  const SituationFeatures f = situation_features(s);
  EXPECT_FLOAT_EQ(f[0], -1.5f);  // per 30 deg
  EXPECT_FLOAT_EQ(f[1], 3.5f);   // per metre
  EXPECT_FLOAT_EQ(f[2], 1.0f);   // capped, per 5 m
  EXPECT_FLOAT_EQ(f[10], 0.5f);
  EXPECT_FLOAT_EQ(f[11], 1.0f);
  EXPECT_FLOAT_EQ(f[12], 2.0f);
}

TEST(Situation, DifferentProcessesAreNeverNear) {
  Situation a = exploit_at(0, 1);
  Situation b = a;
  b.process = KbProcess::Explore;
  EXPECT_TRUE(std::isinf(situation_distance(a, b)));
  EXPECT_EQ(situation_distance(a, a), 0.0);
}

TEST(Situation, ExploitIsRankedByTargetExploreByFreeSpace) {
  const Situation base = exploit_at(0, 2);
  Situation turned = base;
  turned.target_bearing_deg = 30;  // one rotation step
  Situation other_room = base;
  for (float& f : other_room.free_ahead_m) f = 5.0f - f;  // a very different free-space profile
  EXPECT_NEAR(situation_distance(base, turned), 1.0, 1e-6);
  EXPECT_LT(situation_distance(base, other_room), situation_distance(base, turned));

  Situation explore = base;
  explore.process = KbProcess::Explore;
  explore.target_categories.clear();
  Situation explore_bearing = explore;
  explore_bearing.target_bearing_deg = 90;  // carries no weight when exploring
  Situation explore_room = explore;
  explore_room.free_ahead_m = other_room.free_ahead_m;
  EXPECT_EQ(situation_distance(explore, explore_bearing), 0.0);
  // The same free-space change weighs sqrt(0.5 / 0.05) = 3.16 times more when exploring.
  EXPECT_NEAR(situation_distance(explore, explore_room),
              std::sqrt(10.0) * situation_distance(base, other_room), 1e-5);
}

// ---------------------------------------------------------------------------------------
// RetrievalIndex
// ---------------------------------------------------------------------------------------

// Brute force over a list with situation_distance; checks that `got` is a correct top-k
// (same k-th distance, every returned entry within it, nearest first).
void expect_exact_top_k(const std::vector<std::shared_ptr<const KbEntry>>& all,
                        const Situation& query, int k, const std::vector<KbMatch>& got) {
  std::vector<double> dists;
  for (const auto& e : all) {
    const double d = situation_distance(e->situation, query);
    if (std::isfinite(d)) dists.push_back(d);
  }
  std::sort(dists.begin(), dists.end());
  const size_t want = std::min(size_t(k), dists.size());
  ASSERT_EQ(got.size(), want);
  for (size_t i = 0; i < want; ++i) {
    EXPECT_NEAR(got[i].distance, dists[i], 1e-4) << "rank " << i;
    EXPECT_NEAR(situation_distance(got[i].entry->situation, query), got[i].distance, 1e-4);
    EXPECT_EQ(got[i].entry->situation.process, query.process);
  }
}

TEST(RetrievalIndex, MatchesBruteForceOnRandomData) {
  Rng rng(7);
  RetrievalIndex index;
  std::vector<std::shared_ptr<const KbEntry>> all;
  for (int i = 0; i < 3000; ++i) {
    KbEntry e = random_kb_entry(rng, i % 3 ? KbProcess::Exploit : KbProcess::Explore);
    e.id = i + 1;
    auto ptr = std::make_shared<const KbEntry>(e);
    index.upsert(ptr);
    all.push_back(ptr);
  }
  EXPECT_EQ(index.size(KbProcess::Explore), 1000u);
  for (int q = 0; q < 60; ++q) {
    const Situation query =
        random_kb_entry(rng, q % 2 ? KbProcess::Exploit : KbProcess::Explore).situation;
    const int k = q % 10 == 0 ? 150 : 8;  // also more than one scan block of answers
    expect_exact_top_k(all, query, k, index.nearest(query, k));
  }
}

TEST(RetrievalIndex, StaysExactUnderEraseAndReplace) {
  Rng rng(11);
  RetrievalIndex index;
  std::map<int64_t, std::shared_ptr<const KbEntry>> live;
  for (int i = 0; i < 800; ++i) {
    KbEntry e = random_kb_entry(rng, KbProcess::Exploit);
    e.id = i + 1;
    live[e.id] = std::make_shared<const KbEntry>(e);
    index.upsert(live[e.id]);
  }
  for (int op = 0; op < 600; ++op) {
    const int64_t id = int64_t(rng.below(800)) + 1;
    if (op % 3 == 0) {
      EXPECT_EQ(index.erase(id), live.erase(id) == 1);
    } else {
      // Replacing may move an entry to the other process's bucket.
      KbEntry e = random_kb_entry(rng, op % 2 ? KbProcess::Exploit : KbProcess::Explore);
      e.id = id;
      live[id] = std::make_shared<const KbEntry>(e);
      index.upsert(live[id]);
    }
  }
  EXPECT_EQ(index.size(), live.size());
  std::vector<std::shared_ptr<const KbEntry>> all;
  for (const auto& [id, e] : live) all.push_back(e);
  for (int q = 0; q < 30; ++q) {
    const Situation query =
        random_kb_entry(rng, q % 2 ? KbProcess::Exploit : KbProcess::Explore).situation;
    expect_exact_top_k(all, query, 5, index.nearest(query, 5));
  }
  for (const auto& [id, e] : live) ASSERT_EQ(index.find(id), e);
}

TEST(RetrievalIndex, TiesGoToTheSmallerIdWhateverTheInsertionOrder) {
  RetrievalIndex index;
  for (int64_t id : {5, 3, 9, 1}) {
    KbEntry e = sample_kb_entry();
    e.id = id;
    index.upsert(std::make_shared<const KbEntry>(e));
  }
  EXPECT_EQ(ids_of(index.nearest(sample_kb_entry().situation, 3)), (std::vector<int64_t>{1, 3, 5}));
  EXPECT_TRUE(index.nearest(sample_kb_entry().situation, 0).empty());
}

TEST(RetrievalIndex, AnswersOnlyWithEntriesOfTheQuerysPerception) {
  RetrievalIndex index;
  const auto add = [&](int64_t id, const char* perception, double bearing) {
    KbEntry e = sample_kb_entry();
    e.id = id;
    e.situation.perception = perception;
    e.situation.target_bearing_deg = bearing;
    index.upsert(std::make_shared<const KbEntry>(e));
  };
  add(1, "RGB", 0);
  add(2, "RGB-D + exact ids", 1);  // nearer to the query than 1 and 3, but perceived otherwise
  add(3, "", 30);                  // a person's entry: answers every perception
  add(4, "RGB-D", 2);
  Situation q = sample_kb_entry().situation;
  q.target_bearing_deg = 1;
  q.perception = "RGB";
  EXPECT_EQ(ids_of(index.nearest(q, 5)), (std::vector<int64_t>{1, 3}));
  q.perception = "RGB-D + exact ids";
  EXPECT_EQ(ids_of(index.nearest(q, 5)), (std::vector<int64_t>{2, 3}));
  q.perception = "";  // a query that states none sees everything, nearest first
  EXPECT_EQ(ids_of(index.nearest(q, 5)), (std::vector<int64_t>{2, 1, 4, 3}));
  EXPECT_EQ(index.size(sample_kb_entry().situation.process), 4u);
  // Moving an entry to another perception moves it out of the first one's answers.
  add(1, "RGB-D", 0);
  q.perception = "RGB";
  EXPECT_EQ(ids_of(index.nearest(q, 5)), (std::vector<int64_t>{3}));
  EXPECT_TRUE(index.erase(3));
  EXPECT_TRUE(index.nearest(q, 5).empty());
  EXPECT_EQ(index.entries().size(), 3u);
}

// ---------------------------------------------------------------------------------------
// KbRetriever: the live index follows the file
// ---------------------------------------------------------------------------------------

TEST(KbRetriever, FollowsItsOwnStoreAndAnotherConnection) {
  TempDir dir;
  const std::string path = dir.file("kb.sqlite");
  auto store = open_store(path);
  const int64_t far = store->insert(KbEntry(sample_kb_entry()))->id;
  auto retriever = KbRetriever::open(*store);
  ASSERT_TRUE(retriever) << retriever.error().message();
  const Situation query = exploit_at(-40, 1.0);

  // A write through the same store (data_version does not change for it).
  KbEntry near = sample_kb_entry();
  near.situation = exploit_at(-40, 1.0);
  const int64_t near_id = store->insert(near)->id;
  EXPECT_EQ(ids_of(*(*retriever)->nearest(query, 1)), std::vector<int64_t>{near_id});

  // Writes through another connection to the file: an update that moves `far` closest,
  // then a delete.
  auto other = open_store(path);
  KbEntry moved = *other->get(far);
  moved.situation = exploit_at(-40, 1.0);
  moved.reasoning = "moved by the other connection";
  ASSERT_TRUE(other->update(moved, 1));
  ASSERT_TRUE(other->remove(near_id, std::nullopt));
  auto matches = (*retriever)->nearest(query, 2);
  ASSERT_TRUE(matches);
  ASSERT_EQ(matches->size(), 1u);
  EXPECT_EQ((*matches)[0].entry->id, far);
  EXPECT_EQ((*matches)[0].entry->reasoning, "moved by the other connection");
  EXPECT_EQ((*matches)[0].entry->revision, 2);
}

TEST(KbRetriever, FollowsAnotherProcess) {
  TempDir dir;
  const std::string path = dir.file("kb.sqlite");
  auto store = open_store(path);
  ASSERT_TRUE(store->insert(sample_kb_entry()));
  auto retriever = KbRetriever::open(*store);
  ASSERT_TRUE(retriever);
  EXPECT_EQ((*retriever)->size(), 1u);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto own = KbStore::open(path);
    if (!own) _exit(2);
    KbEntry e = sample_kb_entry();
    e.situation = exploit_at(50, 4.0);
    e.description = "from the child";
    _exit((*own)->insert(e) ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_EQ(WEXITSTATUS(status), 0);

  auto matches = (*retriever)->nearest(exploit_at(50, 4.0), 1);
  ASSERT_TRUE(matches);
  ASSERT_EQ(matches->size(), 1u);
  EXPECT_EQ((*matches)[0].entry->description, "from the child");
  EXPECT_EQ((*retriever)->size(), 2u);
}

// ---------------------------------------------------------------------------------------
// Snapshots, episode-local writes and the merge
// ---------------------------------------------------------------------------------------

TEST(KbSnapshot, LaterWritesNeverShowUpInIt) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  const KbEntry kept = *store->insert(sample_kb_entry());
  auto retriever = KbRetriever::open(*store);
  ASSERT_TRUE(retriever);
  auto snapshot = KbSnapshot::freeze(**retriever);
  ASSERT_TRUE(snapshot);
  auto loaded = KbSnapshot::load(*store);
  ASSERT_TRUE(loaded);

  KbEntry edited = kept;
  edited.reasoning = "edited after the snapshot";
  ASSERT_TRUE(store->update(edited, 1));
  KbEntry added = sample_kb_entry();
  added.situation = exploit_at(-30, 0.8);
  const int64_t added_id = store->insert(added)->id;

  for (const KbSnapshot* s : {&*snapshot, &*loaded}) {
    EXPECT_EQ(s->size(), 1u);
    auto m = s->nearest(exploit_at(-30, 0.8), 5);
    ASSERT_EQ(m.size(), 1u);
    EXPECT_EQ(m[0].entry->id, kept.id);
    EXPECT_EQ(m[0].entry->reasoning, kept.reasoning);
    EXPECT_EQ(m[0].entry->revision, 1);
    EXPECT_EQ(s->find(added_id), nullptr);
  }
  // The live index has moved on.
  EXPECT_EQ((*(*retriever)->nearest(exploit_at(-30, 0.8), 1))[0].entry->id, added_id);
}

TEST(KbSnapshot, ManyThreadsReadOneSnapshot) {
  Rng rng(3);
  RetrievalIndex index;
  for (int i = 0; i < 2000; ++i) {
    KbEntry e = random_kb_entry(rng, KbProcess::Exploit);
    e.id = i + 1;
    index.upsert(std::make_shared<const KbEntry>(e));
  }
  std::vector<Situation> queries;
  std::vector<std::vector<int64_t>> expected;
  for (int q = 0; q < 50; ++q) {
    queries.push_back(random_kb_entry(rng, KbProcess::Exploit).situation);
    expected.push_back(ids_of(index.nearest(queries.back(), 8)));
  }
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  std::vector<KbEntry> rows;
  for (const auto& e : index.entries()) rows.push_back(*e);
  ASSERT_TRUE(store->insert_batch(rows));
  auto snapshot = KbSnapshot::load(*store);
  ASSERT_TRUE(snapshot);

  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 20; ++round)
        for (size_t q = 0; q < queries.size(); ++q)
          if (ids_of(snapshot->nearest(queries[q], 8)) != expected[q]) mismatches[size_t(t)]++;
    });
  }
  for (auto& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

TEST(KbSnapshot, FingerprintFollowsContentNotTimestamps) {
  TempDir dir;
  auto a = open_store(dir.file("a.sqlite"));
  auto b = open_store(dir.file("b.sqlite"));
  KbEntry e = sample_kb_entry();
  e.created_ms = 1700000000000;
  ASSERT_TRUE(a->insert(e));
  e.created_ms = 1800000000000;
  ASSERT_TRUE(b->insert(e));
  const std::string fa = KbSnapshot::load(*a)->fingerprint();
  EXPECT_EQ(fa.size(), 16u);
  EXPECT_EQ(fa, KbSnapshot::load(*b)->fingerprint());
  KbEntry edit = *b->get(1);
  edit.reasoning += ".";
  ASSERT_TRUE(b->update(edit, 1));
  EXPECT_NE(fa, KbSnapshot::load(*b)->fingerprint());
  EXPECT_NE(fa, KbSnapshot().fingerprint());
}

TEST(EpisodeKb, SeesItsOwnWritesButNoOtherEpisodes) {
  KbEntry base = sample_kb_entry();
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  ASSERT_TRUE(store->insert(base));
  const KbSnapshot snapshot = *KbSnapshot::load(*store);

  EpisodeKb episode_a(snapshot), episode_b(snapshot);
  KbEntry corrected = sample_kb_entry();
  corrected.source = KbSource::Reflection;
  corrected.situation = exploit_at(-35, 0.9);
  auto local_id = episode_a.add(corrected);
  ASSERT_TRUE(local_id);
  EXPECT_EQ(*local_id, -1);
  EXPECT_EQ(ids_of(episode_a.nearest(exploit_at(-35, 0.9), 2)), (std::vector<int64_t>{-1, 1}));
  EXPECT_EQ(ids_of(episode_b.nearest(exploit_at(-35, 0.9), 2)), (std::vector<int64_t>{1}));
  EXPECT_EQ(snapshot.size(), 1u);

  KbEntry invalid = corrected;
  invalid.decision.clear();
  EXPECT_EQ(episode_a.add(invalid).error().kind, KbErrorKind::Invalid);
  EXPECT_EQ(episode_a.written().size(), 1u);
}

TEST(MergeEpisodeWrites, InsertsInEpisodeOrderWhateverTheCompletionOrder) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  auto entry_of = [](int episode, int k) {
    KbEntry e = sample_kb_entry();
    e.source = KbSource::Reflection;
    e.episode_id = "ep" + std::to_string(episode);
    e.step = k;
    e.id = -(k + 1);  // local ids are ignored
    return e;
  };
  // Workers finished in the order 2, 0, 3, 1 (episode 3 wrote nothing).
  std::vector<EpisodeWrites> done;
  done.push_back({2, {entry_of(2, 0), entry_of(2, 1)}});
  done.push_back({0, {entry_of(0, 0)}});
  done.push_back({3, {}});
  done.push_back({1, {entry_of(1, 0), entry_of(1, 1), entry_of(1, 2)}});
  auto ids = merge_episode_writes(*store, done);
  ASSERT_TRUE(ids) << ids.error().message();
  ASSERT_EQ(ids->size(), 6u);
  std::vector<std::pair<std::string, int>> order;
  for (int64_t id : *ids) {
    auto e = store->get(id);
    order.emplace_back(e->episode_id, e->step);
  }
  EXPECT_EQ(order, (std::vector<std::pair<std::string, int>>{
                       {"ep0", 0}, {"ep1", 0}, {"ep1", 1}, {"ep1", 2}, {"ep2", 0}, {"ep2", 1}}));
  EXPECT_TRUE(std::is_sorted(ids->begin(), ids->end()));

  auto twice = merge_episode_writes(*store, {{4, {entry_of(4, 0)}}, {4, {entry_of(4, 1)}}});
  ASSERT_FALSE(twice);
  EXPECT_EQ(twice.error().kind, KbErrorKind::Invalid);
  EXPECT_EQ(*store->count(), 6);
}

TEST(KbUse, ParsesAndGatesProcesses) {
  EXPECT_EQ(parse_kb_use("exploit"), KbUse::Exploit);
  EXPECT_EQ(parse_kb_use("everything"), std::nullopt);
  EXPECT_TRUE(kb_use_allows(KbUse::Exploit, KbProcess::Exploit));
  EXPECT_FALSE(kb_use_allows(KbUse::Exploit, KbProcess::Explore));
  EXPECT_TRUE(kb_use_allows(KbUse::All, KbProcess::Explore));
  EXPECT_FALSE(kb_use_allows(KbUse::None, KbProcess::Exploit));
}

}  // namespace
}  // namespace cogddn::core
