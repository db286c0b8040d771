#pragma once

#include <string>
#include <vector>

#include "estimation/error.h"
#include "estimation/foot_frame.h"
#include "estimation/gait_events.h"
#include "estimation/gait_result.h"
#include "estimation/navigation_filter.h"
#include "estimation/recording.h"
#include "estimation/stride_parameters.h"
#include "estimation/zero_velocity.h"

namespace passo {

struct FootAnalysisSettings {
  ZeroVelocitySettings zeroVelocity;
  NavigationSettings navigation;
  StrideSettings strides;
  double minDurationS = 3;
};

// Everything the Review page, the JSON, the CSV and the PDF show about a foot-mounted recording: one
// result, computed once (one number, one source).
struct FootAnalysis {
  std::size_t samples = 0;
  double sampleRateHz = 0;
  double start_s = 0;  // the recording's first sample: the strides' times are on its clock
  double duration_s = 0;
  TimingReport timing;
  std::vector<bool> stationary;
  NavigationSolution navigation;  // positions start at the origin; x is the first stride's heading
                                  // unless the magnetometer fixed the heading (then ENU)
  FootFrame footFrame;
  std::vector<double> pitchRate_radps;
  std::vector<double> pitchAngle_rad;
  std::vector<StanceEvents> events;
  std::vector<StrideResult> strides;
  GaitSummary summary;
  std::vector<bool> clipped;      // samples where a sensor axis was at its limit
  StrideSettings strideSettings;  // as used, so that corrections recompute the strides the same way
  std::vector<std::string> warnings;
  std::vector<double> waypoints_s;  // the clinician's way-points (Recording page, W), on the strides' clock
};

// The foot pipeline: zero-velocity detection, error-state navigation and smoothing, the foot frame,
// gait events, strides and the summary. Expects SI units. Refuses, with a reason, a recording with no
// walking, one too short, one that only stands, or one that does not move like a foot.
Result<FootAnalysis> analyzeFoot(const Recording& si, const FootAnalysisSettings& settings = {});

}  // namespace passo
