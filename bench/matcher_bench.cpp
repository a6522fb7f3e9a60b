// Demand matcher speed: training at start-up (DDN's 1692 training instructions, and the
// default assets/demands.json:seen), analyze() for a new demand and a repeated one, and
// match() as the decision loop calls it every step.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "core/match/demand_matcher.h"

namespace {

using namespace cogddn::core;

std::string shared_data(const std::string& rel) {
  return std::string(COGDDN_SHARED_DATA_DIR) + "/" + rel;
}

InstructionSet load_or_die(const std::string& spec) {
  auto set = InstructionSet::load(spec, CategoryTable::builtin());
  if (!set) {
    std::fprintf(stderr, "%s\n", set.error().message().c_str());
    std::exit(1);
  }
  return *set;
}

const InstructionSet& ddn_train() {
  static const InstructionSet s = load_or_die(shared_data("ddn/instruction_train_check.json"));
  return s;
}
const InstructionSet& ddn_val() {
  static const InstructionSet s = load_or_die(shared_data("ddn/instruction_val_check.json"));
  return s;
}
const DemandMatcher& ddn_matcher() {
  static const DemandMatcher m = [] {
    auto trained = DemandMatcher::train(ddn_train(), CategoryTable::builtin());
    if (!trained) std::exit(1);
    return *trained;
  }();
  return m;
}

void BM_TrainOnDdnTrain(benchmark::State& state) {
  for (auto _ : state) {
    auto m = DemandMatcher::train(ddn_train(), CategoryTable::builtin());
    benchmark::DoNotOptimize(m.ok());
  }
  state.counters["instructions"] = double(ddn_train().size());
}
BENCHMARK(BM_TrainOnDdnTrain)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_TrainOnDefaultDemands(benchmark::State& state) {
  auto train = InstructionSet::builtin_seen(CategoryTable::builtin());
  if (!train) {
    state.SkipWithError(train.error().message().c_str());
    return;
  }
  for (auto _ : state) {
    auto m = DemandMatcher::train(*train, CategoryTable::builtin());
    benchmark::DoNotOptimize(m.ok());
  }
  state.counters["instructions"] = double(train->size());
}
BENCHMARK(BM_TrainOnDefaultDemands)->Unit(benchmark::kMillisecond)->Iterations(3);

// What a process pays for the default matcher once another has trained it (matcher_cache).
void BM_ReadDefaultMatcherFromCache(benchmark::State& state) {
  auto train = InstructionSet::builtin_seen(CategoryTable::builtin());
  if (!train || matcher_cache_dir().empty()) {
    state.SkipWithError("no training data or no matcher cache");
    return;
  }
  if (!DemandMatcher::train_cached(*train, CategoryTable::builtin()).ok()) {
    state.SkipWithError("training failed");
    return;
  }
  for (auto _ : state) {
    auto m = DemandMatcher::train_cached(*train, CategoryTable::builtin());
    benchmark::DoNotOptimize(m.ok());
  }
}
BENCHMARK(BM_ReadDefaultMatcherFromCache)->Unit(benchmark::kMillisecond)->Iterations(5);

// Every call a demand the cache does not hold (241 validation demands, 16 remembered).
void BM_AnalyzeNewDemand(benchmark::State& state) {
  const DemandMatcher& m = ddn_matcher();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.analyze(ddn_val().items()[i].text));
    i = (i + 1) % ddn_val().size();
  }
}
BENCHMARK(BM_AnalyzeNewDemand)->Unit(benchmark::kMicrosecond);

void BM_AnalyzeRepeatedDemand(benchmark::State& state) {
  const DemandMatcher& m = ddn_matcher();
  for (auto _ : state) benchmark::DoNotOptimize(m.analyze("I need something to hold my flowers"));
}
BENCHMARK(BM_AnalyzeRepeatedDemand)->Unit(benchmark::kMicrosecond);

// What a step of the decision loop pays: the same demand, six detections.
void BM_MatchEveryStep(benchmark::State& state) {
  const DemandMatcher& m = ddn_matcher();
  const std::vector<std::string> visible = {"Mug", "Sofa", "Book", "Vase", "Laptop", "Chair"};
  for (auto _ : state)
    benchmark::DoNotOptimize(m.match("I need something to hold my flowers", visible));
}
BENCHMARK(BM_MatchEveryStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
