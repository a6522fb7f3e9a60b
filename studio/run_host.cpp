#include "studio/run_host.h"

#include <exception>
#include <thread>

#include "core/common/clock.h"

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

LoadResult build_run(const RunHostSpec& spec, const std::shared_ptr<core::KbRetriever>& retriever,
                     const std::shared_ptr<ExperienceLog>& log, const RunSetup& setup) {
  const auto t0 = core::SteadyClock::now();
  auto request = run_request(setup);
  if (!request) return request.error();

  // An interactive run reads the live store: an edit in the KB editor shows in its next
  // decision; reflections reach the file when the episode ends or is reset.
  sim::KbBinding kb = sim::KbBinding::live(spec.kb, retriever, [log](const auto& ids) {
    if (ids)
      log->stored(ids->size());
    else
      log->failed(ids.error().message());
  });
  auto prepared = spec.factory->prepare(*request, kb);
  if (!prepared) return prepared.error();
  if (spec.parts_hook) spec.parts_hook(prepared->parts);

  auto run = std::make_unique<LoadedRun>();
  run->setup = setup;
  run->world = prepared->world;
  run->spec = prepared->parts.spec;
  run->goals_inferred = prepared->goals_inferred;
  run->kb_entries = retriever && request->agent.kb_use != core::KbUse::None ? retriever->size() : 0;
  run->goal_objects = run->world.house->objects_of(run->spec.goal_categories);
  // The session renders its first observation here, on this helper thread.
  run->session = std::make_unique<core::Session>(std::move(prepared->parts));
  run->load_ms = core::ms_since(t0);
  return LoadResult(std::move(run));
}

// Closes a run on a helper thread and waits for it (used where no load can do it).
void close_off_thread(std::unique_ptr<LoadedRun> run) {
  if (!run) return;
  std::thread closer([r = std::move(run)]() mutable { r.reset(); });
  closer.join();
}

}  // namespace

RunHost::RunHost(RunHostSpec spec) : spec_(std::move(spec)) {
  if (!spec_.kb) return;
  auto retriever = core::KbRetriever::open(*spec_.kb);
  if (retriever)
    retriever_ = std::move(retriever).value();
  else
    error_ = "knowledge base " + spec_.kb->path() + ": " + retriever.error().message();
}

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
  loading_ =
      std::async(std::launch::async,
                 [spec = spec_, retriever = retriever_, log = experiences_, setup,
                  old = std::move(run_)]() mutable -> LoadResult {
                   old.reset();  // the previous session and its GL context end on this thread
                   try {
                     return build_run(spec, retriever, log, setup);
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
