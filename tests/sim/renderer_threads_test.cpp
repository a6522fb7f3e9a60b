// Renderers on several threads, each with its own context, as `cogddn eval --jobs K` and
// the server use them. Mesa's own race (a compile on one thread next to a draw on another)
// was too rare to reproduce here; these check that the process-wide GL lock neither
// deadlocks nor changes frames when contexts are created, drawn and destroyed on different
// threads.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "sim/render/osmesa_context.h"
#include "sim/render/primitives.h"
#include "sim/render/renderer.h"
#include "tests/sim/tiny_houses.h"

namespace cogddn::sim {
namespace {

const MeshLookup kCubes = [](const std::string&, const std::string&) -> const Mesh& {
  static const Mesh box = *make_primitive("box", {1, 1, 1}, {0.5f, 0.5f, 0.5f});
  return box;
};

House room_with_tv() {
  House house = test::one_room(3, 3);
  house.objects.push_back(test::make_object("o0", "Television", {1.5, 0.5, 1.5}, {1, 1, 1}));
  return house;
}

std::unique_ptr<Renderer> make_renderer(const House& house) {
  auto context = OsMesaContext::create({true});
  if (!context) throw std::runtime_error(context.error().message());
  auto r = Renderer::create(house, kCubes, *context);
  if (!r) throw std::runtime_error(r.error().message());
  return std::move(r).value();
}

// The pixels seen from the room's corner looking at `yaw`.
std::vector<uint8_t> pixels(Renderer& r, int yaw) {
  auto frame = r.render(core::Pose{{1, 1}, yaw, 0});
  if (!frame) throw std::runtime_error(frame.error().message());
  return frame->rgb;
}

// A run's life in the server: created and drawn on the handler thread, drawn on its
// session's worker, destroyed on the janitor thread; then an evaluation worker's own.
TEST(RendererThreads, ContextsCreatedDrawnAndDestroyedOnDifferentThreads) {
  const House house = room_with_tv();
  std::unique_ptr<Renderer> first = make_renderer(house);
  const std::vector<uint8_t> reference = pixels(*first, 30);
  std::vector<uint8_t> on_worker, on_second, on_eval;
  std::thread([&] { on_worker = pixels(*first, 30); }).join();
  std::thread([&] { first.reset(); }).join();
  std::unique_ptr<Renderer> second = make_renderer(house);
  std::thread([&] { on_second = pixels(*second, 30); }).join();
  std::thread([&] { on_eval = pixels(*make_renderer(house), 30); }).join();
  EXPECT_EQ(on_worker, reference);
  EXPECT_EQ(on_second, reference);
  EXPECT_EQ(on_eval, reference);
}

// Two workers each building renderers one after another and drawing with them: every
// frame equals the one drawn alone.
TEST(RendererThreads, BuildingOnOneThreadWhileAnotherDrawsGivesTheSameFrames) {
  const House house = room_with_tv();
  const std::vector<uint8_t> reference = pixels(*make_renderer(house), 90);
  std::atomic<int> differing{0};
  auto worker = [&] {
    for (int b = 0; b < 100; ++b) {
      auto r = make_renderer(house);
      if (pixels(*r, 90) != reference) differing++;
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  EXPECT_EQ(differing.load(), 0);
}

}  // namespace
}  // namespace cogddn::sim
