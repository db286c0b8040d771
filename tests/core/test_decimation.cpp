#include <gtest/gtest.h>

#include <cmath>

#include "estimation/decimation.h"

namespace passo {

TEST(Decimation, KeepsShortSignalsWhole) {
  const std::vector<double> v{1, 2, 3};
  EXPECT_EQ(minMaxDecimate(v, 10), (std::vector<std::size_t>{0, 1, 2}));
}

TEST(Decimation, KeepsEverySpikeOfAnHourAt200Hz) {
  std::vector<double> v(720000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::sin(static_cast<double>(i) * 0.01);
  v[123457] = 50;  // one-sample spikes must survive decimation
  v[654321] = -50;
  const auto idx = minMaxDecimate(v, 1000);
  EXPECT_LE(idx.size(), 2000u);
  EXPECT_NE(std::find(idx.begin(), idx.end(), 123457u), idx.end());
  EXPECT_NE(std::find(idx.begin(), idx.end(), 654321u), idx.end());
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
}

}  // namespace passo
