#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace passo {

// Ground-truth motion of a sensor, kinematically consistent by construction: every sample's angular
// rate and specific force are the exact derivatives of one smooth pose trajectory.
struct MotionSample {
  double time_s = 0;
  Eigen::Quaterniond sensorToNav = Eigen::Quaterniond::Identity();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();          // nav frame, z up
  Eigen::Vector3d angularRate_radps = Eigen::Vector3d::Zero();   // sensor frame
  Eigen::Vector3d specificForce_mps2 = Eigen::Vector3d::Zero();  // sensor frame: R^T (a + g z)
};

// A scripted rotation of a sensor that stays in place (calibration manoeuvres): holds, and rotations
// about one sensor axis with minimum-jerk timing (Flash & Hogan 1985), so rate and acceleration are
// smooth and start and end at zero. The sensor origin does not move.
class MotionScript {
 public:
  explicit MotionScript(const Eigen::Quaterniond& start = Eigen::Quaterniond::Identity());

  MotionScript& hold(double duration_s);
  // Rotates by `angle_rad` about `axisSensor` (a sensor-frame axis, fixed during the move).
  MotionScript& rotate(const Eigen::Vector3d& axisSensor, double angle_rad, double duration_s);
  // Rotates along the shortest path to `target` (sensor to nav).
  MotionScript& rotateTo(const Eigen::Quaterniond& target, double duration_s);

  [[nodiscard]] const Eigen::Quaterniond& current() const { return m_current; }
  [[nodiscard]] double duration_s() const;

  // Samples the script at `rateHz`; gravity along -z of magnitude `gravity` (f = R^T (0, 0, g)).
  [[nodiscard]] std::vector<MotionSample> sample(double rateHz, double gravity) const;

 private:
  struct Step {
    double duration_s;
    Eigen::Quaterniond start;
    Eigen::Vector3d axis;  // unit, sensor frame
    double angle_rad;      // 0 for a hold
  };
  std::vector<Step> m_steps;
  Eigen::Quaterniond m_current;
};

}  // namespace passo
