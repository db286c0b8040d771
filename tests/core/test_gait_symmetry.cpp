// Left-right symmetry (Robinson et al. 1987) from the two feet's summaries.
#include <gtest/gtest.h>

#include "estimation/gait_symmetry.h"

namespace passo {
namespace {

Statistic mean(double value) {
  Statistic s;
  s.mean = value;
  s.n = 10;
  return s;
}

TEST(GaitSymmetry, IndexOfEachMeanBothFeetHave) {
  GaitSummary left, right;
  left.strideLength_m = mean(1.16);
  right.strideLength_m = mean(1.27);
  left.stancePct = mean(62);
  right.stancePct = mean(58);
  left.strideTime_s = mean(1.2);  // the right foot has no stride time: not compared
  const auto items = gaitSymmetry(left, right);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].key, "stride_length_m");
  EXPECT_NEAR(items[0].indexPct, 100 * (1.16 - 1.27) / 1.215, 1e-9);  // -9.05 %: the left stride is shorter
  EXPECT_EQ(items[1].key, "stance_pct");
  EXPECT_NEAR(items[1].indexPct, 100 * 4.0 / 60, 1e-9);
  EXPECT_NEAR(gaitSymmetry(right, right)[0].indexPct, 0, 1e-12);
}

}  // namespace
}  // namespace passo
