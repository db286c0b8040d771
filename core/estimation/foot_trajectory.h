#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/zero_velocity.h"

namespace passo {

// Stride-wise strapdown integration of a foot-mounted IMU with zero-velocity resets: the seed's
// "Pedestrian mechanization" (Sabatini 2005, Sabatini's lecture, "Stride and heading determination"):
// orientation from the gyro, tilt re-aligned on gravity while the foot is still, velocity integrated
// during swing only and its drift removed linearly between two stances, position integrated from it.
// This is the first, forward-backward-free method; the error-state Kalman filter replaces it.
struct FootTrajectorySettings {
  ZeroVelocitySettings zeroVelocity;
  double tiltGainPerS = 2.0;        // Mahony-style proportional gain on the gravity error at stance, 1/s
  double maxIntegrationGapS = 0.1;  // intervals longer than this are gaps: never integrated across
};

struct FootTrajectory {
  std::vector<double> time_s;               // from the first sample
  std::vector<Eigen::Vector3d> position_m;  // navigation frame: x first stride heading, z up
  std::vector<Eigen::Vector3d> velocity_mps;
  std::vector<Eigen::Quaterniond> sensorToNav;  // rotation of sensor-frame vectors into the nav frame
  std::vector<bool> stationary;

  [[nodiscard]] std::size_t stanceCount() const;
  [[nodiscard]] double pathLengthM() const;  // horizontal length of the path
};

// Expects SI units. Fails when the recording never stands still (no zero-velocity period to align on).
Result<FootTrajectory> trackFoot(const Recording& si, const FootTrajectorySettings& settings = {});

}  // namespace passo
