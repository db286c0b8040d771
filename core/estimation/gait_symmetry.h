#pragma once

#include <optional>
#include <string>
#include <vector>

#include "estimation/bilateral_timing.h"
#include "estimation/gait_result.h"
#include "estimation/segment_analysis.h"

namespace passo {

// Left-right symmetry of a walk recorded with a sensor on each foot: the symmetry index of Robinson et al.
// (1987), SI = (X_left - X_right) / ((X_left + X_right) / 2) * 100 %, of each summary mean both feet have
// (stride length and time, speed, stance). 0 is symmetric; the sign says which side is the larger.
struct SymmetryItem {
  std::string key;  // the summary's key (report_values.h): "stride_length_m", ...
  std::string unit;
  double left = 0;
  double right = 0;
  double indexPct = 0;
  int decimals = 2;  // of the means, as displayed (the index has one)
};
std::vector<SymmetryItem> gaitSymmetry(const GaitSummary& left, const GaitSummary& right);
// The same, from the foot at `placement` (foot_left; anything else is the right foot) and the other one.
std::vector<SymmetryItem> leftRightSymmetry(const std::string& placement, const GaitSummary& thisFoot,
                                            const GaitSummary& otherFoot);
// With both feet on one time base: step time and double support too (bilateral_timing.h), each foot's from
// its own cycles, when both feet have timed cycles.
std::vector<SymmetryItem> leftRightSymmetry(const std::string& placement, const GaitSummary& thisFoot,
                                            const GaitSummary& otherFoot, const BilateralTiming& thisTiming,
                                            const BilateralTiming& otherTiming);

// Both feet's comparison from their analyses: the summaries' means, and, when the two recordings are on one
// time base, step time and double support too. `otherOffset_s`: the other recording's first sample on this
// one's clock, from this one's first sample; none when the clocks could not be aligned.
std::vector<SymmetryItem> twoFeetSymmetry(const std::string& placement, const GaitSummary& thisSummary,
                                          const std::vector<StrideResult>& thisStrides, const GaitSummary& otherSummary,
                                          const std::vector<StrideResult>& otherStrides,
                                          std::optional<double> otherOffset_s);

// Whether a comparison times the steps (step_time_s is among its items).
bool timesSteps(const std::vector<SymmetryItem>& items);

// One sensor's left / right step times, where its initial contacts know their sides (the lower back's, from
// the side the weight goes to at each): each step runs from one initial contact to the next and is the side of the foot
// that lands, as BTS G-Walk reports a step's symmetry. The steps that end a stride in the summary count
// (strides flagged as turns, partial or low quality are left out, as from the summary); empty with fewer
// than kMinStepsPerSide on either side.
std::vector<SymmetryItem> sidedStepSymmetry(const SegmentAnalysis& analysis);

inline constexpr std::size_t kMinStepsPerSide = 3;

}  // namespace passo
