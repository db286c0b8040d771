#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimation/calibration.h"
#include "estimation/error.h"
#include "estimation/recording.h"

namespace passo {

// An ellipsoid x^T M x + 2 n^T x + d = 0 as centre and the symmetric matrix W with |W (x - c)| = 1.
struct Ellipsoid {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d shape = Eigen::Matrix3d::Identity();  // W, symmetric positive definite
};

// Ellipsoid-specific algebraic fit: Li & Griffiths 2004, "Least squares ellipsoid specific fitting",
// with the constraint 4J - I^2 = 1 (k = 4), solved as a generalised eigenproblem.
Result<Ellipsoid> fitEllipsoid(const std::vector<Eigen::Vector3d>& points);

struct MagCalibrationSettings {
  double fieldUt = 50;          // local field strength (the geomagnetic model for the site; 50 when unknown)
  double outlierSigmas = 3;     // samples further from the fitted surface (robust sigmas) are rejected
  int maxRejectionPasses = 10;  // fit, reject, fit again: until the samples kept stop changing
  double minCoveragePct = 35;   // below this the rotation covered too little of the sphere
  double minPlanarity = 0.04;   // smallest share of the direction spread: below it, mostly one plane
  std::size_t minSamples = 50;
  // The accelerometer's calibration, to align the magnetometer's axes with the accelerometer's (the
  // frame the navigation tilts by); without it the session's accelerometer directions as written.
  std::optional<AccelCalibration> accel;
  bool alignToAccelerometer = true;
};

struct MagCalibrationResult {
  MagCalibration calibration;
  double coveragePct = 0;  // share of equal-area cells of the sphere the field directions visited
  double planarity = 0;    // smallest eigenvalue of the direction scatter (1/3 for a full sphere)
  std::size_t used = 0;
  std::size_t rejected = 0;
  std::optional<double> alignmentDeg;  // the rotation found between magnetometer and accelerometer axes
  std::vector<std::string> warnings;
};

// Hard and soft iron from a free rotation: the algebraic fit, outlier rejection, then the seed's
// non-linear refinement (Gauss-Newton on |W (u - c)| = field), scaled to the local field strength.
// A rotation that covers too little of the sphere, or stays in one plane, is an error saying so.
// The ellipsoid fixes the soft iron only up to a rotation: the magnetometer's axes are then aligned
// with the accelerometer's from the samples where the sensor moves slowly, by the invariance of the
// angle between gravity and the field (the dip) whatever the orientation (Li and Li 2012, "Calibration
// of a MEMS magnetometer and its alignment with an accelerometer"; Vasconcelos et al. 2011). A
// misalignment of half a degree turns into a heading error of about a degree that changes sign with the
// direction of walking (dip 60 degrees): metres over a long walk there and back.
Result<MagCalibrationResult> calibrateMagnetometer(const Recording& session,
                                                   const MagCalibrationSettings& settings = {});

// Share (percent) of 200 equal-area cells of the unit sphere hit by the directions of `vectors`.
double sphereCoveragePct(const std::vector<Eigen::Vector3d>& vectors);

}  // namespace passo
