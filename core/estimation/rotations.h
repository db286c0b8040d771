#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace passo {

// The rotation of a rotation vector r (axis r / |r|, angle |r|): exact for a constant rate w over dt with
// r = w dt. Identity for |r| below 1e-15.
inline Eigen::Quaterniond rotationVector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
}

// The cross-product matrix: skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace passo
