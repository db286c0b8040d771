#include "estimation/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace passo {

ScaleAndMisalignment splitGain(const Eigen::Matrix3d& gain) {
  ScaleAndMisalignment out;
  constexpr double kDeg = 180.0 / std::numbers::pi;
  for (int i = 0; i < 3; ++i) out.scale[i] = gain.row(i).norm();
  out.misalignment = out.scale.cwiseInverse().asDiagonal() * gain;
  for (int i = 0; i < 3; ++i) {
    // Sign-agnostic: a gain of -I (an axis wired backwards) is not a misalignment of 180 degrees.
    out.axisAngleDeg[i] = std::acos(std::clamp(std::abs(out.misalignment(i, i)), 0.0, 1.0)) * kDeg;
  }
  const auto pairAngle = [&](int a, int b) {
    const double c = std::abs(out.misalignment.row(a).dot(out.misalignment.row(b)));
    return 90.0 - std::acos(std::clamp(c, 0.0, 1.0)) * kDeg;
  };
  out.nonOrthogonalityDeg = Eigen::Vector3d(pairAngle(1, 2), pairAngle(0, 2), pairAngle(0, 1));
  return out;
}

}  // namespace passo
