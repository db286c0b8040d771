#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "estimation/motion_script.h"

namespace passo {

// One stride of a simulated walk: the swing that brings the foot to its next foot-flat.
struct StrideSpec {
  double length_m = 1.27;     // horizontal heel-to-heel advance
  double duration_s = 1.2;    // heel strike to heel strike
  double turnDeg = 0;         // heading change during this stride's swing (left positive)
  double rise_m = 0;          // height change of the ground (stairs, slopes)
  double slopePct = 0;        // grade of the ground under the stance that ends this stride
  double clearance_m = 0.06;  // extra toe clearance at mid-swing
};

struct WalkSpec {
  std::vector<StrideSpec> strides;
  double standStill_s = 3;                                              // still at the start and the end
  Eigen::Quaterniond sensorToFoot = Eigen::Quaterniond::Identity();     // mounting (foot: x forward, y left, z up)
  Eigen::Vector3d sensorFromHeel_m = Eigen::Vector3d(0.13, 0.0, 0.07);  // instep, in the foot frame
  double footLength_m = 0.25;                                           // heel to toe pivot
  double heelStrikePitchDeg = 18;                                       // toes up at heel strike
  double toeOffPitchDeg = -45;                                          // toes down at toe-off
  bool heelStrikeImpacts = true;  // a decaying 20 Hz vibration of the sensor at each heel strike
  // The foot rolls about its long axis on the floor through each foot-flat and back (eversion and
  // inversion of the subtalar joint), peaking at this angle: real foot-flats are not still (x-io's
  // NGIMU on the foot reads 7-16 deg/s there, stride after stride). 0 keeps the foot-flat still.
  double footFlatRollDeg = 1.5;
};

// The true events and positions of one stride: from the foot-flat before it to its own foot-flat.
struct StrideTruth {
  double heelStrike_s = 0;
  double footFlat_s = 0;
  double heelOff_s = 0;  // of this stride's stance (after the foot-flat)
  double toeOff_s = 0;
  double previousHeelOff_s = 0;
  double previousToeOff_s = 0;
  Eigen::Vector3d startPosition_m = Eigen::Vector3d::Zero();  // sensor at the previous foot-flat
  Eigen::Vector3d endPosition_m = Eigen::Vector3d::Zero();    // sensor at this foot-flat
  double length_m = 0;                                        // horizontal distance between them
  double duration_s = 0;                                      // heel strike to heel strike (0 for the first stride)
  double heightChange_m = 0;
  double turnDeg = 0;
};

struct WalkTruth {
  std::vector<MotionSample> motion;
  std::vector<StrideTruth> strides;
  double distance_m = 0;
};

// Foot motion through the seed's gait phases (Sabatini 2005: heel strike, foot-flat, heel-off, toe-off,
// swing): heel and toe rockers as rotations about the heel and the toe on the ground, a C2 quintic swing
// with clearance, turns during swing, slopes and stairs. Kinematically consistent: angular rate and
// specific force are the exact derivatives of the pose, each sample's the mean over its interval (an ideal
// sensor's anti-aliasing filter; the pose is the one at the sample's time). Phase timing as a share of the stride:
// foot-flat at 10 %, heel-off 38 %, toe-off 60 % (Perry, Gait Analysis, 1992). Between foot-flat and
// heel-off the foot rolls about its long axis through the heel's contact and back (footFlatRollDeg).
WalkTruth simulateWalk(const WalkSpec& spec, double rateHz, double gravity);

// The seed's table of ground walking (Sabatini, "Experimental results - 2"): stride length at a cadence
// of 90, 100, 110, 120; linear between. The table's own stride times (1.33 s at 90 ... 1.04 s at 120)
// and speeds (3.17 km/h = 1.16 m / 1.33 s) show that its cadence counts steps per minute: the stride
// time is 120 / cadence.
double seedStrideLengthM(double cadenceStridesPerMin);

}  // namespace passo
