// Double support and step time from both feet (bilateral_timing.h), on two simulated feet of one walk:
// the left foot's walk starts `leftDelay_s` after the right's, on the same clock.
#include <gtest/gtest.h>

#include <cstdio>

#include "estimation/bilateral_timing.h"
#include "estimation/foot_analysis.h"
#include "estimation/gait_symmetry.h"
#include "estimation/simulation_scenarios.h"
#include "simulated_unit.h"

namespace passo {
namespace {

FootAnalysis walkOf(const WalkSpec& spec, std::uint64_t seed) {
  auto session = simulateWalkSession("walk-100", spec, seed);
  EXPECT_TRUE(session);
  auto si = applyCalibration(session->recording, test::calibrateUnit(seed));
  EXPECT_TRUE(si);
  auto a = analyzeFoot(*si);
  EXPECT_TRUE(a) << a.error().message;
  return *a;
}

struct TwoFeet {
  FootAnalysis right, left;
};

// walk-100's strides (1.2 s, toe-off at 60 % of the stride: 20 % of double support) on both feet.
TwoFeet twoFeet(double leftDelay_s, int strides = 14) {
  WalkSpec right = straightWalkSpec(100, strides);
  WalkSpec left = right;
  left.standStill_s += leftDelay_s;
  return {walkOf(right, 1), walkOf(left, 2)};
}

TEST(BilateralTiming, DoubleSupportAndStepTimeOfASymmetricWalk) {
  const TwoFeet feet = twoFeet(0.6);
  const BilateralTiming right = bilateralTiming(feet.right.strides, feet.left.strides, 0);
  const BilateralTiming left = bilateralTiming(feet.left.strides, feet.right.strides, 0);
  std::printf(
      "[ figures ] symmetric: right %zu cycles, step %.4f s, double support %.2f %% (%.2f + %.2f); left %zu "
      "cycles, step %.4f s, double support %.2f %%\n",
      right.cycles, right.stepTime_s.mean, right.doubleSupportPct.mean, right.initialDoubleSupportPct.mean,
      right.terminalDoubleSupportPct.mean, left.cycles, left.stepTime_s.mean, left.doubleSupportPct.mean);
  // Every stride in the summary is timed against the other foot: 12 of the 14 (first and last are partial).
  EXPECT_GE(right.cycles, 10u);
  EXPECT_GE(left.cycles, 10u);
  for (const BilateralTiming* t : {&right, &left}) {
    EXPECT_NEAR(t->stepTime_s.mean, 0.6, 0.005);
    EXPECT_NEAR(t->doubleSupportPct.mean, 20, 1.0);
    EXPECT_NEAR(t->initialDoubleSupportPct.mean, 10, 0.7);
    EXPECT_NEAR(t->terminalDoubleSupportPct.mean, 10, 0.7);
    EXPECT_LT(t->stepTime_s.sd, 0.005);
  }
}

// A limp: the left foot lands 0.55 s after the right, the right 0.65 s after the left. The right foot's
// initial double support shrinks to (0.55 - 0.48) / 1.2 = 5.8 %, its terminal grows to 14.2 %, the total
// stays 20 %.
TEST(BilateralTiming, StepTimeAsymmetry) {
  const TwoFeet feet = twoFeet(0.55);
  const BilateralTiming right = bilateralTiming(feet.right.strides, feet.left.strides, 0);
  const BilateralTiming left = bilateralTiming(feet.left.strides, feet.right.strides, 0);
  std::printf("[ figures ] limp: right step %.4f s, initial %.2f %%, terminal %.2f %%; left step %.4f s\n",
              right.stepTime_s.mean, right.initialDoubleSupportPct.mean, right.terminalDoubleSupportPct.mean,
              left.stepTime_s.mean);
  EXPECT_NEAR(right.stepTime_s.mean, 0.65, 0.005);
  EXPECT_NEAR(left.stepTime_s.mean, 0.55, 0.005);
  EXPECT_NEAR(right.initialDoubleSupportPct.mean, 100 * 0.07 / 1.2, 0.7);
  EXPECT_NEAR(right.terminalDoubleSupportPct.mean, 100 * 0.17 / 1.2, 0.7);
  EXPECT_NEAR(right.doubleSupportPct.mean, 20, 1.0);
  const auto items = leftRightSymmetry("foot_right", feet.right.summary, feet.left.summary, right, left);
  ASSERT_GE(items.size(), 2u);
  EXPECT_EQ(items[items.size() - 2].key, "step_time_s");
  EXPECT_NEAR(items[items.size() - 2].indexPct, 100 * (0.55 - 0.65) / 0.6, 1.0);  // the left step is shorter
  EXPECT_EQ(items.back().key, "double_support_pct");
  // The left foot's recording started 0.4 s after the right's: its times, from its own first sample, are
  // 0.4 s less. Given the offset, the timing is the same; without it, the feet are out of step.
  std::vector<StrideResult> later = feet.left.strides;
  for (StrideResult& st : later) {
    if (st.heelStrike_s) *st.heelStrike_s -= 0.4;
    if (st.toeOff_s) *st.toeOff_s -= 0.4;
  }
  const BilateralTiming shifted = bilateralTiming(feet.right.strides, later, 0.4);
  EXPECT_EQ(shifted.cycles, right.cycles);
  EXPECT_NEAR(shifted.stepTime_s.mean, right.stepTime_s.mean, 1e-9);
  // Out of step: the left foot would land 0.15 s after the right and lift off before the right landed.
  EXPECT_EQ(bilateralTiming(feet.right.strides, later, 0).cycles, 0u);
}

// Two walks that do not keep one rhythm (a slower walk beside it, or clocks not aligned) give no cycle.
TEST(BilateralTiming, FeetOutOfRhythmAreNotTimed) {
  const FootAnalysis right = walkOf(straightWalkSpec(100, 14), 1);
  const FootAnalysis slower = walkOf(straightWalkSpec(90, 14), 2);
  EXPECT_EQ(bilateralTiming(right.strides, slower.strides, 0).cycles, 0u);
  // Without cycles on both feet, the symmetry keeps the summary's items only.
  const auto items =
      leftRightSymmetry("foot_right", right.summary, slower.summary, bilateralTiming(right.strides, slower.strides, 0),
                        bilateralTiming(slower.strides, right.strides, 0));
  EXPECT_EQ(items.size(), leftRightSymmetry("foot_right", right.summary, slower.summary).size());
}

// A stride left out of the summary (here excluded by the clinician) is not timed, on either foot.
TEST(BilateralTiming, StridesOutOfTheSummaryAreNotTimed) {
  TwoFeet feet = twoFeet(0.6);
  const std::size_t all = bilateralTiming(feet.right.strides, feet.left.strides, 0).cycles;
  feet.left.strides[5].flags.excluded = true;
  EXPECT_EQ(bilateralTiming(feet.right.strides, feet.left.strides, 0).cycles, all - 1);
  feet.right.strides[8].flags.excluded = true;
  EXPECT_EQ(bilateralTiming(feet.right.strides, feet.left.strides, 0).cycles, all - 2);
}

}  // namespace
}  // namespace passo
