// Calibrating a 60 s session (issue: under 50 ms): each method on a simulated session of that length.
#include <benchmark/benchmark.h>

#include "estimation/accel_calibration.h"
#include "estimation/calibration_sessions.h"
#include "estimation/gyro_calibration.h"
#include "estimation/imu_simulator.h"
#include "estimation/mag_calibration.h"

namespace {

passo::Recording session(const passo::MotionScript& script) {
  const passo::ImuModel model = passo::randomImuModel(1);
  return passo::simulateImu(script.sample(200, 9.81), model, passo::SiteField{}, 2);
}

void BM_CalibrateAccelFreeHand60s(benchmark::State& state) {
  const passo::Recording rec = session(passo::freeHandScript(3, 14, 2.8));  // 14 poses, about 60 s
  for (auto _ : state) benchmark::DoNotOptimize(passo::calibrateAccelerometer(rec));
  state.counters["session_s"] = rec.durationS();
}
BENCHMARK(BM_CalibrateAccelFreeHand60s)->Unit(benchmark::kMillisecond);

void BM_CalibrateGyroFerraris(benchmark::State& state) {
  const passo::Recording rec = session(passo::sixPositionScript(3, true, 3, 4));
  auto accel = passo::calibrateAccelerometer(rec);
  for (auto _ : state) benchmark::DoNotOptimize(passo::calibrateGyroscope(rec, accel->calibration));
  state.counters["session_s"] = rec.durationS();
}
BENCHMARK(BM_CalibrateGyroFerraris)->Unit(benchmark::kMillisecond);

void BM_CalibrateMag60s(benchmark::State& state) {
  const passo::Recording rec = session(passo::magRotationScript(3, 60));
  for (auto _ : state) benchmark::DoNotOptimize(passo::calibrateMagnetometer(rec));
  state.counters["session_s"] = rec.durationS();
}
BENCHMARK(BM_CalibrateMag60s)->Unit(benchmark::kMillisecond);

}  // namespace
