#pragma once

#include <vector>

#include "estimation/foot_frame.h"
#include "estimation/gait_events.h"
#include "estimation/gait_result.h"
#include "estimation/navigation_filter.h"

namespace passo {

struct StrideSettings {
  double standingS = 1.5;    // a stance this long is standing: its neighbours are partial strides
  double minLengthM = 0.05;  // shorter is a shuffle, not a stride
  double maxLengthM = 2.8;
  double maxStrideTimeS = 3.0;
  double maxZuptResidualMps = 0.6;  // speed left at stance start: beyond it the swing was not tracked
  // A stride whose swing has a hole (the timing report's: over kGapFactor of the usual interval) longer than
  // this is low quality: the navigation integrates across a hole under maxIntegrationGapS, missing the
  // swing's acceleration in it (recording.h).
  double maxSwingHoleS = kMaxStrideHoleS;
};

// Per-stride parameters from the events and the navigation solution. `clipped` flags samples where a
// sensor axis was at its limit; `timing` is the recording's (its holes); `zuptResidual` is the filter's
// speed at each stance start.
std::vector<StrideResult> strideParameters(const NavigationSolution& nav, const FootFrame& frame,
                                           const std::vector<double>& pitchAngleRad,
                                           const std::vector<StanceEvents>& events, const std::vector<bool>& clipped,
                                           const TimingReport& timing, const StrideSettings& settings = {});

// Mean, SD (n - 1) and CV of a set of values; n = 0 when empty.
Statistic statistic(const std::vector<double>& values);

// Summary over the strides with no flag set.
GaitSummary summarize(const std::vector<StrideResult>& strides);

}  // namespace passo
