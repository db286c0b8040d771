#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "estimation/calibration.h"
#include "estimation/motion_script.h"
#include "estimation/recording.h"
#include "estimation/sensor_model.h"

namespace passo {

// A local magnetic disturbance (a ferrous object) near the path: adds `field_uT` (nav frame), fading as
// a Gaussian of the distance with `radius_m`.
struct MagneticDisturbance {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d field_uT = Eigen::Vector3d::Zero();
  double radius_m = 1;
};

// The Earth's field where the simulated session happens, with local disturbances.
struct SiteField {
  double gravityMps2 = 9.81;
  double fieldUt = 48;  // geomagnetic field strength
  double dipDeg = 60;   // inclination: the field points down into the ground in the north
  double declinationDeg = 0;
  std::vector<MagneticDisturbance> disturbances;
  [[nodiscard]] Eigen::Vector3d magneticFieldNav() const;  // undisturbed, ENU, uT
  [[nodiscard]] Eigen::Vector3d magneticFieldAt(const Eigen::Vector3d& position_m) const;
};

// Turns true motion into what the sensor reports through its error models (sensor_model.h): gain and
// misalignment, bias with Gauss-Markov instability and warm-up, g-sensitivity, white noise,
// quantisation and saturation. Deterministic for a given seed. `raw` = true writes counts (units raw,
// with the ideal datasheet gain as nominal_gain); false writes SI with the same errors applied in SI.
Recording simulateImu(const std::vector<MotionSample>& motion, const ImuModel& model, const SiteField& site,
                      std::uint64_t seed, bool withMag = true);

// A plausible MEMS unit (datasheet-like counts per unit, a few percent of scale error, a degree of
// misalignment, biases, noise), drawn at random: the "sensor unit" of a simulated session.
ImuModel randomImuModel(std::uint64_t seed);

// The calibration that undoes a unit's model exactly (what a perfect calibration would find): the
// simulator's truth, and the way to turn a simulated unit's counts into SI.
Calibration truthCalibration(const ImuModel& model, double fieldUt);

// A uniformly random orientation (Shoemake 1992).
Eigen::Quaterniond randomOrientation(std::mt19937_64& rng);

// Three draws as a vector, z drawn first, then y, then x: one order on every compiler (the order in which
// a constructor's arguments are evaluated is not specified, and a seed must give the same unit whatever
// built the program; this is the order GCC used, so its seeds keep their units).
Eigen::Vector3d drawVector(std::uniform_real_distribution<double>& u, std::mt19937_64& rng);

}  // namespace passo
