#pragma once

#include <atomic>

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/error.h"
#include "estimation/recording.h"

namespace passo {

// Zero-velocity-aided inertial navigation for a foot-mounted IMU: an error-state Kalman filter over
// position, velocity, attitude, accelerometer bias and gyro bias (15 states; Foxlin 2005, "Pedestrian
// tracking with shoe-mounted inertial sensors"; Skog et al. 2010 / OpenShoe for the ZUPT model; Sola
// 2017, "Quaternion kinematics for the error-state Kalman filter", for the error-state algebra), with
//  - a zero-velocity update at every stance sample, its vertical part from the loading response's end and
//    the height corrected by the vertical residual alone (navigation_filter.cpp says why),
//  - a zero-angular-rate update while the foot stands still for longer (gyro bias),
//  - magnetometer heading updates at stance when the field's strength and dip match the site's
//    (the seed's "quaternion-based EKF with in-line compensation of magnetic errors"),
//  - a foot that stands does not move: the angular-rate and heading updates correct the attitude and
//    the biases, never the position or the velocity (navigation_filter.cpp says why),
//  - for offline review, a Rauch-Tung-Striebel smoother over each swing (Colomar, Nilsson and Handel
//    2012, "Smoothing for ZUPT-aided INSs"); without it the filter is forward-only, as for live use.
// Attitude errors are small rotations in the navigation frame: R_true = (I + [dtheta]x) R_est.
struct NavigationSettings {
  double gravityMps2 = 9.81;
  double accNoise = 0.1;  // accelerometer white noise, m/s^2 per sqrt(Hz) (incl. foot vibration)
  double gyrNoise = 0.2 * 3.14159265358979 / 180;  // gyro white noise, rad/s per sqrt(Hz)
  double accBiasWalk = 5e-4;                       // m/s^2 per sqrt(s)
  double gyrBiasWalk = 2e-5;                       // rad/s per sqrt(s)
  double zuptSigmaMps = 0.01;                      // the foot's residual speed at stance
  // The sensor's height above the floor at stance. A foot in stance is never quite still: it rolls on the
  // floor, on its heel, its sole, its toes (x-io's real foot-flats turn at 7-16 deg/s). A point h above a
  // contact on the floor, turning at w, moves horizontally at h (w x z), wherever the contact is along the
  // sole (its vertical speed depends on that, and is taken as zero; a turn about the vertical, through the
  // sensor). The zero-velocity update expects that velocity rather than none. Any h between none and twice
  // the true one is better than none: 6 cm is an instep sensor's (sole and instep), a lateral or heel-counter
  // mount sits 3-5 cm up. The seed's gyro detector, whose stances take in the rockers' slow ends, came out
  // 0.1-1.2 % short on the simulated walks without it (sensor 7 cm up) and within 0.1 % with it.
  double sensorHeightM = 0.06;
  // The loading response (Perry 1992: the first 10 % of the gait cycle, 0.1 s at a normal cadence): the
  // sole and the heel pad compress under the body's weight and the foot still sinks, so no vertical
  // zero-velocity update over this long after a stance starts (its horizontal part applies), nor over more
  // than the first half of a stance: a brief foot-flat keeps its height held.
  double loadingResponseS = 0.1;
  double zaruSigmaRadps = 0.002;   // angular rate when standing still
  bool gravityUpdate = false;      // explicit tilt re-alignment on the accelerometer at stance (measured: no gain over
                                   // the ZUPT alone on the simulated and x-io walks, so off by default)
  double gravitySigmaMps2 = 0.05;  // the accelerometer at rest (noise, foot vibration)
  double gravityUpdateToleranceMps2 = 0.3;               // | |f| - g | above this: not at rest enough
  double zaruAfterS = 0.5;                               // quiet needed before the angular rate counts as zero
  double zaruQuietRadps = 0.03;                          // "quiet": the bias-corrected rate stays below this
  double initialAccBias = 0.1;                           // prior sigma, m/s^2
  double initialGyrBias = 0.5 * 3.14159265358979 / 180;  // prior sigma, rad/s
  bool useMagnetometer = true;
  double magHeadingSigmaRad = 2.0 * 3.14159265358979 / 180;
  double magStrengthTolerance = 0.04;  // relative to the site's field strength
  double magDipToleranceDeg = 2.0;
  bool smooth = true;
  // Set from another thread to stop early (a clinician cancelling a long analysis): navigate() then
  // fails with "cancelled". Null: never.
  const std::atomic<bool>* cancel = nullptr;
  double maxIntegrationGapS = 0.1;  // longer intervals are gaps: never integrated across
  double maxSmoothedSwingS = 20;    // longer motions without a stance are left forward-only
};

struct NavigationSolution {
  std::vector<double> time_s;  // from the first sample
  std::vector<Eigen::Vector3d> position_m;
  std::vector<Eigen::Vector3d> velocity_mps;
  std::vector<Eigen::Quaterniond> sensorToNav;
  Eigen::Vector3d accBias = Eigen::Vector3d::Zero();  // final estimates, sensor frame
  Eigen::Vector3d gyrBias = Eigen::Vector3d::Zero();
  bool headingFromMagnetometer = false;  // then the nav frame is ENU (magnetic north)
  std::size_t magUpdates = 0;
  std::size_t magRejected = 0;          // stance samples whose field failed the strength or dip check
  std::vector<std::size_t> gapsBefore;  // sample indices that follow a gap
  // At each stance start (sample index, speed): the velocity the first zero-velocity update removed,
  // i.e. how well the swing was tracked.
  std::vector<std::pair<std::size_t, double>> zuptResidualMps;
};

// `stationary` flags the stance samples (zero-velocity detector). Expects SI units (mag in uT or au).
// Fails when there is no still moment to align on.
Result<NavigationSolution> navigate(const Recording& si, const std::vector<bool>& stationary,
                                    const NavigationSettings& settings = {});

}  // namespace passo
