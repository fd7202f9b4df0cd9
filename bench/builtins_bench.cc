// Cost of one call of each geometric built-in, on the world of
// examples/wash/problem.hpn, calling the world directly so that the planner's
// memo tables do not hide the work. Run by bench/bench.py.
#include <benchmark/benchmark.h>

#include <cstdio>

#include "driver/pipeline.h"
#include "stdlib/geo_world.h"

namespace {

using namespace hpn;

struct Fixture {
  driver::Pipeline p{HPN_SOURCE_DIR "/stdlib/prelude"};
  planner::Task* task = nullptr;
  stdlib::GeometricWorld* w = nullptr;
  Fixture() {
    if (!p.load(HPN_SOURCE_DIR "/examples/wash/domain.hpn", HPN_SOURCE_DIR "/examples/wash/problem.hpn")) {
      fputs(p.errors().c_str(), stderr);
      abort();
    }
    task = &p.task();
    w = p.geometric();
  }
  ir::BuiltinId id(const std::string& n) const {
    for (size_t i = 0; i < p.module().builtins.size(); ++i) {
      if (p.module().builtins[i].name == n) return ir::BuiltinId(static_cast<uint32_t>(i));
    }
    abort();
  }
  planner::ValueId call(const std::string& n, const std::vector<planner::ValueId>& args) {
    return w->call(id(n), args).value;
  }
  planner::ValueId start() { return task->values.state(false); }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

// Objects a, b, c, d are 0..3; named regions washer 0, storage 1.
void BM_in_region(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(fx().w->belief_state().in_region(0, 1));
}
void BM_overlaps(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(fx().w->belief_state().overlaps(3, 1));
}
void BM_clear_except(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(fx().w->belief_state().clear_except(1, {0}));
}
void BM_location(benchmark::State& s) {
  auto& f = fx();
  for (auto _ : s) benchmark::DoNotOptimize(f.call("location", {f.task->object_values[0], f.start()}));
}
void BM_disjoint(benchmark::State& s) {
  auto& f = fx();
  for (auto _ : s)
    benchmark::DoNotOptimize(f.call("disjoint", {f.task->region_values[0], f.task->region_values[1]}));
}
void BM_swept_vol(benchmark::State& s) {
  auto& f = fx();
  auto loc = f.call("location", {f.task->object_values[0], f.start()});
  auto paths =
      f.task->values.get(f.call("suggest_paths", {f.task->object_values[0], loc, f.w->home(), f.start()}))
          .elems;
  const auto* p = f.w->scene().path_of(paths.at(0));
  for (auto _ : s) benchmark::DoNotOptimize(f.w->scene().swept(*p, 0));
}
// The suggesters keep Minkowski sums (and suggest_paths one path per body
// and target) across calls: "cold" forgets them before each call, as the
// first call in a state pays; "kept" is every later call.
void forget(benchmark::State& s) {
  s.PauseTiming();
  fx().w->forget_kept();
  s.ResumeTiming();
}
void BM_suggest_placements_cold(benchmark::State& s) {
  for (auto _ : s) {
    forget(s);
    benchmark::DoNotOptimize(fx().w->suggesters().suggest_placements(0, 1));
  }
}
void BM_suggest_placements_kept(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(fx().w->suggesters().suggest_placements(0, 1));
}
void BM_suggest_parking_cold(benchmark::State& s) {
  for (auto _ : s) {
    forget(s);
    benchmark::DoNotOptimize(fx().w->suggesters().suggest_parking(2, {}));
  }
}
void BM_suggest_parking_kept(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(fx().w->suggesters().suggest_parking(2, {}));
}
void BM_suggest_paths_cold(benchmark::State& s) {
  auto& f = fx();
  auto places = f.w->suggesters().suggest_placements(0, 1);
  for (auto _ : s) {
    forget(s);
    benchmark::DoNotOptimize(f.w->suggesters().suggest_paths(0, places.at(0)));
  }
}

BENCHMARK(BM_in_region)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_overlaps)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_clear_except)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_location)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_disjoint)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_swept_vol)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_suggest_placements_cold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_suggest_placements_kept)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_suggest_parking_cold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_suggest_parking_kept)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_suggest_paths_cold)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
