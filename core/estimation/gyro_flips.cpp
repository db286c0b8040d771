#include "estimation/gyro_flips.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "estimation/rotations.h"

namespace passo {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr std::size_t kMinFlipsForGain = 6;  // two constraints each, for nine unknowns with margin

Eigen::Matrix3d rotationMatrix(const Eigen::Vector3d& r) {
  return rotationVector(r).toRotationMatrix();
}

// The flip's rotation (end pose to start pose) with rates = toRate c.
Eigen::Matrix3d flipRotation(const GyroFlip& f, const Eigen::Matrix3d& toRate) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Identity();
  for (std::size_t i = 0; i < f.counts.size(); ++i) c = c * rotationMatrix(toRate * f.counts[i] * f.dt_s[i]);
  return c;
}

// r = after - C^T before for every flip, C from `rotations`.
Eigen::VectorXd residuals(const std::vector<GyroFlip>& flips, const std::vector<Eigen::Matrix3d>& rotations) {
  Eigen::VectorXd r(3 * static_cast<Eigen::Index>(flips.size()));
  for (std::size_t k = 0; k < flips.size(); ++k) {
    r.segment<3>(3 * static_cast<Eigen::Index>(k)) = flips[k].after - rotations[k].transpose() * flips[k].before;
  }
  return r;
}

double rmsDeg(const Eigen::VectorXd& r) {
  return r.norm() / std::sqrt(static_cast<double>(r.size()) / 3) * kDeg;
}

// Gauss-Newton on `params` (numeric Jacobian): `rotationsOf(params)` gives every flip's rotation. An
// error when a direction of the parameters is not seen by the flips (the Jacobian's smallest singular
// value below `minSingular`), or when they disagree after the fit.
template <int N, typename RotationsOf>
Result<Eigen::Matrix<double, N, 1>> fit(const std::vector<GyroFlip>& flips, RotationsOf rotationsOf,
                                        double minSingular) {
  Eigen::Matrix<double, N, 1> p = Eigen::Matrix<double, N, 1>::Zero();
  for (int iteration = 0; iteration < 15; ++iteration) {
    const Eigen::VectorXd r = residuals(flips, rotationsOf(p));
    Eigen::MatrixXd jacobian(r.size(), N);
    constexpr double h = 1e-7;
    for (int j = 0; j < N; ++j) {
      Eigen::Matrix<double, N, 1> q = p;
      q(j) += h;
      jacobian.col(j) = (residuals(flips, rotationsOf(q)) - r) / h;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
    if (svd.singularValues()(N - 1) < minSingular) {
      return fail(
          "the moves between the poses do not turn the sensor about every axis (turn it over different "
          "edges between the poses)");
    }
    const Eigen::Matrix<double, N, 1> step = -svd.solve(r);
    p += step;
    if (step.norm() < 1e-10) break;
  }
  if (const double rms = rmsDeg(residuals(flips, rotationsOf(p))); rms > kFlipAgreementDeg) {
    std::ostringstream why;
    why.precision(2);
    why << std::fixed << "the gyro's turns and the accelerometer's gravity disagree by " << rms << " deg RMS over the "
        << flips.size() << " moves between the poses (at most " << kFlipAgreementDeg
        << "): a pose not still, or an accelerometer calibrated from too few poses";
    return fail(why.str());
  }
  return p;
}

}  // namespace

std::vector<GyroFlip> gyroFlips(const Recording& session, const std::vector<Segment>& poses,
                                const AccelCalibration& accel, const GyroCalibration& gyro) {
  std::vector<GyroFlip> flips;
  // A move with samples lost in it (a gap, as analyzeTiming finds them) cannot be integrated: its turn is
  // left out, and the other moves give the gain (0.3 s lost at a move's fastest turn put the fit 0.49 deg
  // RMS out of agreement, and the gain was refused).
  const std::vector<Gap> gaps = analyzeTiming(session.time_s).gaps;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    GyroFlip f;
    f.before = applyAccel(accel, segmentMean(session.acc, poses[k])).normalized();
    f.after = applyAccel(accel, segmentMean(session.acc, poses[k + 1])).normalized();
    if (f.before.dot(f.after) > std::cos(20.0 / kDeg)) continue;
    const bool acrossGap = std::any_of(gaps.begin(), gaps.end(), [&](const Gap& g) {
      return g.beforeIndex >= poses[k].end && g.beforeIndex < poses[k + 1].begin;
    });
    if (acrossGap) continue;
    for (std::size_t i = poses[k].end; i < poses[k + 1].begin && i + 1 < session.size(); ++i) {
      Eigen::Vector3d c = session.gyr[i] - gyro.bias;
      if (gyro.gSensitivity) c -= *gyro.gSensitivity * applyAccel(accel, session.acc[i]);
      f.counts.push_back(c);
      f.dt_s.push_back(session.time_s[i + 1] - session.time_s[i]);
    }
    flips.push_back(std::move(f));
  }
  return flips;
}

std::optional<Eigen::Matrix3d> gyroAlignmentByFlips(const std::vector<GyroFlip>& flips, const Eigen::Matrix3d& gain) {
  if (flips.size() < 2) return std::nullopt;
  // The gyro's own rotations once; turned by q they are q C q^T.
  const Eigen::Matrix3d toRate = gain.inverse();
  std::vector<Eigen::Matrix3d> own;
  for (const GyroFlip& f : flips) own.push_back(flipRotation(f, toRate));
  auto rotationsOf = [&](const Eigen::Vector3d& angle) {
    const Eigen::Matrix3d q = rotationMatrix(angle);
    std::vector<Eigen::Matrix3d> out;
    for (const Eigen::Matrix3d& c : own) out.push_back(q * c * q.transpose());
    return out;
  };
  auto angle = fit<3>(flips, rotationsOf, 0.3);
  if (!angle) return std::nullopt;  // the turns' own gain is kept, whatever the reason
  return rotationMatrix(*angle);
}

Result<Eigen::Matrix3d> gyroGainByFlips(const std::vector<GyroFlip>& flips, const Eigen::Matrix3d& gain) {
  if (flips.size() < kMinFlipsForGain) {
    return fail(std::to_string(flips.size()) + " moves between still poses turned the sensor by 20 deg or more; " +
                std::to_string(kMinFlipsForGain) + " are needed (six faces alone give five: add the edges)");
  }
  // Rates (I + P) G^-1 c, P's nine entries the parameters: relative changes of scale, axes and rotation.
  const Eigen::Matrix3d toRate = gain.inverse();
  auto rotationsOf = [&](const Eigen::Matrix<double, 9, 1>& p) {
    const Eigen::Matrix3d m = (Eigen::Matrix3d::Identity() + Eigen::Map<const Eigen::Matrix3d>(p.data())) * toRate;
    std::vector<Eigen::Matrix3d> out;
    for (const GyroFlip& f : flips) out.push_back(flipRotation(f, m));
    return out;
  };
  auto p = fit<9>(flips, rotationsOf, 0.1);
  if (!p) return tl::unexpected(p.error());
  return Eigen::Matrix3d(
      ((Eigen::Matrix3d::Identity() + Eigen::Map<const Eigen::Matrix3d>(p->data())) * toRate).inverse());
}

}  // namespace passo
