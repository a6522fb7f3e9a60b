// The knowledge-base store: CRUD, revisions and conflicts (also across processes), filters
// and paging, bad files, schema migrations, entry JSON and patches.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <thread>

#include "core/kb/entry_json.h"
#include "core/kb/schema.h"
#include "core/kb/store.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::core {
namespace {

using test::sample_kb_entry;
using test::TempDir;

std::unique_ptr<KbStore> open_store(const std::string& path) {
  auto store = KbStore::open(path);
  if (!store) throw std::runtime_error(store.error().message());
  return std::move(store).value();
}

// Raw SQLite access, for checks and for files written by hand.
class RawDb {
 public:
  explicit RawDb(const std::string& path) { sqlite3_open(path.c_str(), &db_); }
  ~RawDb() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string msg = err ? err : "?";
      sqlite3_free(err);
      throw std::runtime_error(msg);
    }
  }
  std::string text(const std::string& sql) {
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
    std::string out;
    if (sqlite3_step(stmt) == SQLITE_ROW)
      out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    sqlite3_finalize(stmt);
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

// The content fields (what the store must give back unchanged).
void expect_same_content(const KbEntry& a, const KbEntry& b) {
  KbEntry x = a, y = b;
  x.id = y.id = 0;
  x.created_ms = y.created_ms = 0;
  x.updated_ms = y.updated_ms = 0;
  x.revision = y.revision = 0;
  EXPECT_EQ(x, y);
}

// ---------------------------------------------------------------------------------------
// CRUD and revisions
// ---------------------------------------------------------------------------------------

TEST(KbStore, CreatesAWalFileAtTheCurrentSchema) {
  TempDir dir;
  const std::string path = dir.file("kb.sqlite");
  { auto store = open_store(path); }
  RawDb raw(path);
  EXPECT_EQ(raw.text("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(raw.text("SELECT version FROM kb_schema"), std::to_string(kKbSchemaVersion));
}

TEST(KbStore, InsertThenGetGivesBackEveryField) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  KbEntry e = sample_kb_entry();
  e.decision = {Action::RotateRight, Action::MoveAhead, Action::Done};
  e.done_box = PixelBox{10, 20, 110, 140};
  e.situation.obstacle_flag = true;
  auto stored = store->insert(e);
  ASSERT_TRUE(stored) << stored.error().message();
  EXPECT_GT(stored->id, 0);
  EXPECT_EQ(stored->revision, 1);
  EXPECT_GT(stored->created_ms, 1600000000000);  // after 2020
  EXPECT_EQ(stored->updated_ms, stored->created_ms);

  auto got = store->get(stored->id);
  ASSERT_TRUE(got) << got.error().message();
  EXPECT_EQ(*got, *stored);
  expect_same_content(*got, e);
}

TEST(KbStore, KeepsAGivenCreationTime) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  KbEntry e = sample_kb_entry();
  e.created_ms = 1700000000123;
  auto stored = store->insert(e);
  ASSERT_TRUE(stored);
  EXPECT_EQ(store->get(stored->id)->created_ms, 1700000000123);
}

TEST(KbStore, RefusesInvalidEntriesNamingTheField) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  KbEntry no_decision = sample_kb_entry();
  no_decision.decision.clear();
  auto r1 = store->insert(no_decision);
  ASSERT_FALSE(r1);
  EXPECT_EQ(r1.error().kind, KbErrorKind::Invalid);
  EXPECT_EQ(r1.error().where, "decision");

  KbEntry no_target = sample_kb_entry();
  no_target.situation.target_categories.clear();
  EXPECT_EQ(store->insert(no_target).error().where, "situation.target_categories");
  EXPECT_EQ(*store->count(), 0);
}

TEST(KbStore, UnknownIdIsNotFound) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  auto got = store->get(42);
  ASSERT_FALSE(got);
  EXPECT_EQ(got.error().kind, KbErrorKind::NotFound);
  EXPECT_EQ(got.error().message(), "entry 42: no such entry");
  KbEntry e = sample_kb_entry();
  e.id = 42;
  EXPECT_EQ(store->update(e, std::nullopt).error().kind, KbErrorKind::NotFound);
  EXPECT_EQ(store->remove(42, 1).error().kind, KbErrorKind::NotFound);
}

TEST(KbStore, EveryUpdateIncrementsTheRevision) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  KbEntry e = sample_kb_entry();
  e.created_ms = 1700000000000;
  KbEntry stored = *store->insert(e);
  for (int64_t expected = 1; expected <= 3; ++expected) {
    KbEntry edit = stored;
    edit.reasoning = "edit " + std::to_string(expected);
    auto updated = store->update(edit, expected);
    ASSERT_TRUE(updated) << updated.error().message();
    EXPECT_EQ(updated->revision, expected + 1);
    EXPECT_EQ(updated->created_ms, 1700000000000);
    EXPECT_EQ(updated->reasoning, edit.reasoning);
    stored = *updated;
  }
  // Even an update that changes nothing is a new revision (every write is an ETag change).
  EXPECT_EQ(store->update(stored, std::nullopt)->revision, 5);
  EXPECT_EQ(store->get(stored.id)->revision, 5);
}

TEST(KbStore, StaleRevisionIsRefusedAndChangesNothing) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  const KbEntry original = *store->insert(sample_kb_entry());
  KbEntry first = original;
  first.description = "first editor";
  ASSERT_TRUE(store->update(first, 1));

  KbEntry second = original;
  second.description = "second editor, who read revision 1";
  auto refused = store->update(second, 1);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, KbErrorKind::Conflict);
  EXPECT_EQ(refused.error().current_revision, 2);
  EXPECT_EQ(store->get(original.id)->description, "first editor");
  EXPECT_EQ(store->get(original.id)->revision, 2);

  auto stale_delete = store->remove(original.id, 1);
  ASSERT_FALSE(stale_delete);
  EXPECT_EQ(stale_delete.error().kind, KbErrorKind::Conflict);
  EXPECT_TRUE(store->get(original.id));
}

TEST(KbStore, DeleteRemovesAndIdsAreNeverReused) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  const int64_t a = store->insert(sample_kb_entry())->id;
  const int64_t b = store->insert(sample_kb_entry())->id;
  ASSERT_TRUE(store->remove(b, 1));
  EXPECT_EQ(store->get(b).error().kind, KbErrorKind::NotFound);
  EXPECT_EQ(store->remove(b, std::nullopt).error().kind, KbErrorKind::NotFound);
  const int64_t c = store->insert(sample_kb_entry())->id;
  EXPECT_GT(c, b);
  EXPECT_EQ(*store->count(), 2);
  EXPECT_TRUE(store->get(a));
}

TEST(KbStore, BatchInsertIsOneTransactionInOrder) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  std::vector<KbEntry> batch(5, sample_kb_entry());
  for (size_t i = 0; i < batch.size(); ++i) batch[i].step = int(i);
  batch[3].situation.horizon_deg = 120;
  auto refused = store->insert_batch(batch);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, KbErrorKind::Invalid);
  EXPECT_EQ(refused.error().where, "batch item 3: situation.horizon_deg");
  EXPECT_EQ(*store->count(), 0);

  batch[3].situation.horizon_deg = batch[2].situation.horizon_deg;
  auto ids = store->insert_batch(batch);
  ASSERT_TRUE(ids) << ids.error().message();
  ASSERT_EQ(ids->size(), 5u);
  for (size_t i = 0; i < ids->size(); ++i) {
    if (i) {
      EXPECT_GT((*ids)[i], (*ids)[i - 1]);
    }
    EXPECT_EQ(store->get((*ids)[i])->step, int(i));
  }
}

TEST(KbStore, ThreadsOfOneProcessShareAStore) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  constexpr int kThreads = 4, kEach = 40;
  std::vector<std::vector<int64_t>> ids(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kEach; ++i) {
        auto stored = store->insert(sample_kb_entry());
        if (stored) ids[size_t(t)].push_back(stored->id);
        KbQuery q;
        q.limit = 5;
        (void)store->list(q);
      }
    });
  }
  for (auto& th : threads) th.join();
  std::set<int64_t> all;
  for (const auto& v : ids) all.insert(v.begin(), v.end());
  EXPECT_EQ(all.size(), size_t(kThreads * kEach));
  EXPECT_EQ(*store->count(), kThreads * kEach);
}

// Two processes edit one entry: the child commits first; the parent, still holding the
// revision it read before, is refused.
TEST(KbStore, StaleRevisionFromAnotherProcessIsRefused) {
  TempDir dir;
  const std::string path = dir.file("kb.sqlite");
  auto store = open_store(path);
  const KbEntry read_by_parent = *store->insert(sample_kb_entry());

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto own = KbStore::open(path);
    if (!own) _exit(2);
    KbEntry edit = read_by_parent;
    edit.reasoning = "the child's edit";
    auto r = (*own)->update(edit, 1);
    _exit(r && r->revision == 2 ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);

  KbEntry edit = read_by_parent;
  edit.reasoning = "the parent's edit";
  auto refused = store->update(edit, read_by_parent.revision);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind, KbErrorKind::Conflict);
  EXPECT_EQ(refused.error().current_revision, 2);
  EXPECT_EQ(store->get(read_by_parent.id)->reasoning, "the child's edit");
}

// ---------------------------------------------------------------------------------------
// Filters and paging
// ---------------------------------------------------------------------------------------

class KbStoreList : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = open_store(dir_.file("kb.sqlite"));
    for (int i = 0; i < 25; ++i) {
      KbEntry e = sample_kb_entry();
      e.created_ms = 1700000000000 + i * 1000;
      e.source = i % 5 == 0 ? KbSource::Reflection : KbSource::Expert;
      e.situation.target_categories = {i % 2 ? "Mug" : "Vase"};
      e.tags = {i % 3 == 0 ? "Kitchen" : "bedroom"};
      e.reasoning = i == 7 ? "blocked by 100% of the chair" : "path is clear";
      if (i == 8) e.reasoning = "blocked by 100 chairs";
      ids_.push_back(store_->insert(e)->id);
    }
  }
  std::vector<int64_t> ids_of(const KbQuery& q) {
    auto page = store_->list(q);
    if (!page) throw std::runtime_error(page.error().message());
    std::vector<int64_t> out;
    for (const KbEntry& e : page->entries) out.push_back(e.id);
    return out;
  }
  TempDir dir_;
  std::unique_ptr<KbStore> store_;
  std::vector<int64_t> ids_;
};

TEST_F(KbStoreList, FiltersBySourceCategoryTagAndText) {
  KbQuery q;
  q.limit = 100;
  q.source = KbSource::Reflection;
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[0], ids_[5], ids_[10], ids_[15], ids_[20]}));

  q = KbQuery{};
  q.limit = 100;
  q.category = "vase";  // case-insensitive
  q.tag = "kitchen";
  // even i and i % 3 == 0
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[0], ids_[6], ids_[12], ids_[18], ids_[24]}));

  q = KbQuery{};
  q.text = "CHAIR";
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[7], ids_[8]}));
  q.text = "100%";  // LIKE wildcards match literally
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[7]}));
  q.text = "thirsty";  // the demand is searched too
  EXPECT_EQ(ids_of(q).size(), 25u);

  q = KbQuery{};
  q.limit = 100;
  q.process = KbProcess::Explore;
  EXPECT_TRUE(ids_of(q).empty());
}

TEST_F(KbStoreList, FiltersByCreationRangeHalfOpen) {
  KbQuery q;
  q.created_from_ms = 1700000000000 + 3 * 1000;
  q.created_to_ms = 1700000000000 + 6 * 1000;
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[3], ids_[4], ids_[5]}));
}

TEST_F(KbStoreList, PagesCarryTheTotalAndACursor) {
  KbQuery q;
  q.limit = 10;
  std::vector<int64_t> seen;
  for (int page = 1; page <= 3; ++page) {
    q.page = page;
    auto p = store_->list(q);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->total, 25);
    EXPECT_EQ(p->entries.size(), page < 3 ? 10u : 5u);
    EXPECT_EQ(p->next_cursor.has_value(), page < 3);
    for (const auto& e : p->entries) seen.push_back(e.id);
  }
  EXPECT_EQ(seen, ids_);

  // The cursor walks the same order and is not disturbed by an insert at the end.
  q = KbQuery{};
  q.limit = 10;
  std::vector<int64_t> walked;
  for (;;) {
    auto p = store_->list(q);
    ASSERT_TRUE(p);
    for (const auto& e : p->entries) walked.push_back(e.id);
    if (walked.size() == 10) {
      ASSERT_TRUE(store_->insert(sample_kb_entry()));
    }
    if (!p->next_cursor) break;
    q.after_id = p->next_cursor;
  }
  EXPECT_EQ(walked.size(), 26u);

  q = KbQuery{};
  q.limit = 3;
  q.newest_first = true;
  auto newest = ids_of(q);
  ASSERT_EQ(newest.size(), 3u);
  EXPECT_GT(newest[0], newest[1]);
  EXPECT_EQ(newest[1], ids_.back());
}

TEST_F(KbStoreList, RefusesBadPaging) {
  KbQuery q;
  q.limit = 0;
  EXPECT_EQ(store_->list(q).error().kind, KbErrorKind::Invalid);
  q.limit = kMaxListLimit + 1;
  EXPECT_EQ(store_->list(q).error().where, "limit");
  q.limit = 10;
  q.page = 0;
  EXPECT_EQ(store_->list(q).error().where, "page");
}

TEST_F(KbStoreList, UpdatedTagsAndCategoriesAreWhatFiltersSee) {
  KbEntry e = *store_->get(ids_[1]);  // Mug, bedroom
  e.tags = {"hallway"};
  e.situation.target_categories = {"Kettle"};
  ASSERT_TRUE(store_->update(e, e.revision));
  KbQuery q;
  q.tag = "hallway";
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[1]}));
  q = KbQuery{};
  q.category = "Kettle";
  EXPECT_EQ(ids_of(q), (std::vector<int64_t>{ids_[1]}));
  q.category = "Mug";
  q.limit = 100;
  EXPECT_EQ(ids_of(q).size(), 11u);  // 12 odd i, one moved away
  ASSERT_TRUE(store_->remove(ids_[3], std::nullopt));
  EXPECT_EQ(ids_of(q).size(), 10u);
}

// ---------------------------------------------------------------------------------------
// Files that are missing, damaged or foreign
// ---------------------------------------------------------------------------------------

TEST(KbStoreFiles, MissingFileIsNotFoundWhenNotCreating) {
  TempDir dir;
  KbOpenOptions options;
  options.create_if_missing = false;
  auto r = KbStore::open(dir.file("absent.sqlite"), options);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, KbErrorKind::NotFound);
  EXPECT_FALSE(std::filesystem::exists(dir.file("absent.sqlite")));
}

TEST(KbStoreFiles, GarbageFileIsAClearError) {
  TempDir dir;
  const std::string path = dir.file("kb.sqlite");
  std::ofstream(path) << std::string(8192, 'x');
  auto r = KbStore::open(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, KbErrorKind::Io);
  EXPECT_NE(r.error().message().find("not a readable knowledge base"), std::string::npos)
      << r.error().message();
  EXPECT_NE(r.error().message().find(path), std::string::npos);
}

TEST(KbStoreFiles, ForeignSqliteDatabaseIsRefused) {
  TempDir dir;
  const std::string path = dir.file("other.sqlite");
  RawDb(path).exec("CREATE TABLE songs (title TEXT)");
  auto r = KbStore::open(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, KbErrorKind::Invalid);
  EXPECT_NE(r.error().what.find("not a CogDDN knowledge base"), std::string::npos);
}

TEST(KbStoreFiles, UnknownProcessInTheFileIsAClearError) {
  TempDir dir;
  const std::string path = dir.file("kb.sqlite");
  auto store = open_store(path);
  const int64_t id = store->insert(sample_kb_entry())->id;
  RawDb(path).exec("UPDATE kb_entries SET process = 'wander'");
  auto r = store->get(id);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, KbErrorKind::Io);
  EXPECT_EQ(r.error().where, "entry " + std::to_string(id) + ": process");
  EXPECT_NE(r.error().what.find("\"wander\""), std::string::npos) << r.error().message();
}

TEST(KbStoreFiles, IntegrityCheckPassesOnAHealthyFile) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  ASSERT_TRUE(store->insert(sample_kb_entry()));
  EXPECT_TRUE(store->integrity_check());
}

TEST(KbStoreFiles, RelativeFramePathsResolveAgainstTheKbFolder) {
  TempDir dir;
  auto store = open_store(dir.file("kb.sqlite"));
  KbEntry e = sample_kb_entry();
  EXPECT_EQ(store->resolve_frame_path(e), dir.file("frames/mug.png"));
  e.frame_path = "/data/f.png";
  EXPECT_EQ(store->resolve_frame_path(e), "/data/f.png");
  e.frame_path.clear();
  EXPECT_EQ(store->resolve_frame_path(e), "");
}

// ---------------------------------------------------------------------------------------
// Schema migrations
// ---------------------------------------------------------------------------------------

// Version 1 exactly as released, written here by hand (not through the code under test).
void write_v1_file(const std::string& path) {
  RawDb raw(path);
  raw.exec(R"sql(
    PRAGMA journal_mode = WAL;
    CREATE TABLE kb_schema (version INTEGER NOT NULL);
    INSERT INTO kb_schema (version) VALUES (1);
    CREATE TABLE kb_entries (
      id INTEGER PRIMARY KEY AUTOINCREMENT, created_ms INTEGER NOT NULL,
      updated_ms INTEGER NOT NULL, revision INTEGER NOT NULL, source TEXT NOT NULL,
      demand TEXT NOT NULL, categories TEXT NOT NULL, process TEXT NOT NULL,
      target_bearing_deg REAL NOT NULL, target_distance_m REAL NOT NULL,
      free_ahead_m BLOB NOT NULL, obstacle_flag INTEGER NOT NULL, horizon_deg INTEGER NOT NULL,
      target_position_m TEXT, frame_path TEXT NOT NULL, description TEXT NOT NULL,
      reasoning TEXT NOT NULL, decision TEXT NOT NULL, done_box TEXT, tags TEXT NOT NULL,
      episode_id TEXT NOT NULL, episode_step INTEGER NOT NULL);
    CREATE INDEX kb_entries_created ON kb_entries (created_ms);
  )sql");
  // free_ahead_m: nine float32 little-endian; 0x40000000 = 2.0f, 0x3f800000 = 1.0f.
  const std::string two = "00000040", one = "0000803f";
  std::string free_two, free_one;
  for (int i = 0; i < 9; ++i) free_two += two, free_one += one;
  raw.exec(
      "INSERT INTO kb_entries VALUES (1, 1690000000000, 1690000000000, 3, 'expert', "
      "'I am thirsty', '[\"Mug\"]', 'exploit', -20.0, 1.5, X'" +
      free_two +
      "', 0, 0, '[0.1,-0.5,1.4]', 'f1.png', 'a mug on the left', 'turn left first', "
      "'[\"RotateLeft\"]', NULL, '[\"kitchen\",\"turn\"]', 'ep/1', 4)");
  raw.exec(
      "INSERT INTO kb_entries VALUES (2, 1690000001000, 1690000001000, 1, 'reflection', "
      "'decorate', '[]', 'explore', 0, 0, X'" +
      free_one +
      "', 1, 30, NULL, '', 'a wall ahead', 'blocked: turn', '[\"RotateRight\",\"MoveAhead\"]', "
      "NULL, '[\"stuck\"]', 'ep/2', 9)");
}

TEST(KbSchema, AVersion1FileOpensAndIsMigrated) {
  TempDir dir;
  const std::string path = dir.file("old.sqlite");
  write_v1_file(path);
  auto store = open_store(path);
  EXPECT_EQ(RawDb(path).text("SELECT version FROM kb_schema"), std::to_string(kKbSchemaVersion));

  auto first = store->get(1);
  ASSERT_TRUE(first) << first.error().message();
  EXPECT_EQ(first->revision, 3);
  EXPECT_EQ(first->situation.target_bearing_deg, -20.0);
  EXPECT_EQ(first->situation.free_ahead_m[4], 2.0f);
  EXPECT_EQ(first->decision, std::vector<Action>{Action::RotateLeft});
  ASSERT_TRUE(first->target_position_m);
  EXPECT_DOUBLE_EQ(first->target_position_m->z, 1.4);
  auto second = store->get(2);
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->situation.obstacle_flag);
  EXPECT_EQ(second->situation.free_ahead_m[0], 1.0f);
  // v3: entries from before learned perception were perceived from exact ids and depth.
  EXPECT_EQ(first->situation.perception, "RGB-D + exact ids");
  EXPECT_EQ(second->situation.perception, "RGB-D + exact ids");

  // v2's tables were back-filled from v1's JSON columns.
  KbQuery q;
  q.tag = "turn";
  EXPECT_EQ(store->list(q)->total, 1);
  q = KbQuery{};
  q.category = "mug";
  EXPECT_EQ(store->list(q)->total, 1);
  // Change tracking sees both old rows, and new writes continue after them.
  auto changes = store->changes_since(0);
  ASSERT_TRUE(changes);
  EXPECT_EQ(changes->upserted.size(), 2u);
  const int64_t old_seq = changes->last_change_seq;
  KbEntry edit = *first;
  edit.reasoning = "edited after the migration";
  EXPECT_EQ(store->update(edit, 3)->revision, 4);
  auto after = store->changes_since(old_seq);
  ASSERT_TRUE(after);
  ASSERT_EQ(after->upserted.size(), 1u);
  EXPECT_EQ(after->upserted[0].id, 1);
  EXPECT_EQ(store->insert(sample_kb_entry())->id, 3);

  // Reopening an up-to-date file migrates nothing and keeps the data.
  store.reset();
  auto again = open_store(path);
  EXPECT_EQ(*again->count(), 3);
}

TEST(KbSchema, RefusesAFileFromANewerVersion) {
  TempDir dir;
  const std::string path = dir.file("future.sqlite");
  { auto store = open_store(path); }
  RawDb(path).exec("UPDATE kb_schema SET version = 99");
  auto r = KbStore::open(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, KbErrorKind::Invalid);
  EXPECT_NE(r.error().what.find("newer"), std::string::npos) << r.error().message();
}

// ---------------------------------------------------------------------------------------
// Entry JSON and patches (the HTTP API's bodies)
// ---------------------------------------------------------------------------------------

TEST(KbEntryJson, RoundTripsEveryField) {
  KbEntry e = sample_kb_entry();
  e.id = 9;
  e.revision = 4;
  e.created_ms = 1700000000000;
  e.updated_ms = 1700000005000;
  e.done_box = PixelBox{1, 2, 30, 40};
  e.decision = {Action::Done};
  auto back = kb_entry_from_json(kb_entry_to_json(e));
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(*back, e);
}

TEST(KbEntryJson, ErrorsNameThePath) {
  Json j = kb_entry_to_json(sample_kb_entry());
  j["decision"] = {"MoveAhead", "Fly"};
  auto r = kb_entry_from_json(j);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "decision[1]");
  j = kb_entry_to_json(sample_kb_entry());
  j["situation"]["free_ahead_m"] = {1, 2, 3};
  EXPECT_EQ(kb_entry_from_json(j).error().where, "situation.free_ahead_m");
  j = kb_entry_to_json(sample_kb_entry());
  j["situation"]["process"] = "wander";
  r = kb_entry_from_json(j);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().where, "situation.process");
  EXPECT_EQ(r.error().what, "\"wander\" is not \"explore\" or \"exploit\"");
  j = kb_entry_to_json(sample_kb_entry());
  j.erase("source");
  EXPECT_EQ(kb_entry_from_json(j)->source, KbSource::User);
}

TEST(KbEntryJson, PatchChangesOnlyWhatItNames) {
  KbEntry e = sample_kb_entry();
  e.id = 3;
  e.revision = 2;
  e.done_box = PixelBox{1, 2, 3, 4};
  auto patched = apply_kb_entry_patch(
      e, Json{{"reasoning", "new"}, {"done_box", nullptr}, {"situation", {{"horizon_deg", 0}}}});
  ASSERT_TRUE(patched) << patched.error().message();
  EXPECT_EQ(patched->reasoning, "new");
  EXPECT_FALSE(patched->done_box);
  EXPECT_EQ(patched->situation.horizon_deg, 0);
  EXPECT_EQ(patched->situation.target_bearing_deg, e.situation.target_bearing_deg);
  EXPECT_EQ(patched->description, e.description);
  EXPECT_EQ(patched->id, 3);
  EXPECT_EQ(patched->revision, 2);

  EXPECT_EQ(apply_kb_entry_patch(e, Json{{"revision", 7}}).error().where, "revision");
  EXPECT_TRUE(apply_kb_entry_patch(e, Json{{"revision", 2}}));  // unchanged read-only is fine
  EXPECT_EQ(apply_kb_entry_patch(e, Json{{"situation", {{"process", "nap"}}}}).error().where,
            "situation.process");
  EXPECT_FALSE(apply_kb_entry_patch(e, Json::array()));
}

}  // namespace
}  // namespace cogddn::core
