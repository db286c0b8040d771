#include "estimation/foot_frame.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace passo {

FootFrame estimateFootFrame(const Recording& si, const std::vector<bool>& stationary, const NavigationSolution& nav) {
  FootFrame frame;
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < si.size(); ++k) {
    if (stationary[k]) up += nav.sensorToNav[k].conjugate() * Eigen::Vector3d::UnitZ();
  }
  frame.up = up.normalized();

  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - frame.up * frame.up.transpose();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double total = 0;
  for (std::size_t k = 0; k < si.size(); ++k) {
    if (stationary[k]) continue;
    scatter += across * si.gyr[k] * si.gyr[k].transpose() * across;
    total += si.gyr[k].squaredNorm();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  Eigen::Vector3d lateral = eig.eigenvectors().col(2);
  frame.sagittalShare = total > 0 ? eig.eigenvalues()[2] / total : 0;

  // Forward is where the foot goes: the stance-to-stance displacements, seen from the sensor at stance.
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  std::size_t previous = si.size();
  for (std::size_t k = 1; k < si.size(); ++k) {
    if (!stationary[k] || stationary[k - 1]) continue;
    if (previous < si.size()) {
      const Eigen::Vector3d d = nav.position_m[k] - nav.position_m[previous];
      if (d.head<2>().norm() > 0.2) travel += nav.sensorToNav[k].conjugate() * (d / d.norm());
    }
    previous = k;
  }
  if (lateral.cross(frame.up).dot(travel) < 0) lateral = -lateral;
  frame.left = lateral.normalized();
  frame.forward = frame.left.cross(frame.up).normalized();
  return frame;
}

std::vector<double> pitchRate(const Recording& si, const FootFrame& frame) {
  std::vector<double> rate(si.size());
  for (std::size_t k = 0; k < si.size(); ++k) rate[k] = -si.gyr[k].dot(frame.left);
  return rate;
}

std::vector<double> pitchAngle(const NavigationSolution& nav, const FootFrame& frame) {
  std::vector<double> angle(nav.sensorToNav.size());
  for (std::size_t k = 0; k < angle.size(); ++k) {
    const Eigen::Vector3d x = nav.sensorToNav[k] * frame.forward;
    angle[k] = std::atan2(x.z(), x.head<2>().norm());
  }
  return angle;
}

double footHeading(const NavigationSolution& nav, const FootFrame& frame, std::size_t sample) {
  const Eigen::Vector3d x = nav.sensorToNav[sample] * frame.forward;
  return std::atan2(x.y(), x.x());
}

}  // namespace passo
