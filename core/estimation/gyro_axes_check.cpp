#include "estimation/gyro_axes_check.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

namespace passo {

namespace {

constexpr double kMismatchRatio = 3;
constexpr double kMismatchMps = 1.0;
constexpr std::size_t kMaxMovements = 30;  // enough to tell, and the check stays cheap on an hour
constexpr double kMaxMovementS = 3;        // longer is no stride: its drift says nothing of the axes

// The median speed at which the movements between consecutive stances reach the next stance, navigated
// from rest with the gyroscope read through `axes`: the start's attitude from its stance's mean specific
// force (heading arbitrary), the velocity the specific force less gravity, integrated.
double medianArrivalSpeed(const Recording& si, const std::vector<Stance>& stances, const Eigen::Matrix3d& axes) {
  std::vector<double> speeds;
  for (std::size_t i = 0; i + 1 < stances.size() && speeds.size() < kMaxMovements; ++i) {
    const std::size_t from = stances[i].last, to = stances[i + 1].first;
    if (si.time_s[to] - si.time_s[from] > kMaxMovementS) continue;
    Eigen::Vector3d still = Eigen::Vector3d::Zero();
    for (std::size_t k = stances[i].first; k <= from; ++k) still += si.acc[k];
    still /= static_cast<double>(from - stances[i].first + 1);
    Eigen::Quaterniond sensorToNav = Eigen::Quaterniond::FromTwoVectors(still, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d gravity(0, 0, still.norm());  // the sensor's own 1 g: a gain error is not the axes
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t k = from; k < to; ++k) {
      const double dt = si.time_s[k + 1] - si.time_s[k];
      v += (sensorToNav * si.acc[k] - gravity) * dt;
      const Eigen::Vector3d w = axes * si.gyr[k];
      if (const double angle = w.norm() * dt; angle > 0) {
        sensorToNav = (sensorToNav * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()))).normalized();
      }
    }
    speeds.push_back(v.norm());
  }
  if (speeds.empty()) return NAN;
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
  return speeds[speeds.size() / 2];
}

// The 48 signed permutations of three axes, the identity first.
std::vector<Eigen::Matrix3d> signedPermutations() {
  constexpr std::array<std::array<int, 3>, 6> orders{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  std::vector<Eigen::Matrix3d> all;
  for (const auto& order : orders) {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) p(i, order[static_cast<std::size_t>(i)]) = (signs >> i & 1) ? -1 : 1;
      all.push_back(p);
    }
  }
  return all;
}

}  // namespace

std::optional<GyroAxesMismatch> gyroAxesMismatch(const Recording& si, const std::vector<Stance>& stances) {
  const std::vector<Eigen::Matrix3d> candidates = signedPermutations();
  const double asRecorded = medianArrivalSpeed(si, stances, candidates.front());
  if (!std::isfinite(asRecorded)) return std::nullopt;
  GyroAxesMismatch best{candidates.front(), asRecorded, asRecorded};
  for (std::size_t c = 1; c < candidates.size(); ++c) {
    const double speed = medianArrivalSpeed(si, stances, candidates[c]);
    if (speed < best.remappedMps) {
      best.axes = candidates[c];
      best.remappedMps = speed;
    }
  }
  const bool clearlyBetter =
      best.remappedMps * kMismatchRatio < asRecorded && asRecorded - best.remappedMps > kMismatchMps;
  if (!clearlyBetter) return std::nullopt;
  return best;
}

std::string describeAxes(const Eigen::Matrix3d& axes) {
  std::string out = "(";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (axes(i, j) == 0) continue;
      if (i > 0) out += ", ";
      if (axes(i, j) < 0) out += '-';
      out += static_cast<char>('x' + j);
    }
  }
  return out + ")";
}

}  // namespace passo
