// The placements that are not a foot, on one hour of walking: the shank and the thigh of the simulated
// leg at 200 Hz (3000 strides of walk-100), and a lower-back signal at 100 Hz (the trunk rising and
// falling, thrown forwards and swaying with each step, turning with each step; Mobilise-D records at 100 Hz). ns per
// sample.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "estimation/leg_segment_analysis.h"
#include "estimation/leg_simulator.h"
#include "estimation/live_segment_strides.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/units.h"
#include "estimation/waist_analysis.h"
#include "peak_memory.h"

namespace {

passo::Recording recordingOf(const std::vector<passo::MotionSample>& motion) {
  passo::Recording r;
  for (const passo::MotionSample& m : motion) {
    r.time_s.push_back(m.time_s);
    r.acc.push_back(m.specificForce_mps2);
    r.gyr.push_back(m.angularRate_radps);
  }
  r.headerSampleRateHz = 200;
  return r;
}

const passo::LegMotion& hourOfLeg() {
  static const passo::LegMotion leg = [] {
    const passo::WalkSpec spec = passo::straightWalkSpec(100, 3000);
    const passo::WalkTruth walk = passo::simulateWalk(spec, 200, passo::kStandardGravity);
    return passo::simulateLeg(spec, walk, passo::LegSpec{}, 200, passo::kStandardGravity);
  }();
  return leg;
}

const passo::Recording& hourOfLowerBack() {
  static const passo::Recording rec = [] {
    passo::Recording r;
    const double fs = 100, step = 0.55, h = 0.03, w = 2 * std::numbers::pi / step;
    for (int k = 0; k < static_cast<int>(3600 * fs); ++k) {
      const double t = k / fs;
      r.time_s.push_back(t);
      // Forwards (x) thrown and braked at every step, sideways (y, the left) swaying once a stride.
      r.acc.emplace_back(-std::sin(w * t), 0.5 * std::sin(w / 2 * (t - 0.1 * step)),
                         passo::kStandardGravity + 0.5 * h * w * w * std::cos(w * t));
      r.gyr.emplace_back(0, 0, -0.3 * std::sin(w * t / 2));
    }
    r.headerSampleRateHz = fs;
    return r;
  }();
  return rec;
}

void perSample(benchmark::State& state, std::size_t samples) {
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["ns_per_sample"] = benchmark::Counter(
      static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_ShankAnalysisOneHour200Hz(benchmark::State& state) {
  const passo::Recording rec = recordingOf(hourOfLeg().shank);
  passo::LegSegmentSettings settings;
  settings.legLength_m = 0.79;
  for (auto _ : state) benchmark::DoNotOptimize(passo::analyzeShank(rec, passo::Side::Right, settings));
  perSample(state, rec.size());
}
BENCHMARK(BM_ShankAnalysisOneHour200Hz)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ThighAndShankOneHour200Hz(benchmark::State& state) {
  const passo::Recording shank = recordingOf(hourOfLeg().shank);
  const passo::Recording thigh = recordingOf(hourOfLeg().thigh);
  passo::LegSegmentSettings settings;
  settings.thighLength_m = 0.45;
  settings.shankLength_m = 0.53;
  for (auto _ : state) {
    benchmark::DoNotOptimize(passo::analyzeShankWithThigh(shank, thigh, passo::Side::Right, settings));
  }
  perSample(state, shank.size());
}
BENCHMARK(BM_ThighAndShankOneHour200Hz)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LowerBackAnalysisOneHour100Hz(benchmark::State& state) {
  const passo::Recording& rec = hourOfLowerBack();
  passo::WaistSettings settings;
  settings.pendulumLength_m = 0.95;
  passo::bench::resetPeakMemory();  // the hour's recording stays in
  for (auto _ : state) benchmark::DoNotOptimize(passo::analyzeWaist(rec, settings));
  perSample(state, rec.size());
  state.counters["peak_rss_MB"] = passo::bench::peakMemoryMb();
}
BENCHMARK(BM_LowerBackAnalysisOneHour100Hz)->Unit(benchmark::kMillisecond)->Iterations(3);

// The Recording screen's live count fed an hour sample by sample (its analysis of the last 20 s each
// second): its cost per sample is what the GUI thread spends per sample received.
void BM_LiveShankStridesOneHour200Hz(benchmark::State& state) {
  const passo::Recording rec = recordingOf(hourOfLeg().shank);
  for (auto _ : state) {
    passo::LiveSegmentStrideCounter counter("shank_right");
    for (std::size_t k = 0; k < rec.size(); ++k) counter.add(rec.time_s[k], rec.acc[k], rec.gyr[k]);
    counter.finish();
    benchmark::DoNotOptimize(counter.strides());
  }
  perSample(state, rec.size());
}
BENCHMARK(BM_LiveShankStridesOneHour200Hz)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_LiveLowerBackStridesOneHour100Hz(benchmark::State& state) {
  const passo::Recording& rec = hourOfLowerBack();
  for (auto _ : state) {
    passo::LiveSegmentStrideCounter counter("waist");
    for (std::size_t k = 0; k < rec.size(); ++k) counter.add(rec.time_s[k], rec.acc[k], rec.gyr[k]);
    counter.finish();
    benchmark::DoNotOptimize(counter.strides());
  }
  perSample(state, rec.size());
}
BENCHMARK(BM_LiveLowerBackStridesOneHour100Hz)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
