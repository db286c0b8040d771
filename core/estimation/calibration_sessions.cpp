#include "estimation/calibration_sessions.h"

#include <array>
#include <numbers>
#include <random>

#include "estimation/imu_simulator.h"

namespace passo {

namespace {

constexpr double kRad = std::numbers::pi / 180;

// Sensor to nav such that sensor axis `axis` (signed, 0..2) points up, at heading `yaw`.
Eigen::Quaterniond faceUp(int axis, bool positive, double yaw) {
  const Eigen::Vector3d sensorAxis = Eigen::Vector3d::Unit(axis) * (positive ? 1.0 : -1.0);
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) *
         Eigen::Quaterniond::FromTwoVectors(sensorAxis, Eigen::Vector3d::UnitZ());
}

Eigen::Quaterniond smallTilt(std::mt19937_64& rng, double maxDeg) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d v = drawVector(u, rng);
  return Eigen::Quaterniond(Eigen::AngleAxisd(maxDeg * kRad * std::abs(u(rng)), v.normalized()));
}

}  // namespace

MotionScript sixPositionScript(std::uint64_t seed, bool turns, double poseErrorDeg, double hold_s) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  // One draw order on every compiler (the operands of * are evaluated in an unspecified order): the yaw first.
  auto pose = [&](int axis, bool positive) {
    const double turn = yaw(rng);
    return smallTilt(rng, poseErrorDeg) * faceUp(axis, positive, turn);
  };
  MotionScript script(pose(2, true));
  script.hold(hold_s);
  // +z, -z, +x, -x, +y, -y, as one flips a box on a table.
  const std::array<std::pair<int, bool>, 6> order{
      {{2, true}, {2, false}, {0, true}, {0, false}, {1, true}, {1, false}}};
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto [axis, positive] = order[k];
    if (k > 0) {
      script.rotateTo(pose(axis, positive), 2.0);
      script.hold(hold_s);
    }
    if (turns && positive) {
      // A full turn about the vertical sensor axis, then still again.
      script.rotate(Eigen::Vector3d::Unit(axis), 2 * std::numbers::pi, 4.0);
      script.hold(hold_s);
    }
  }
  return script;
}

MotionScript facesAndEdgesScript(std::uint64_t seed, double poseErrorDeg, double hold_s) {
  MotionScript script = sixPositionScript(seed, false, poseErrorDeg, hold_s);
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  // Resting on an edge: the two faces' normals either side of it 45 degrees from up.
  const std::array<Eigen::Vector3d, 6> edges{{{1, 1, 0}, {-1, 0, 1}, {0, -1, -1}, {1, 0, -1}, {-1, 1, 0}, {0, 1, 1}}};
  for (const Eigen::Vector3d& edge : edges) {
    const Eigen::Quaterniond pose = Eigen::Quaterniond(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ())) *
                                    Eigen::Quaterniond::FromTwoVectors(edge.normalized(), Eigen::Vector3d::UnitZ());
    script.rotateTo(smallTilt(rng, poseErrorDeg) * pose, 2.0);
    script.hold(hold_s);
  }
  return script;
}

MotionScript freeHandScript(std::uint64_t seed, int poses, double hold_s) {
  std::mt19937_64 rng(seed);
  MotionScript script(randomOrientation(rng));
  script.hold(hold_s);
  for (int k = 1; k < poses; ++k) {
    script.rotateTo(randomOrientation(rng), 1.5);
    script.hold(hold_s);
  }
  return script;
}

MotionScript restScript(double duration_s) {
  MotionScript script;
  script.hold(duration_s);
  return script;
}

MotionScript magRotationScript(std::uint64_t seed, double duration_s) {
  std::mt19937_64 rng(seed);
  MotionScript script(randomOrientation(rng));
  script.hold(1.0);
  while (script.duration_s() < duration_s) script.rotateTo(randomOrientation(rng), 1.2);
  return script;
}

MotionScript checkPosesScript(std::uint64_t seed, int poses, double hold_s) {
  return freeHandScript(seed ^ 0x9e3779b97f4a7c15ULL, poses, hold_s);
}

}  // namespace passo
