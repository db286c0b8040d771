// The whole foot analysis (zero-velocity detection, error-state filter and smoother, foot frame, events,
// strides, summary) of one hour of walking at 200 Hz: the real-time factor, ns per sample, peak memory.
// Issue 4 asks under 3 s on one core and under 250 MB.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include "estimation/foot_analysis.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/zero_velocity.h"

namespace {

const passo::Recording& hourOfWalking() {
  static const passo::Recording rec = [] {
    const passo::WalkTruth walk = passo::simulateWalk(passo::straightWalkSpec(100, 3000), 200, 9.81);
    passo::Recording r;
    for (const passo::MotionSample& m : walk.motion) {
      r.time_s.push_back(m.time_s);
      r.acc.push_back(m.specificForce_mps2);
      r.gyr.push_back(m.angularRate_radps);
    }
    r.headerSampleRateHz = 200;
    return r;
  }();
  return rec;
}

void BM_FootAnalysisOneHour200Hz(benchmark::State& state) {
  const passo::Recording& rec = hourOfWalking();
  for (auto _ : state) benchmark::DoNotOptimize(passo::analyzeFoot(rec));
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["samples"] = static_cast<double>(rec.size());
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(rec.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_FootAnalysisOneHour200Hz)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ZeroVelocityDetector(benchmark::State& state) {
  const passo::Recording& rec = hourOfWalking();
  for (auto _ : state) benchmark::DoNotOptimize(passo::detectZeroVelocity(rec));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rec.size()));
}
BENCHMARK(BM_ZeroVelocityDetector)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_NavigationFilter(benchmark::State& state) {
  const passo::Recording& rec = hourOfWalking();
  const std::vector<bool> still = passo::detectZeroVelocity(rec);
  for (auto _ : state) benchmark::DoNotOptimize(passo::navigate(rec, still));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rec.size()));
}
BENCHMARK(BM_NavigationFilter)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
