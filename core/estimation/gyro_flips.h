#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "estimation/calibration.h"
#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/static_segments.h"

namespace passo {

// The gyro calibrated against the accelerometer's gravity (Tedaldi et al. 2014, "A robust and easy to
// implement method for IMU calibration without external equipments", ICRA): between two still poses the
// gyro's integrated rotation must carry the first pose's gravity onto the second's, both measured by the
// calibrated accelerometer. Over many flips this fixes the gyro's gain and its axes in the
// accelerometer's frame, the frame the navigation integrates both in.

// One motion between still poses whose gravity directions differ by more than 20 degrees: gravity before
// and after (unit, accelerometer frame) and the gyro's bias- and g-corrected counts over it.
struct GyroFlip {
  Eigen::Vector3d before;
  Eigen::Vector3d after;
  std::vector<Eigen::Vector3d> counts;
  std::vector<double> dt_s;
};

// After a fit, gravity carried by the gyro over a flip lands within this of gravity measured.
inline constexpr double kFlipAgreementDeg = 0.15;

std::vector<GyroFlip> gyroFlips(const Recording& session, const std::vector<Segment>& poses,
                                const AccelCalibration& accel, const GyroCalibration& gyro);

// The rotation q of the gyro's axes onto the accelerometer's, its gain kept (rates q G^-1 c); none when
// the flips do not fix it (fewer than two rotation axes) or still disagree with it.
std::optional<Eigen::Matrix3d> gyroAlignmentByFlips(const std::vector<GyroFlip>& flips, const Eigen::Matrix3d& gain);

// The whole gain (scale factors and axes, counts per rad/s), from `gain` as the start. An error saying
// why with fewer than six flips, flips that do not fix it, or flips that still disagree with it.
Result<Eigen::Matrix3d> gyroGainByFlips(const std::vector<GyroFlip>& flips, const Eigen::Matrix3d& gain);

}  // namespace passo
