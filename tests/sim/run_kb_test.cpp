// One knowledge-base rule for every run (core/kb/kb_reader.h): an interactive run reads the
// live store, so an entry added between two decisions is consulted by the next one; an
// evaluation's frozen snapshot never changes under it.
#include <gtest/gtest.h>

#include "core/kb/retrieval.h"
#include "core/kb/store.h"
#include "core/session/session.h"
#include "sim/env/run_factory.h"
#include "tests/core/kb_test_support.h"

namespace cogddn::sim {
namespace {

std::shared_ptr<RunFactory> factory() {
  static std::shared_ptr<RunFactory> f = [] {
    RunFactorySpec spec;
    spec.mesh_models = false;
    auto r = RunFactory::create(spec);
    EXPECT_TRUE(r.ok());
    return *r;
  }();
  return f;
}

// An explore experience a person might add in a KB editor.
core::KbEntry user_explore_entry() {
  core::KbEntry e = test::sample_kb_entry();
  e.source = core::KbSource::User;
  e.situation.process = core::KbProcess::Explore;
  e.situation.target_categories.clear();
  e.decision = {core::Action::RotateLeft, core::Action::MoveAhead};
  return e;
}

// The consulted entries that come from the store (the episode's own reflections have ids < 0).
std::vector<int64_t> stored_ids(const std::vector<int64_t>& consulted) {
  std::vector<int64_t> out;
  for (int64_t id : consulted)
    if (id > 0) out.push_back(id);
  return out;
}

struct Fixture {
  test::TempDir dir;
  std::shared_ptr<core::KbStore> store;
  std::shared_ptr<core::KbRetriever> retriever;
  std::unique_ptr<core::Session> session;

  explicit Fixture(bool live) {
    auto s = core::KbStore::open(dir.file("kb.sqlite"));
    EXPECT_TRUE(s.ok());
    store = std::move(s).value();
    auto r = core::KbRetriever::open(*store);
    EXPECT_TRUE(r.ok());
    retriever = std::move(r).value();
    RunRequest req;
    req.house = "gen:3";
    req.demand = "I want to read a book";
    req.seed = 3;
    req.agent.kb_use = core::KbUse::All;
    auto snapshot = core::KbSnapshot::freeze(*retriever);
    EXPECT_TRUE(snapshot.ok());
    const KbBinding kb = live ? KbBinding::live(store, retriever) : KbBinding::frozen(*snapshot);
    auto prepared = factory()->prepare(req, kb);
    EXPECT_TRUE(prepared.ok()) << prepared.error().message();
    session = std::make_unique<core::Session>(std::move(prepared->parts));
  }

  // Steps until the agent makes a new exploration plan; that step's record.
  std::optional<core::StepRecord> next_explore_plan() {
    for (int i = 0; i < 60; ++i) {
      const int n = session->record_count() - 1;
      if (!session->execute(core::Command::agent_step()).ok()) return std::nullopt;
      auto rec = session->record(n);
      if (rec && rec->process == core::StepProcess::Explore) return rec;
    }
    return std::nullopt;
  }
};

TEST(RunKb, AnInteractiveRunConsultsAnEntryAddedBetweenTwoDecisions) {
  Fixture f(true);
  auto before = f.next_explore_plan();
  ASSERT_TRUE(before);
  EXPECT_EQ(stored_ids(before->kb_consulted), std::vector<int64_t>{});
  auto added = f.store->insert(user_explore_entry());
  ASSERT_TRUE(added.ok());
  auto after = f.next_explore_plan();
  ASSERT_TRUE(after);
  EXPECT_EQ(stored_ids(after->kb_consulted), std::vector<int64_t>{added->id});
}

TEST(RunKb, AFrozenSnapshotIgnoresLaterWrites) {
  Fixture f(false);
  ASSERT_TRUE(f.next_explore_plan());
  ASSERT_TRUE(f.store->insert(user_explore_entry()).ok());
  auto after = f.next_explore_plan();
  ASSERT_TRUE(after);
  EXPECT_EQ(stored_ids(after->kb_consulted), std::vector<int64_t>{});
}

}  // namespace
}  // namespace cogddn::sim
