#pragma once

#include <optional>

#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/segment_analysis.h"

namespace passo {

// Stride length models for a lower-back sensor (stride_models.h has the equations).
enum class WaistLengthModel {
  InvertedPendulum,  // Zijlstra and Hof 2003: step = K 2 sqrt(2 l h - h^2), h the vertical excursion
  PeakToPeak,        // the seed's Fang et al. 2005: stride = 4 K sqrt(A_max - A_min)
};

// The inverted pendulum's general constant, for a sensor on the lower back (L5) of a clinical population.
// Zijlstra and Hof 2003 proposed 1.25, from young adults with the sensor near L3. The vertical excursion
// measured at L5 is larger than the centre of mass's (most likely the pelvis turning under the sensor): on
// mobgap's straight walks it is 1.2-1.35 times the excursion the references' strides imply, and K = 1.25
// makes the strides 7-9 % long (8-11 % with the whole double-integrated excursion). Mobilise-D (Soltani et al. 2021)
// fitted the constant for an L5 sensor over every participant of its multiple-sclerosis project: 4.739 / 4 = 1.185
// (mobgap's SlZijlstra, "ms_all").
inline constexpr double kGeneralPendulumK = 4.739 / 4;

// Turns of the trunk (El-Gohary et al. 2014, "Continuous monitoring of turning in patients with movement
// disability", Sensors 14(1)): the yaw rate about the vertical, smoothed over kTrunkTurnSmoothingS to take
// out the pelvis's rotation with each step; a turn peaks above kTrunkTurnPeakDegps, runs while the rate
// stays above kTrunkTurnEdgeDegps, and turns the trunk by kTrunkTurnDeg or more.
inline constexpr double kTrunkTurnSmoothingS = 0.3;  // sigma: the step-by-step rotation at 0.9 Hz drops to a quarter
inline constexpr double kTrunkTurnPeakDegps = 15;
inline constexpr double kTrunkTurnEdgeDegps = 5;
inline constexpr double kTrunkTurnDeg = 45;

// The turns' count, mean angle (either way) and mean duration: what Review and the report say of them.
struct TurnStatistics {
  std::size_t count = 0;
  double meanDeg = 0;
  double meanDuration_s = 0;
};
TurnStatistics turnStatistics(const std::vector<WalkTurn>& turns);

struct WaistSettings {
  // l of the inverted pendulum: the sensor's height above the floor when standing (leg length will do).
  // Without it no length is estimated (the strides keep their times; a warning says why).
  std::optional<double> pendulumLength_m;
  WaistLengthModel model = WaistLengthModel::InvertedPendulum;
  // The model's personal constant: a walk of known distance gives the person's own (fitModelConstant);
  // without it the pendulum takes kGeneralPendulumK. The peak-to-peak model has no general constant: it
  // needs the personal one.
  std::optional<double> k;
  double verticalWindowS = 2.0;    // gravity direction: the mean specific force over this window
  double smoothingS = 0.04;        // sigma of the Gaussian low-pass of the vertical acceleration
  double minPeakMps2 = 0.4;        // a step's loading peak rises at least this far above gravity and its trough
  double minSwayMps2 = 0.2;        // a weight transfer: the lateral sway goes at least this far to the new side
  double minStepS = 0.25;          // faster than 4 steps a second is not walking
  double maxStepS = 1.6;           // a longer pause between initial contacts ends a walking bout
  double maxTrunkRateRadps = 3.5;  // 200 deg/s: beyond this (99th percentile) the sensor is not on the trunk
};

// Lower-back (waist, L4-L5) analysis: initial contacts, left/right, walking bouts, cadence, strides and
// their length and speed. Expects SI units; the sensor may be mounted at any orientation (the vertical
// comes from gravity, the walking direction from the walking itself).
// - Initial contacts: walking straight, the loading peak of the vertical acceleration in each double
//   support (the centre of mass is lowest and decelerating its fall just after a heel strikes; Zijlstra and
//   Hof 2003, and the vertical-acceleration detectors of McCamley et al. 2012 that Mobilise-D evaluated),
//   rising from the trough of the step before it (a still posture's offset is no step). Turning, where
//   those peaks fall out of step with the feet, the weight transfers: the trunk's lateral acceleration
//   changes sign in each double support as the weight goes from one foot to the other (the frontal
//   plane's inverted pendulum; Hof, Gazendam and Sinke 2005).
// - Left/right: the side the weight goes to at each transfer, with the walking direction's sense from the
//   forward acceleration running ahead of the vertical one (the trunk thrown forwards until a heel strikes).
// - Turns: from the trunk's yaw rate (El-Gohary et al. 2014, above), in SegmentAnalysis::turns.
// - Step length: the inverted pendulum (Zijlstra and Hof 2003), h from the vertical acceleration
//   integrated twice: its fundamental over each step, one period per step (waist_analysis.cpp); or the seed's
//   peak-to-peak model.
Result<SegmentAnalysis> analyzeWaist(const Recording& si, const WaistSettings& settings = {});

// Step lengths of a calibration walk with K = 1 for the chosen model, first to last initial contact:
// fitModelConstant(these, distance) is the person's K when `distance` was walked between the first and
// the last heel strike (walk through the marked distance with a few steps before and after it).
Result<std::vector<double>> waistUnitSteps(const Recording& si, WaistSettings settings);

}  // namespace passo
