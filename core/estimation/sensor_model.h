#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace passo {

// Sensor error models of the seed (Sabatini's lecture, "Sensor modeling and calibration"). One struct
// per sensor serves both the simulator (to corrupt truth) and the calibration (to undo it).
// Convention: raw output u = gain * x + bias + errors, with x in SI (m/s^2, rad/s, uT) and u in counts.
// `gain` holds scale factors and misalignment together (K R in the seed's notation).

// Exponentially correlated (first-order Gauss-Markov) random process: db/dt = -b/tau + w, with
// stationary standard deviation `sigma` (seed: "time-varying component ... correlation time tau").
struct GaussMarkov {
  double sigma = 0;   // stationary standard deviation, in the sensor's SI unit
  double tauS = 100;  // correlation time, s
};

// Accelerometer: u_a = K_a R_a f + b_a + noise (seed: "Tri-axis accelerometer model").
struct AccelModel {
  Eigen::Matrix3d gain = Eigen::Matrix3d::Identity();  // counts per m/s^2
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();      // counts
  double noiseMps2 = 0;                                // white noise per sample, m/s^2
  double rangeMps2 = 16 * 9.80665;                     // saturation, m/s^2 (per axis)
  double lsbCounts = 0;                                // quantisation step, counts (0 = none)
};

// Gyro: u_g = K_g R_g w + K_ga f + b0 + b1(t) + warm-up + noise (seed: "Tri-axis gyro model", "Bias").
struct GyroModel {
  Eigen::Matrix3d gain = Eigen::Matrix3d::Identity();      // counts per rad/s
  Eigen::Matrix3d gSensitivity = Eigen::Matrix3d::Zero();  // counts per m/s^2 of specific force
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // b0, counts
  GaussMarkov biasInstability;                             // b1(t), rad/s
  double warmupDriftRadps = 0;  // bias change during thermal warm-up, rad/s, decaying with warmupTauS
  double warmupTauS = 60;
  double noiseRadps = 0;                              // white noise per sample, rad/s
  double rangeRadps = 2000 * 3.14159265358979 / 180;  // saturation, rad/s
  double lsbCounts = 0;
};

// Magnetometer: u_m = S m + h + noise; S soft iron (symmetric), h hard iron (seed: "Hard iron effects",
// "Soft iron effects").
struct MagModel {
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  // counts per uT
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();      // counts
  double noiseUt = 0;
  double lsbCounts = 0;
};

struct ImuModel {
  AccelModel accel;
  GyroModel gyro;
  MagModel mag;
};

// The gain matrix split into per-axis scale factors K and a misalignment matrix R with unit rows
// (seed, "Accelerometer calibration - 2": k = sqrt(diag(G G^T)), R = K^-1 G).
struct ScaleAndMisalignment {
  Eigen::Vector3d scale;                // counts per SI unit, per axis
  Eigen::Matrix3d misalignment;         // rows: the sensitive axes as unit vectors in the reference frame
  Eigen::Vector3d axisAngleDeg;         // angle of each sensitive axis from its nominal axis, degrees
  Eigen::Vector3d nonOrthogonalityDeg;  // departure from 90 degrees of the pairs (yz, xz, xy)
};

ScaleAndMisalignment splitGain(const Eigen::Matrix3d& gain);

}  // namespace passo
