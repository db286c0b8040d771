// The stance detector (SHOE, Skog et al. 2010) and its threshold adapting to walking speed, on synthetic
// gait cycles whose stillness is known exactly.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "estimation/live_gait.h"
#include "estimation/zero_velocity.h"

namespace passo {
namespace {

// Gait cycles at 200 Hz: a swing whose angular rate rises to `swingPeak_radps` and falls back (the foot
// accelerating through it), then a foot-flat that keeps rolling at `residual_radps` with the accelerometer
// reading gravity alone.
Recording gaitCycles(double cycle_s, double swingPeak_radps, double residual_radps, int cycles) {
  const double fs = 200, stance_s = 0.35 * cycle_s, swing_s = cycle_s - stance_s;
  Recording r;
  auto add = [&](const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr) {
    r.time_s.push_back(static_cast<double>(r.time_s.size()) / fs);
    r.acc.push_back(acc);
    r.gyr.push_back(gyr);
  };
  for (int k = 0; k < static_cast<int>(fs); ++k) add({0, 0, kStandardGravity}, {0, 0, 0});  // standing
  for (int c = 0; c < cycles; ++c) {
    for (int k = 0; k < static_cast<int>(swing_s * fs); ++k) {
      const double s = std::sin(std::numbers::pi * k / (swing_s * fs));
      add({15 * s, 0, kStandardGravity + 10 * s}, {0, swingPeak_radps * s * s, 0});
    }
    for (int k = 0; k < static_cast<int>(stance_s * fs); ++k) add({0, 0, kStandardGravity}, {residual_radps, 0, 0});
  }
  for (int k = 0; k < static_cast<int>(fs); ++k) add({0, 0, kStandardGravity}, {0, 0, 0});
  return r;
}

std::size_t stancesFound(const Recording& r, const ZeroVelocitySettings& settings) {
  return stancesOf(detectZeroVelocity(r, settings)).size();
}

// A brisk walk (swings peaking at 16 rad/s) whose foot keeps rolling at 0.6 rad/s through its foot-flats:
// the threshold of a normal walk sees no stance at all, the adaptive one sees every one and none in a
// swing. A slow walk (8 rad/s) that rolls as much is not loosened: its foot-flats are not that restless.
TEST(ZeroVelocity, TheThresholdAdaptsToWalkingSpeed) {
  const int cycles = 12;
  ZeroVelocitySettings fixed;
  fixed.adaptiveAboveRadps = 0;
  const ZeroVelocitySettings adaptive;

  const Recording brisk = gaitCycles(0.8, 16, 0.6, cycles);
  EXPECT_EQ(stancesFound(brisk, fixed), 2u);              // only the standing at both ends
  EXPECT_EQ(stancesFound(brisk, adaptive), cycles + 1u);  // the last foot-flat joins the final standing
  const Recording slow = gaitCycles(1.3, 8, 0.6, cycles);
  EXPECT_EQ(stancesFound(slow, adaptive), 2u);

  // A quieter foot-flat (0.3 rad/s) is found at either speed, with either threshold.
  EXPECT_EQ(stancesFound(gaitCycles(0.8, 16, 0.3, cycles), fixed), cycles + 1u);
  EXPECT_EQ(stancesFound(gaitCycles(1.3, 8, 0.3, cycles), adaptive), cycles + 1u);
}

// Samples a detector calls still inside the swings of gaitCycles(cycle_s, ...): the swing's slow start
// (and end) taken for foot-flat, where the sensor already moves.
std::size_t stillInSwings(const Recording& r, double cycle_s, const ZeroVelocitySettings& settings) {
  const std::vector<bool> still = detectZeroVelocity(r, settings);
  const double fs = 200, stance_s = 0.35 * cycle_s;
  const auto swing = static_cast<std::size_t>((cycle_s - stance_s) * fs);
  const auto stance = static_cast<std::size_t>(stance_s * fs);
  std::size_t n = 0;
  for (std::size_t begin = 200; begin + swing + stance <= still.size(); begin += swing + stance) {
    for (std::size_t k = begin; k < begin + swing; ++k) n += still[k] ? 1 : 0;
  }
  return n;
}

// A slow walk (swings peaking at 3 rad/s, 1.7 s cycles): its swing starts and ends slowly, and under the fixed
// threshold the detector takes 7 samples (35 ms) of each swing for foot-flat; under its lowered threshold none.
// But the threshold is never held under four times the stance's own stillness: a foot-flat rolling at 0.3 rad/s
// (over the lowered threshold) is still found, and is lost when that floor is taken away.
TEST(ZeroVelocity, ASlowWalksFootFlatEndsWhereItsSwingStarts) {
  const int cycles = 8;
  ZeroVelocitySettings fixed;
  fixed.adaptiveBelowRadps = 0;
  const ZeroVelocitySettings adaptive;
  const Recording quiet = gaitCycles(1.7, 3, 0, cycles);
  EXPECT_EQ(stancesFound(quiet, fixed), cycles + 1u);
  EXPECT_EQ(stancesFound(quiet, adaptive), cycles + 1u);
  const std::size_t before = stillInSwings(quiet, 1.7, fixed), after = stillInSwings(quiet, 1.7, adaptive);
  std::printf("[ figures ] slow walk: still samples in its swings %zu (fixed threshold), %zu (lowered)\n", before,
              after);
  EXPECT_GE(before, static_cast<std::size_t>(cycles) * 4);
  EXPECT_LE(2 * after, before);
  // Fast walks are not lowered: the brisk walk's swings are as before.
  EXPECT_EQ(stillInSwings(gaitCycles(0.8, 16, 0, cycles), 0.8, fixed),
            stillInSwings(gaitCycles(0.8, 16, 0, cycles), 0.8, adaptive));

  const Recording rolling = gaitCycles(1.7, 3, 0.3, cycles);
  EXPECT_EQ(stancesFound(rolling, adaptive), cycles + 1u);
  ZeroVelocitySettings noFloor;
  noFloor.noiseFloorFactor = 0;
  EXPECT_EQ(stancesFound(rolling, noFloor), 2u);  // only the standing at both ends
}

std::size_t stridesCountedLive(const Recording& r, const LiveStrideCounter::Settings& settings) {
  LiveStrideCounter counter(settings);
  for (std::size_t i = 0; i < r.size(); ++i) counter.add(r.time_s[i], r.acc[i], r.gyr[i]);
  return counter.strides();
}

// The Recording screen's live count adapts the same way, from the swing before each foot-flat: the brisk
// walk's foot rolling at 0.7 rad/s (over the fixed 0.6) is counted, the slow walk rolling as much is not.
TEST(LiveStrideCounter, AdaptsToWalkingSpeedAsTheStanceDetectorDoes) {
  const int cycles = 12;
  LiveStrideCounter::Settings fixed;
  fixed.adaptiveAboveRadps = 0;
  const LiveStrideCounter::Settings adaptive;

  const Recording brisk = gaitCycles(0.8, 16, 0.7, cycles);
  EXPECT_EQ(stridesCountedLive(brisk, fixed), 1u);  // only the standing at the end closes a stride
  EXPECT_EQ(stridesCountedLive(brisk, adaptive), static_cast<std::size_t>(cycles));
  EXPECT_EQ(stridesCountedLive(gaitCycles(1.3, 8, 0.7, cycles), adaptive), 1u);

  EXPECT_EQ(stridesCountedLive(gaitCycles(0.8, 16, 0.3, cycles), fixed), static_cast<std::size_t>(cycles));
  EXPECT_EQ(stridesCountedLive(gaitCycles(1.3, 8, 0.3, cycles), adaptive), static_cast<std::size_t>(cycles));
}

}  // namespace
}  // namespace passo
