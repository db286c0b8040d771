#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/error.h"
#include "estimation/recording.h"

namespace passo {

// Orientation alone, for any placement and for live views: sensor to nav (ENU when a magnetometer fixes
// heading), from gyro integration aided by gravity and by the magnetic field. Aiding is used only when
// it can be trusted: gravity when |f| is close to g (no acceleration), the field when its strength and
// dip match the site's (no ferrous disturbance), the seed's "in-line compensation of magnetic errors".
struct OrientationSettings {
  double gravityMps2 = 9.81;
  double accelToleranceMps2 = 0.6;     // | |f| - g | beyond this: the sensor accelerates, gravity unusable
  double magStrengthTolerance = 0.05;  // relative to the reference field strength
  double magDipToleranceDeg = 3;
  // Complementary filter (Mahony, Hamel, Pflimlin 2008, "Nonlinear complementary filters on SO(3)").
  double gravityGain = 1.0;  // 1/s
  double magGain = 0.5;      // 1/s
  double biasGain = 0.05;    // integral gain, 1/s^2
  // Quaternion EKF (error state: attitude, gyro bias).
  double gyrNoise = 0.3 * 3.14159265358979 / 180;  // rad/s per sqrt(Hz)
  double gyrBiasWalk = 1e-4;                       // rad/s per sqrt(s)
  double gravitySigma = 0.05;                      // on the unit gravity direction
  double headingSigmaRad = 3 * 3.14159265358979 / 180;
};

enum class OrientationMethod { Complementary, Ekf };

struct OrientationEstimate {
  std::vector<Eigen::Quaterniond> sensorToNav;
  bool headingFromMagnetometer = false;
  std::size_t gravityUpdates = 0;
  std::size_t gravityRejected = 0;
  std::size_t magUpdates = 0;
  std::size_t magRejected = 0;
};

// Initial alignment on the first 0.5 s (tilt from gravity, heading from the field), then the chosen
// filter over the whole recording. Expects SI units.
Result<OrientationEstimate> estimateOrientation(const Recording& si, OrientationMethod method,
                                                const OrientationSettings& settings = {});

}  // namespace passo
