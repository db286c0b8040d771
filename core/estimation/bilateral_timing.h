#pragma once

#include <vector>

#include "estimation/gait_result.h"

namespace passo {

// One foot's gait cycles timed against the other foot's events, both feet recorded at once and put on one
// time base (device_clock.h). A cycle runs from this foot's heel strike to its next; inside it, in order
// (Perry, Gait Analysis, 1992): the other foot's toe-off (the end of the initial double support), its heel
// strike (the start of the terminal double support), this foot's toe-off (its end), then this foot's
// swing. Double support is the two together, in % of the cycle (about 20 % at a comfortable speed); step
// time runs from the other foot's heel strike to this foot's.
struct BilateralTiming {
  Statistic stepTime_s;
  Statistic doubleSupportPct;
  Statistic initialDoubleSupportPct;  // from this heel strike to the other's toe-off
  Statistic terminalDoubleSupportPct;
  std::size_t cycles = 0;  // the cycles timed (those of strides in the summary, on both feet)
};

// A cycle counts when this foot's stride and the other foot's stride that lands inside it are both in the
// summary (no flag set), their events come in the order above, and the two strides last within
// kBilateralStrideTimeTolerance of each other: the feet of one walk alternate, so a walk whose feet do not
// keep one rhythm (two recordings of different walks, clocks not aligned) gives no cycle rather than a
// wrong one. `otherOffset_s`: the other recording's first sample on this recording's clock, from this
// recording's first sample (both analyses' times run from their own first sample).
BilateralTiming bilateralTiming(const std::vector<StrideResult>& thisFoot, const std::vector<StrideResult>& otherFoot,
                                double otherOffset_s);

inline constexpr double kBilateralStrideTimeTolerance = 0.1;

}  // namespace passo
