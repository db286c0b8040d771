#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "estimation/error.h"
#include "estimation/recording.h"

namespace passo {

// A sensor unit's calibration, the content of the calibration JSON of interfaces.md. Physical value =
// gain^-1 (raw - bias) for accel and gyro (the gyro also minus its g-sensitivity times the calibrated
// specific force), and m = soft_iron^-1 (raw - hard_iron) for the magnetometer.
struct AccelCalibration {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();      // counts
  Eigen::Matrix3d gain = Eigen::Matrix3d::Identity();  // counts per m/s^2 (K R)
  double residualMps2 = 0;                             // RMS of |f| - g over the calibration poses
  std::string method;                                  // "six-position", "free-hand", "two-point"
};

struct GyroCalibration {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();      // counts
  Eigen::Matrix3d gain = Eigen::Matrix3d::Identity();  // counts per rad/s (K R)
  std::optional<Eigen::Matrix3d> gSensitivity;         // counts per m/s^2 (Ferraris K_ga)
  std::string method;                                  // "rest", "rotations", "ferraris"
};

struct MagCalibration {
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();      // counts
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  // counts per uT
  double fieldUt = 50;                                     // the local field strength the fit is scaled to
  double residualUt = 0;                                   // RMS of |m| - field over the calibration samples
  std::string method;                                      // "ellipsoid"
};

struct Calibration {
  std::string device;
  std::string created;  // ISO-8601
  std::optional<AccelCalibration> accel;
  std::optional<GyroCalibration> gyro;
  std::optional<MagCalibration> mag;
};

Eigen::Vector3d applyAccel(const AccelCalibration& cal, const Eigen::Vector3d& raw);
Eigen::Vector3d applyGyro(const GyroCalibration& cal, const Eigen::Vector3d& raw, const Eigen::Vector3d& calibratedAcc);
Eigen::Vector3d applyMag(const MagCalibration& cal, const Eigen::Vector3d& raw);

// The recording in SI units: each channel through its calibration block, or, where a block is absent,
// through the recording's nominal gain with zero bias (interfaces.md).
Result<Recording> applyCalibration(const Recording& raw, const Calibration& calibration);

// A compact two-point calibration (e.g. eGait's Shimmer files): accelerometer counts at +1 g and -1 g per
// axis, gyro bias counts and a gyro sensitivity in counts per deg/s.
Calibration twoPointCalibration(const Eigen::Vector3d& plusG, const Eigen::Vector3d& minusG,
                                const Eigen::Vector3d& gyroBias, double gyroCountsPerDegS,
                                double gravity = kStandardGravity);

}  // namespace passo
