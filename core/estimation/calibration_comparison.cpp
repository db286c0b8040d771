#include "estimation/calibration_comparison.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "estimation/sensor_model.h"

namespace passo {

GainComparison compareGains(const Eigen::Matrix3d& earlierGain, const Eigen::Vector3d& earlierBias,
                            const Eigen::Matrix3d& laterGain, const Eigen::Vector3d& laterBias) {
  const ScaleAndMisalignment a = splitGain(earlierGain);
  const ScaleAndMisalignment b = splitGain(laterGain);
  GainComparison out;
  out.scaleChangePct = 100 * (b.scale - a.scale).cwiseQuotient(a.scale);
  for (int i = 0; i < 3; ++i) {
    const double c = std::clamp(a.misalignment.row(i).dot(b.misalignment.row(i)), -1.0, 1.0);
    out.axisChangeDeg = std::max(out.axisChangeDeg, std::acos(c) * 180 / std::numbers::pi);
  }
  out.biasChangeSi = earlierGain.lu().solve(laterBias - earlierBias);
  return out;
}

}  // namespace passo
