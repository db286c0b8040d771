#include "estimation/orientation_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "estimation/rotations.h"

namespace passo {

namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

// The field's strength and dip (angle below the horizontal) seen with a given "up" in the sensor frame.
struct FieldShape {
  double strength = 0;
  double dipRad = 0;
};

FieldShape shapeOf(const Eigen::Vector3d& m, const Eigen::Vector3d& upSensor) {
  const double s = m.norm();
  return {s, s > 0 ? std::asin(std::clamp(-m.dot(upSensor) / s, -1.0, 1.0)) : 0.0};
}

bool fieldMatches(const FieldShape& reference, const FieldShape& now, const OrientationSettings& settings) {
  return std::abs(now.strength - reference.strength) <= settings.magStrengthTolerance * reference.strength &&
         std::abs(now.dipRad - reference.dipRad) * 180 / std::numbers::pi <= settings.magDipToleranceDeg;
}

// Heading error of the estimate: the east component of the field in the nav frame (north is +y).
double headingError(const Eigen::Quaterniond& q, const Eigen::Vector3d& m) {
  const Eigen::Vector3d n = q * m;
  return std::atan2(n.x(), n.y());
}

}  // namespace

Result<OrientationEstimate> estimateOrientation(const Recording& si, OrientationMethod method,
                                                const OrientationSettings& settings) {
  const std::size_t n = si.size();
  if (n < 2) return fail("the recording is too short to estimate orientation");
  const double t0 = si.time_s.front();
  Eigen::Vector3d f0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d m0 = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  while (count < n && si.time_s[count] - t0 < 0.5) {
    f0 += si.acc[count];
    if (si.hasMag()) m0 += si.mag[count];
    ++count;
  }
  f0 /= static_cast<double>(count);
  m0 /= static_cast<double>(count);

  OrientationEstimate out;
  Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(f0, kUp);
  const bool useMag = si.hasMag() && m0.norm() > 0;
  FieldShape reference;
  if (useMag) {
    const Eigen::Vector3d m = q * m0;
    q = (Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2 - std::atan2(m.y(), m.x()), kUp)) * q).normalized();
    reference = shapeOf(m0, f0.normalized());
    out.headingFromMagnetometer = true;
  }

  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();
  P.topLeftCorner<3, 3>().diagonal() << 1e-4, 1e-4, useMag ? 1e-3 : 1e-8;
  P.bottomRightCorner<3, 3>().diagonal().setConstant(std::pow(1.0 * std::numbers::pi / 180, 2));

  out.sensorToNav.resize(n);
  out.sensorToNav[0] = q;
  for (std::size_t k = 1; k < n; ++k) {
    const double dt = si.time_s[k] - si.time_s[k - 1];
    if (dt <= 0 || dt > 0.1) {
      out.sensorToNav[k] = q;
      continue;
    }
    const Eigen::Vector3d f = si.acc[k];
    const bool gravityOk = std::abs(f.norm() - settings.gravityMps2) <= settings.accelToleranceMps2;
    const Eigen::Vector3d upSensor = q.conjugate() * kUp;
    bool magOk = false;
    if (useMag) {
      magOk =
          fieldMatches(reference, shapeOf(si.mag[k], gravityOk ? Eigen::Vector3d(f.normalized()) : upSensor), settings);
      ++(magOk ? out.magUpdates : out.magRejected);
    }
    ++(gravityOk ? out.gravityUpdates : out.gravityRejected);
    const Eigen::Vector3d rate = 0.5 * (si.gyr[k - 1] + si.gyr[k]) - bias;

    if (method == OrientationMethod::Complementary) {
      // Mahony: the measured directions pull the estimate by their cross products with the predicted ones.
      Eigen::Vector3d correction = Eigen::Vector3d::Zero();
      if (gravityOk) correction += settings.gravityGain * f.normalized().cross(upSensor);
      if (magOk) {
        // Heading only: the horizontal part of the field, so a magnetic error never tilts the estimate.
        correction += settings.magGain * headingError(q, si.mag[k]) * upSensor;
      }
      bias -= settings.biasGain * correction * dt;
      q = (q * rotationVector((rate + correction) * dt)).normalized();
    } else {
      // Error-state EKF over attitude (nav frame) and gyro bias (Sola 2017): predict, then gravity and
      // heading updates.
      q = (q * rotationVector(rate * dt)).normalized();
      const Eigen::Matrix3d r = q.toRotationMatrix();
      Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Identity();
      F.topRightCorner<3, 3>() = -r * dt;
      P = (F * P * F.transpose()).eval();
      P.topLeftCorner<3, 3>().diagonal().array() += settings.gyrNoise * settings.gyrNoise * dt;
      P.bottomRightCorner<3, 3>().diagonal().array() += settings.gyrBiasWalk * settings.gyrBiasWalk * dt;
      auto inject = [&](const Eigen::Matrix<double, 6, 1>& dx) {
        q = (rotationVector(dx.head<3>()) * q).normalized();
        bias += dx.tail<3>();
      };
      if (gravityOk) {
        // z = f/|f| = R^T up; with R_true = (I + [dtheta]x) R: H_theta = R^T [up]x.
        Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
        H.leftCols<3>() = r.transpose() * skew(kUp);
        const Eigen::Vector3d y = f.normalized() - r.transpose() * kUp;
        const Eigen::Matrix3d S =
            H * P * H.transpose() + Eigen::Matrix3d::Identity() * std::pow(settings.gravitySigma, 2);
        const Eigen::Matrix<double, 6, 3> K = P * H.transpose() * S.inverse();
        inject(K * y);
        P = ((Eigen::Matrix<double, 6, 6>::Identity() - K * H) * P).eval();
      }
      if (magOk) {
        // The field's east component in the nav frame measures the yaw error directly (H selects it).
        const double y = headingError(q, si.mag[k]);
        const Eigen::Matrix<double, 6, 1> pht = P.col(2);
        const Eigen::Matrix<double, 6, 1> K = pht / (P(2, 2) + std::pow(settings.headingSigmaRad, 2));
        inject(K * y);
        P -= K * pht.transpose();
      }
      P = 0.5 * (P + P.transpose()).eval();
    }
    out.sensorToNav[k] = q;
  }
  return out;
}

}  // namespace passo
