#pragma once

#include <vector>

#include "estimation/recording.h"

namespace passo {

// Stance (zero-velocity) detection for a foot-mounted IMU.
// ZUPT detector: Skog, Handel, Nilsson, Rantakokko 2010, "Zero-velocity detection: an algorithm
// evaluation", SHOE (stance hypothesis optimal estimation) statistic:
//   T_k = 1/W sum_window ( |f - g fbar/|fbar||^2 / sigma_a^2 + |w|^2 / sigma_w^2 ),  stance when T_k < gamma.
struct ZeroVelocitySettings {
  double accNoiseMps2 = 0.4;              // sigma_a, m/s^2: accelerometer noise plus foot vibration at stance
  double gyrNoiseRadps = 0.2;             // sigma_w, rad/s
  double windowS = 0.03;                  // W as a duration, s, so the detector behaves the same at any rate
  double threshold = 8.0;                 // gamma, dimensionless
  double minStanceS = 0.05;               // shorter still stretches are not a physical foot-flat
  double startMarginS = 0.0;              // dropped from the start of each stance after a swing
  double endMarginS = 0.0;                // dropped from the end of each stance before a swing
  double maxPauseS = 0.4;                 // a break in a stance this short, with no swing in it, is bridged
  double swingRateRadps = 1.5;            // a swing turns the foot faster; a foot settling within its foot-flat not
  double gravityMps2 = kStandardGravity;  // g used in the statistic
};

// One flag per sample: true where the foot is still. Expects SI units.
std::vector<bool> detectZeroVelocity(const Recording& si, const ZeroVelocitySettings& settings = {});

}  // namespace passo
