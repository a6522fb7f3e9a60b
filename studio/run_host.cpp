#include "studio/run_host.h"

#include <chrono>
#include <exception>
#include <thread>

#include "core/kb/snapshot.h"

namespace cogddn::studio {

void ExperienceLog::stored(size_t n) {
  std::lock_guard lock(mu_);
  stored_ += n;
}

void ExperienceLog::failed(const std::string& message) {
  std::lock_guard lock(mu_);
  last_error_ = message;
}

size_t ExperienceLog::total_stored() const {
  std::lock_guard lock(mu_);
  return stored_;
}

std::string ExperienceLog::last_error() const {
  std::lock_guard lock(mu_);
  return last_error_;
}

namespace {

using LoadResult = core::Result<std::unique_ptr<LoadedRun>>;

LoadResult build_run(const RunHostSpec& spec, const std::shared_ptr<ExperienceLog>& log,
                     const RunSetup& setup) {
  const auto t0 = std::chrono::steady_clock::now();
  auto request = run_request(setup);
  if (!request) return request.error();

  core::KbSnapshot snapshot;
  if (spec.kb && request->agent.kb_use != core::KbUse::None) {
    auto loaded = core::KbSnapshot::load(*spec.kb);
    if (!loaded) return loaded.error().as_error().within("knowledge base " + spec.kb->path());
    snapshot = std::move(loaded).value();
  }
  const size_t kb_entries = snapshot.size();
  auto prepared = spec.factory->prepare(*request, std::move(snapshot));
  if (!prepared) return prepared.error();

  if (spec.kb) {
    // Reflections reach the shared file when the episode ends or is reset, as on the server.
    std::shared_ptr<core::KbStore> kb = spec.kb;
    prepared->parts.experience_sink = [kb, log](std::vector<core::KbEntry> entries) {
      auto ids = kb->insert_batch(entries);
      if (ids)
        log->stored(ids->size());
      else
        log->failed(ids.error().message());
    };
  }
  if (spec.parts_hook) spec.parts_hook(prepared->parts);

  auto run = std::make_unique<LoadedRun>();
  run->setup = setup;
  run->world = prepared->world;
  run->spec = prepared->parts.spec;
  run->goals_inferred = prepared->goals_inferred;
  run->kb_entries = kb_entries;
  const auto& objects = run->world.house->objects;
  for (size_t i = 0; i < objects.size(); ++i)
    for (const std::string& goal : run->spec.goal_categories)
      if (objects[i].category == goal) {
        run->goal_objects.push_back(i);
        break;
      }
  // The session renders its first observation here, on this helper thread.
  run->session = std::make_unique<core::Session>(std::move(prepared->parts));
  run->load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return LoadResult(std::move(run));
}

// Closes a run on a helper thread and waits for it (used where no load can do it).
void close_off_thread(std::unique_ptr<LoadedRun> run) {
  if (!run) return;
  std::thread closer([r = std::move(run)]() mutable { r.reset(); });
  closer.join();
}

}  // namespace

RunHost::RunHost(RunHostSpec spec) : spec_(std::move(spec)) {}

RunHost::~RunHost() {
  if (loading_.valid()) {
    LoadResult r = loading_.get();
    if (r) close_off_thread(std::move(r).value());
  }
  close_off_thread(std::move(run_));
}

bool RunHost::load(const RunSetup& setup) {
  if (loading_.valid()) return false;
  error_.clear();
  loading_ = std::async(
      std::launch::async,
      [spec = spec_, log = experiences_, setup, old = std::move(run_)]() mutable -> LoadResult {
        old.reset();  // the previous session and its GL context end on this thread
        try {
          return build_run(spec, log, setup);
        } catch (const std::exception& e) {
          return core::Error{"run", std::string("could not be built: ") + e.what()};
        }
      });
  return true;
}

bool RunHost::poll() {
  if (!loading_.valid() || loading_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
    return false;
  LoadResult r = loading_.get();
  if (r)
    run_ = std::move(r).value();
  else
    error_ = r.error().message();
  return true;
}

}  // namespace cogddn::studio
