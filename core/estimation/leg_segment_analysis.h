#pragma once

#include <optional>

#include "estimation/error.h"
#include "estimation/recording.h"
#include "estimation/segment_analysis.h"

namespace passo {

struct LegSegmentSettings {
  std::optional<double> legLength_m;    // greater trochanter to floor: the pendulum of the length models
  std::optional<double> thighLength_m;  // trochanter to knee, for the double-segment model
  std::optional<double> shankLength_m;  // knee to floor
  std::optional<double> k;              // personal constant of the model (fitModelConstant); 1 when unknown
  double minSwingPeakRadps = 0.87;      // 50 deg/s: a slower peak is no swing (Salarian et al. 2004)
  double minSlowSwingPeakRadps = 0.35;  // 20 deg/s: a slow walker's swings, half as fast as its faster ones, count
  double minStrideS = 0.6;              // two mid-swing peaks closer than this are one swing
  double maxStrideS = 3.0;              // a longer stride ends a walking bout
};

// A sensor on the shank: the sagittal angular rate (the gyro's principal axis, sign chosen so that the
// swing is positive: the swing is the leg's fastest rotation) has one large peak at each mid-swing; the
// initial contact is the first minimum after it and the final contact the last minimum before it
// (Aminian et al. 2002; Salarian et al. 2004). Stride length: the leg as an inverted pendulum over
// stance, the knee nearly straight so that the leg turns with the shank: a step is 2 L sin(a / 2), a the
// shank's sagittal excursion from initial to final contact, a stride two steps (the seed's symmetric
// single-segment model, as Miyazaki's for the thigh), times the personal K.
Result<SegmentAnalysis> analyzeShank(const Recording& si, Side side, const LegSegmentSettings& settings = {});

// A sensor on the thigh: mid-swing peaks as on the shank, strides from swing to swing (the initial
// contact, after the thigh's forward swing stops, is the first minimum after the peak), stride length
// from Miyazaki 1997: s = 2 * 2 L sin((theta_max - theta_min) / 2), theta the thigh's sagittal angle over
// the stride, times the personal K.
Result<SegmentAnalysis> analyzeThigh(const Recording& si, Side side, const LegSegmentSettings& settings = {});

// A shank and a thigh sensor on one leg, on one time base: the shank's events, and the stride length of
// the double-segment model (Aminian et al. 2002, stride_models.h) from both segments' sagittal
// excursions over each swing (toe-off to initial contact), times the personal K.
Result<SegmentAnalysis> analyzeShankWithThigh(const Recording& shank, const Recording& thigh, Side side,
                                              const LegSegmentSettings& settings);

// Stride lengths with K = 1 of a calibration walk, for fitModelConstant (a stride is two steps: fit
// against twice the distance walked, first to last stride).
Result<std::vector<double>> legUnitStrides(const Recording& si, const std::string& placement,
                                           LegSegmentSettings settings);

}  // namespace passo
