// The peak finder the stance detector, the legs' and the lower back's event detectors share.
#include <gtest/gtest.h>

#include "estimation/signal_filters.h"

namespace passo {
namespace {

// A peak whose top is two or three equal samples (a sensor's raw counts repeat at a slow swing's top) is
// found once, at its first sample; it was not found at all: argMax takes the first of equal values, and
// the test for a maximum took the last.
TEST(SignalFilters, APeakWithAFlatTopIsFoundOnce) {
  const std::vector<double> x{0, 1, 2, 3, 3, 2, 1, 0, 1, 4, 4, 4, 1, 0, 2, 5, 2, 0};
  EXPECT_EQ(dominantPeaks(x, 2, 1.5), (std::vector<std::size_t>{3, 9, 15}));
  // Within minDistance the highest wins; under minValue nothing is a peak.
  EXPECT_EQ(dominantPeaks(x, 6, 1.5), (std::vector<std::size_t>{15}));
  EXPECT_TRUE(dominantPeaks(x, 2, 6).empty());
  // A step up that stays flat is no peak while it has a higher neighbour within reach.
  EXPECT_EQ(dominantPeaks({0, 2, 2, 3, 0}, 2, 1), (std::vector<std::size_t>{3}));
}

}  // namespace
}  // namespace passo
