#include "estimation/calibration.h"

#include <numbers>

#include <Eigen/LU>

namespace passo {

Eigen::Vector3d applyAccel(const AccelCalibration& cal, const Eigen::Vector3d& raw) {
  return cal.gain.lu().solve(raw - cal.bias);
}

Eigen::Vector3d applyGyro(const GyroCalibration& cal, const Eigen::Vector3d& raw,
                          const Eigen::Vector3d& calibratedAcc) {
  Eigen::Vector3d corrected = raw - cal.bias;
  if (cal.gSensitivity) corrected -= *cal.gSensitivity * calibratedAcc;
  return cal.gain.lu().solve(corrected);
}

Eigen::Vector3d applyMag(const MagCalibration& cal, const Eigen::Vector3d& raw) {
  return cal.softIron.lu().solve(raw - cal.hardIron);
}

Result<Recording> applyCalibration(const Recording& raw, const Calibration& calibration) {
  // Channels without a calibration block go through the nominal gain (toSi); then the calibrated
  // channels replace them. A calibration applies to the values as the device wrote them.
  Recording nominal = raw;
  if (calibration.accel) nominal.accUnit = Unit::MetresPerSecond2;
  if (calibration.gyro) nominal.gyrUnit = Unit::RadiansPerSecond;
  if (calibration.mag) nominal.magUnit = Unit::Microtesla;
  auto out = toSi(nominal);
  if (!out) return out;
  const std::size_t n = raw.size();
  if (calibration.accel) {
    const auto lu = calibration.accel->gain.lu();
    for (std::size_t i = 0; i < n; ++i) out->acc[i] = lu.solve(raw.acc[i] - calibration.accel->bias);
  }
  if (calibration.gyro) {
    const auto lu = calibration.gyro->gain.lu();
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector3d corrected = raw.gyr[i] - calibration.gyro->bias;
      if (calibration.gyro->gSensitivity) corrected -= *calibration.gyro->gSensitivity * out->acc[i];
      out->gyr[i] = lu.solve(corrected);
    }
  }
  if (calibration.mag && raw.hasMag()) {
    const auto lu = calibration.mag->softIron.lu();
    for (std::size_t i = 0; i < n; ++i) out->mag[i] = lu.solve(raw.mag[i] - calibration.mag->hardIron);
  }
  return out;
}

Calibration twoPointCalibration(const Eigen::Vector3d& plusG, const Eigen::Vector3d& minusG,
                                const Eigen::Vector3d& gyroBias, double gyroCountsPerDegS, double gravity) {
  Calibration cal;
  AccelCalibration accel;
  accel.bias = (plusG + minusG) / 2;
  accel.gain = ((plusG - minusG) / (2 * gravity)).asDiagonal();
  accel.method = "two-point";
  GyroCalibration gyro;
  gyro.bias = gyroBias;
  gyro.gain = Eigen::Matrix3d::Identity() * (gyroCountsPerDegS * 180.0 / std::numbers::pi);
  gyro.method = "nominal";
  cal.accel = accel;
  cal.gyro = gyro;
  return cal;
}

}  // namespace passo
