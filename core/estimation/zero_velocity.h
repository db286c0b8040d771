#pragma once

#include <optional>
#include <vector>

#include "estimation/gait_events.h"
#include "estimation/recording.h"

namespace passo {

// Stance (zero-velocity) detection for a foot-mounted IMU, by one of two detectors:
// - SHOE (the default): Skog, Handel, Nilsson, Rantakokko 2010, "Zero-velocity detection: an algorithm
//   evaluation", the stance hypothesis optimal estimation statistic
//   T_k = 1/W sum_window ( |f - g fbar/|fbar||^2 / sigma_a^2 + |w|^2 / sigma_w^2 ),  stance when T_k < gamma;
// - the seed's gait-phase detector on the gyroscope alone (Sabatini et al. 2005): the foot enters its
//   foot-flat when its angular rate falls to TH_FS and leaves it at heel-off, when the rate rises past
//   TH_HO. The hysteresis keeps a foot settling within its foot-flat from ending it. Sabatini thresholds
//   the pitch rate; this takes the whole angular rate (a foot-flat is still about every axis), averaged
//   over the same window as SHOE.
enum class StanceDetector { Shoe, GyroThreshold };

struct ZeroVelocitySettings {
  StanceDetector detector = StanceDetector::Shoe;
  double footFlatRadps = 0.3;  // TH_FS: at or under this the foot-flat starts
  double heelOffRadps = 0.5;   // TH_HO: past this the foot-flat ends (heel-off)
  double accNoiseMps2 = 0.4;   // sigma_a, m/s^2: accelerometer noise plus foot vibration at stance
  double gyrNoiseRadps = 0.2;  // sigma_w, rad/s
  double windowS = 0.03;       // W as a duration, s, so the detector behaves the same at any rate
  double threshold = 8.0;      // gamma, dimensionless, up to a walk of `adaptiveAboveRadps`
  // Adaptive to walking speed: the faster the walk, the less still the foot gets in its foot-flat (it rolls
  // on), and the best gamma grows with gait speed (Skog et al. 2010; Wahlstrom and Skog 2020 review the
  // adaptive detectors). The swing's peak angular rate measures the speed (it grows with it: 8.3-11 rad/s
  // at the seed's 90-120 steps/min), and the statistic grows with the square of the foot's residual rate:
  // each gait cycle, from one swing's peak to the next, gets gamma (peak / adaptiveAboveRadps)^2 when its
  // swings peak faster than that, at most maxThreshold. Up to 120 steps/min, where gamma was validated, and
  // for any leg segment (slower swings), the threshold is fixed.
  double adaptiveAboveRadps = 11.0;  // 0: a fixed threshold
  double maxThreshold = 80.0;        // ten times gamma: a swing peaking at 35 rad/s
  // And to a slow walk: its heel and toe rockers turn the foot slowly, under the fixed threshold, so a
  // foot-flat found by it starts before the heel rocker ends and ends after the heel has risen, where the
  // sensor already moves, and the filter carries that velocity error through the swing (walk-slow, 0.35 m/s:
  // strides 1.35 cm RMSE and the walk 2.2 % short, 12 mm lower each stride; 0.12 cm and 0.13 % now). A cycle
  // whose swings peak under `adaptiveBelowRadps` gets gamma (peak / adaptiveBelowRadps)^2, as the statistic
  // grows with the square of the rockers' rate; under the seed's slowest cadence (8.3 rad/s at 90 steps/min).
  // But never under `noiseFloorFactor` times the stance's own quietest fifth (the 20th percentile of its
  // statistic), and never lowered past gamma: a foot-flat that is never that still (a real foot rolling in
  // its shoe, a noisy sensor: x-io's are at 1.5-4) keeps the threshold that finds it, like a
  // constant-false-alarm-rate detector.
  double adaptiveBelowRadps = 7.0;  // 0: not lowered
  double noiseFloorFactor = 4.0;
  double minStanceS = 0.05;  // shorter still stretches are not a physical foot-flat
  // Nor are those under this share of their gait cycle (the foot-flat lasts 20-27 % of it in the simulated
  // walks, 24-26 % in x-io's real ones): a slow swing's foot, reversing from plantar- to dorsiflexion before
  // it lands, turns through zero rate and can look still for 0.05 s while it still moves at 0.2 m/s
  // (walk-frail, 0.2 m/s in 2 s strides: 13-24 % short at 100-400 Hz; 0.04-0.08 % now). It bites only in
  // cycles over 1.25 s (4 % of them is minStanceS). Cycles over maxCycleS (a pause) count as maxCycleS.
  double minStanceShare = 0.04;
  double maxCycleS = 2.5;
  double startMarginS = 0.0;              // dropped from the start of each stance after a swing
  double endMarginS = 0.0;                // dropped from the end of each stance before a swing
  double maxPauseS = 0.4;                 // a break in a stance this short, with no swing in it, is bridged
  double swingRateRadps = 1.5;            // a swing turns the foot faster; a foot settling within its foot-flat not
  double gravityMps2 = kStandardGravity;  // g used in the statistic
};

// One flag per sample: true where the foot is still. Expects SI units.
std::vector<bool> detectZeroVelocity(const Recording& si, const ZeroVelocitySettings& settings = {});

// The median share of the gait cycle that the sensor stands still, from each stance to the next, over
// the cycles of walking (at most 3 s: a standing still is not a foot-flat); none for fewer than five.
// A foot stands still through its foot-flat: 20-27 % of the cycle in the simulated walks (90-120
// steps/min, 50-1000 Hz), a median of 24-26 % in x-io's real walks. A thigh is still only at the instants
// its swing reverses (3-8 %, simulated); a shank turns through its stance (0 %, simulated).
std::optional<double> medianStillShare(const Recording& si, const std::vector<Stance>& stances);

}  // namespace passo
