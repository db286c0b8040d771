// The whole foot analysis (zero-velocity detection, error-state filter and smoother, foot frame, events,
// strides, summary) of one hour of walking at 200 Hz: the real-time factor, ns per sample, peak memory.
// Issue 4 asks under 3 s on one core and under 250 MB.
#include <benchmark/benchmark.h>

#include "estimation/bilateral_timing.h"
#include "estimation/foot_analysis.h"
#include "estimation/gait_events.h"
#include "estimation/orientation_filter.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/zero_velocity.h"
#include "peak_memory.h"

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
  passo::bench::resetPeakMemory();  // the recording stays in; the simulator's truth does not
  for (auto _ : state) benchmark::DoNotOptimize(passo::analyzeFoot(rec));
  state.counters["samples"] = static_cast<double>(rec.size());
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(rec.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_rss_MB"] = passo::bench::peakMemoryMb();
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

// The forward filter alone (as in live recording); the smoother's cost is the difference to the above.
void BM_NavigationFilterForwardOnly(benchmark::State& state) {
  const passo::Recording& rec = hourOfWalking();
  const std::vector<bool> still = passo::detectZeroVelocity(rec);
  passo::NavigationSettings settings;
  settings.smooth = false;
  for (auto _ : state) benchmark::DoNotOptimize(passo::navigate(rec, still, settings));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rec.size()));
}
BENCHMARK(BM_NavigationFilterForwardOnly)->Unit(benchmark::kMillisecond)->Iterations(2);

void orientation(benchmark::State& state, passo::OrientationMethod method) {
  const passo::Recording& rec = hourOfWalking();
  for (auto _ : state) benchmark::DoNotOptimize(passo::estimateOrientation(rec, method));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rec.size()));
}
void BM_OrientationComplementary(benchmark::State& state) {
  orientation(state, passo::OrientationMethod::Complementary);
}
void BM_OrientationEkf(benchmark::State& state) {
  orientation(state, passo::OrientationMethod::Ekf);
}
BENCHMARK(BM_OrientationComplementary)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_OrientationEkf)->Unit(benchmark::kMillisecond)->Iterations(2);

// Gait events (the seed's state machine over the pitch rate) given the stances.
void BM_GaitEvents(benchmark::State& state) {
  const passo::Recording& rec = hourOfWalking();
  const std::vector<bool> still = passo::detectZeroVelocity(rec);
  const std::vector<passo::Stance> stances = passo::stancesOf(still);
  std::vector<double> pitchRate(rec.size());
  for (std::size_t i = 0; i < rec.size(); ++i) pitchRate[i] = rec.gyr[i].y();
  for (auto _ : state) benchmark::DoNotOptimize(passo::detectGaitEvents(rec.time_s, pitchRate, stances));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(rec.size()));
}
BENCHMARK(BM_GaitEvents)->Unit(benchmark::kMillisecond)->Iterations(3);

// Both feet's timing over an hour (bilateral_timing.h): the other foot's 3000 strides against this foot's,
// half a stride apart. Events only: the analyses themselves are BM_FootAnalysisOneHour200Hz's.
void BM_BilateralTimingOneHour(benchmark::State& state) {
  std::vector<passo::StrideResult> right, left;
  for (int k = 1; k <= 3000; ++k) {
    passo::StrideResult s;
    s.heelStrike_s = 1.2 * k;
    s.toeOff_s = 1.2 * k - 0.48;
    s.duration_s = 1.2;
    right.push_back(s);
    *s.heelStrike_s += 0.6;
    *s.toeOff_s += 0.6;
    left.push_back(s);
  }
  for (auto _ : state) benchmark::DoNotOptimize(passo::bilateralTiming(right, left, 0));
  state.counters["strides"] = 3000;
}
BENCHMARK(BM_BilateralTimingOneHour)->Unit(benchmark::kMillisecond);

}  // namespace
