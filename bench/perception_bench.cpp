// 3D robot perception and the free-space profile on a 300x300 frame of a furnished room:
// ~15 objects (furniture near and far, small things on the floor), two walls, a door; the
// learned detector (the shipped weights) on the same frame.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "core/perception/free_space.h"
#include "core/perception/perception.h"
#include "tests/core/synthetic_frames.h"

namespace {

using namespace cogddn;
using core::InstanceKind;
using test::box_in_level_frame;

const core::Observation& room_view() {
  static const core::Observation obs = [] {
    test::SyntheticCamera cam;
    cam.pose = {{1.0, 1.0}, 30, 30};
    test::SyntheticScene scene;
    const double floor_y = -cam.height_m;
    const auto add = [&](uint32_t id, const char* category, double x, double y, double z, double sx,
                         double sy, double sz, double yaw,
                         InstanceKind kind = InstanceKind::Object) {
      scene.boxes.push_back(
          box_in_level_frame(cam, id, category, {x, floor_y + y, z}, {sx, sy, sz}, yaw, kind));
    };
    add(0x300000, "", 0.0, 1.25, 5.5, 12.0, 2.5, 0.1, 0, InstanceKind::Wall);
    add(0x300001, "", -3.0, 1.25, 3.0, 0.1, 2.5, 6.0, 0, InstanceKind::Wall);
    add(0x100000, "Doorway", -0.5, 1.0, 5.44, 0.9, 2.0, 0.02, 0, InstanceKind::Door);
    add(1, "Sofa", -1.8, 0.45, 3.6, 2.2, 0.9, 0.9, 80);
    add(2, "CoffeeTable", -0.6, 0.25, 2.6, 1.0, 0.5, 0.6, 10);
    add(3, "ArmChair", 1.4, 0.45, 2.2, 0.8, 0.9, 0.8, -30);
    add(4, "TVStand", 0.8, 0.3, 5.1, 1.4, 0.6, 0.45, 0);
    add(5, "Television", 0.8, 0.95, 5.1, 1.1, 0.7, 0.1, 0);
    add(6, "FloorLamp", 2.3, 0.8, 4.6, 0.4, 1.6, 0.4, 0);
    add(7, "DiningTable", 2.0, 0.38, 1.3, 1.2, 0.75, 0.9, 45);
    add(8, "Chair", 1.3, 0.45, 1.0, 0.45, 0.9, 0.45, 20);
    add(9, "HousePlant", -2.5, 0.4, 5.0, 0.4, 0.8, 0.4, 0);
    add(10, "SideTable", -2.6, 0.3, 2.0, 0.5, 0.6, 0.5, 0);
    add(11, "Laptop", 2.0, 0.79, 1.3, 0.35, 0.03, 0.25, 15);
    add(12, "Book", -0.6, 0.52, 2.6, 0.2, 0.04, 0.15, 30);
    add(13, "Vase", -2.6, 0.7, 2.0, 0.15, 0.2, 0.15, 0);
    add(14, "Box", 0.3, 0.15, 1.6, 0.4, 0.3, 0.3, 25);
    add(15, "Bowl", 0.8, 0.65, 5.1, 0.2, 0.08, 0.2, 0);
    return test::render_observation(scene, cam);
  }();
  return obs;
}

void run_detect(benchmark::State& state, core::PerceptionSpec::Mode mode) {
  core::PerceptionSpec spec;
  spec.mode = mode;
  const core::Perception perception(spec);
  const core::Observation& obs = room_view();
  uint64_t key = 0;
  size_t detections = 0;
  for (auto _ : state) {
    auto d = perception.detect(obs, ++key);
    detections += d.size();
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["detections"] = double(detections) / double(state.iterations());
  state.counters["labels"] = double(obs.labels.size());
}

void BM_DetectOracle(benchmark::State& state) {
  run_detect(state, core::PerceptionSpec::Mode::Oracle);
}
void BM_DetectNoisy(benchmark::State& state) {
  run_detect(state, core::PerceptionSpec::Mode::Noisy);
}

// The shipped detector on one core (OpenCV's dnn): resize to 192x192, the net, decoding.
void run_learned(benchmark::State& state, core::PerceptionSpec::Modality modality) {
  cv::setNumThreads(1);
  core::PerceptionSpec spec;
  spec.mode = core::PerceptionSpec::Mode::Learned;
  spec.modality = modality;
  const core::Perception perception(spec);
  const core::Observation& obs = room_view();
  size_t detections = 0;
  for (auto _ : state) {
    auto p = perception.perceive(obs, 0);
    detections += p.detections.size();
    benchmark::DoNotOptimize(p.detections.data());
  }
  state.counters["detections"] = double(detections) / double(state.iterations());
}

void BM_DetectLearnedRgb(benchmark::State& state) {
  run_learned(state, core::PerceptionSpec::Modality::Rgb);
}
void BM_DetectLearnedRgbd(benchmark::State& state) {
  run_learned(state, core::PerceptionSpec::Modality::Rgbd);
}

void BM_FreeSpaceProfile(benchmark::State& state) {
  const core::Observation& obs = room_view();
  for (auto _ : state) {
    auto p = core::free_space_profile(*obs.frame, obs.pose.horizon_deg, obs.camera_height_m);
    benchmark::DoNotOptimize(p.free_m.data());
  }
}

BENCHMARK(BM_DetectOracle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DetectNoisy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DetectLearnedRgb)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectLearnedRgbd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FreeSpaceProfile)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
