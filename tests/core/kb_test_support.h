// Shared fixtures of the knowledge-base tests: temporary folders on the local disk and
// entries built in code (fixed or drawn from the project's seeded sampler).
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/common/rng.h"
#include "core/kb/entry.h"
#include "core/kb/snapshot.h"
#include "core/kb/store.h"

namespace cogddn::test {

// A fresh folder under /tmp (local disk: WAL does not work on network file systems),
// removed with everything in it when the fixture ends.
class TempDir {
 public:
  TempDir() {
    std::string pattern = "/tmp/cogddn_kb_test_XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// A valid exploit entry facing a mug slightly to the right.
inline core::KbEntry sample_kb_entry() {
  core::KbEntry e;
  e.source = core::KbSource::Expert;
  e.demand = "I am thirsty";
  e.situation.process = core::KbProcess::Exploit;
  e.situation.target_categories = {"Mug"};
  e.situation.target_bearing_deg = 12.5;
  e.situation.target_distance_m = 2.25;
  e.situation.free_ahead_m = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 2.5f, 2.0f, 1.5f, 1.0f};
  e.situation.horizon_deg = 30;
  e.target_position_m = core::Vec3{0.48, -0.6, 2.2};
  e.frame_path = "frames/mug.png";
  e.description = "A kitchen counter with a mug on the right; the floor ahead is clear.";
  e.reasoning = "The mug is 12 degrees to the right and 2.3 m away; turning first wastes a step.";
  e.decision = {core::Action::MoveAhead};
  e.tags = {"kitchen", "straight"};
  e.episode_id = "seen-seen/0001";
  e.step = 7;
  return e;
}

// An entry of the given process with every situation feature drawn at random.
inline core::KbEntry random_kb_entry(core::Rng& rng, core::KbProcess process) {
  core::KbEntry e;
  e.source = core::KbSource::Expert;
  core::Situation& s = e.situation;
  s.process = process;
  if (process == core::KbProcess::Exploit) {
    s.target_categories = {"Mug"};
    s.target_bearing_deg = rng.uniform(-60, 60);
    s.target_distance_m = rng.uniform(0.3, 6.0);
  }
  for (float& f : s.free_ahead_m) f = float(rng.uniform(0, 5));
  s.obstacle_flag = rng.uniform() < 0.2;
  s.horizon_deg = int(rng.below(4)) * 30 - 30;
  e.description = "random";
  e.reasoning = "random";
  e.decision = {process == core::KbProcess::Exploit ? core::Action::MoveAhead
                                                    : core::Action::RotateLeft};
  return e;
}

// Entries inserted into a fresh store (which assigns their ids) and frozen as an evaluation
// freezes its knowledge base; the store's file is gone again when this returns. Empty (and
// a test failure recorded by the caller's checks) when the store refuses them.
struct FrozenKb {
  core::KbSnapshot snapshot;
  std::vector<int64_t> ids;
};
inline FrozenKb store_and_freeze(const std::vector<core::KbEntry>& entries) {
  TempDir dir;
  FrozenKb out;
  auto store = core::KbStore::open(dir.file("kb.sqlite"));
  if (!store.ok()) return out;
  auto ids = (*store)->insert_batch(entries);
  if (!ids.ok()) return out;
  auto snapshot = core::KbSnapshot::load(**store);
  if (!snapshot.ok()) return out;
  out.ids = *ids;
  out.snapshot = *snapshot;
  return out;
}

}  // namespace cogddn::test
