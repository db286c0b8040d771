#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "estimation/accel_calibration.h"
#include "estimation/calibration_sessions.h"
#include "estimation/gyro_calibration.h"
#include "estimation/imu_simulator.h"
#include "estimation/mag_calibration.h"

namespace passo::test {

// A phone carried past the sensor from `from_s` to `to_s` of a magnetometer session (any units): its field
// rises to `share` of the session's own spread (the ellipsoid's largest radius, near enough) and falls
// again, along one direction.
inline void carryAPhonePast(Recording& r, double from_s, double to_s, double share = 0.4) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& m : r.mag) centre += m;
  centre /= static_cast<double>(r.size());
  double radius = 0;
  for (const Eigen::Vector3d& m : r.mag) radius = std::max(radius, (m - centre).norm());
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double t = r.time_s[k];
    if (t <= from_s || t >= to_s) continue;
    r.mag[k] +=
        share * radius * std::sin(std::numbers::pi * (t - from_s) / (to_s - from_s)) * Eigen::Vector3d(0.6, -0.8, 0);
  }
}

// `r` with `count` samples lost from the first one at or after `at_s` (its own clock): a radio link's
// dropped packets, as a hole between the samples either side.
inline Recording withSamplesLost(Recording r, double at_s, std::size_t count) {
  const auto k = std::lower_bound(r.time_s.begin(), r.time_s.end(), at_s) - r.time_s.begin();
  const auto n = static_cast<std::ptrdiff_t>(count);
  r.time_s.erase(r.time_s.begin() + k, r.time_s.begin() + k + n);
  for (auto* channel : {&r.acc, &r.gyr, &r.mag}) {
    if (!channel->empty()) channel->erase(channel->begin() + k, channel->begin() + k + n);
  }
  if (!r.clipped.empty()) r.clipped.erase(r.clipped.begin() + k, r.clipped.begin() + k + n);
  return r;
}

// The unit is calibrated the way a clinic would, through Passo's own calibration of sessions simulated
// for the same unit: 18 free-hand poses (accelerometer), a Ferraris session (gyro turns) and a free
// rotation (magnetometer).
inline Calibration calibrateUnit(std::uint64_t seed) {
  const ImuModel model = randomImuModel(seed);
  const SiteField site;
  const Recording flips =
      simulateImu(sixPositionScript(seed + 100, true).sample(200, site.gravityMps2), model, site, seed + 7);
  const Recording rotation =
      simulateImu(magRotationScript(seed + 200).sample(200, site.gravityMps2), model, site, seed + 8);
  const Recording poses = simulateImu(freeHandScript(seed + 300).sample(200, site.gravityMps2), model, site, seed + 9);
  Calibration cal;
  auto accel = calibrateAccelerometer(poses);
  auto gyro = calibrateGyroscope(flips, accel->calibration);
  MagCalibrationSettings magSettings;
  magSettings.fieldUt = site.fieldUt;
  magSettings.accel = accel->calibration;
  auto mag = calibrateMagnetometer(rotation, magSettings);
  cal.accel = accel->calibration;
  cal.gyro = gyro->calibration;
  cal.mag = mag->calibration;
  return cal;
}

// The Calibration page's own sessions, no turntable: six faces and six edges (accelerometer, and the gyro's
// gain from the turns between them), 30 s at rest (gyro bias) and a free rotation (magnetometer).
// `gyroGainFromFlips` false leaves the gyro at its nominal gain.
inline Calibration calibrateUnitInField(std::uint64_t seed, bool gyroGainFromFlips = true) {
  const ImuModel model = randomImuModel(seed);
  const SiteField site;
  const Recording poses =
      simulateImu(facesAndEdgesScript(seed + 300).sample(200, site.gravityMps2), model, site, seed + 9);
  const Recording rest = simulateImu(restScript(30).sample(200, site.gravityMps2), model, site, seed + 10);
  const Recording rotation =
      simulateImu(magRotationScript(seed + 200).sample(200, site.gravityMps2), model, site, seed + 8);
  Calibration cal;
  cal.accel = calibrateAccelerometer(poses)->calibration;
  cal.gyro = calibrateGyroscope(rest, cal.accel)->calibration;
  if (gyroGainFromFlips) cal.gyro = gyroGainFromFlipSession(poses, *cal.accel, *cal.gyro).value();
  MagCalibrationSettings magSettings;
  magSettings.fieldUt = site.fieldUt;
  magSettings.accel = cal.accel;
  cal.mag = calibrateMagnetometer(rotation, magSettings)->calibration;
  return cal;
}

}  // namespace passo::test
