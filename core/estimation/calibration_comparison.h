#pragma once

#include <Eigen/Core>

#include "estimation/calibration.h"

namespace passo {

// How a sensor unit's calibration changed between two sessions (the seed: "frequent calibrations are
// needed for body-fixed sensors"; scale drift is usually small, bias drift is not).
struct GainComparison {
  Eigen::Vector3d scaleChangePct = Eigen::Vector3d::Zero();  // per axis, later relative to earlier
  double axisChangeDeg = 0;                                  // largest rotation of a sensitive axis
  Eigen::Vector3d biasChangeSi = Eigen::Vector3d::Zero();    // in m/s^2, rad/s or uT (earlier's scale)
};

GainComparison compareGains(const Eigen::Matrix3d& earlierGain, const Eigen::Vector3d& earlierBias,
                            const Eigen::Matrix3d& laterGain, const Eigen::Vector3d& laterBias);

inline GainComparison compare(const AccelCalibration& earlier, const AccelCalibration& later) {
  return compareGains(earlier.gain, earlier.bias, later.gain, later.bias);
}
inline GainComparison compare(const GyroCalibration& earlier, const GyroCalibration& later) {
  return compareGains(earlier.gain, earlier.bias, later.gain, later.bias);
}
inline GainComparison compare(const MagCalibration& earlier, const MagCalibration& later) {
  return compareGains(earlier.softIron, earlier.hardIron, later.softIron, later.hardIron);
}

}  // namespace passo
