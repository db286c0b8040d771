// Two devices' clocks onto the host's: the minimum filter recovers offset and drift from arrival times
// that carry a random link delay.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/device_clock.h"

namespace passo {

namespace {

// A device whose clock started at host time `start` and runs `ppm` fast, sending at `rateHz` over a link
// with 1.5 ms of fixed delay plus an exponential jitter of mean 4 ms (a USB serial adapter's buffering).
struct SimulatedLink {
  double start;
  double ppm;
  double rateHz;
  std::mt19937_64 random;
  std::exponential_distribution<double> jitter{1.0 / 0.004};

  double deviceTime(std::size_t k) const { return static_cast<double>(k) / rateHz; }
  double hostSent(std::size_t k) const { return start + deviceTime(k) / (1 + ppm * 1e-6); }
  double arrival(std::size_t k) { return hostSent(k) + 0.0015 + jitter(random); }
};

}  // namespace

TEST(DeviceClock, RecoversOffsetAndDriftFromDelayedArrivals) {
  SimulatedLink link{1.7e9, 40, 200, std::mt19937_64(3)};
  DeviceClock clock;
  double worst = 0;
  for (std::size_t k = 0; k < 200 * 600; ++k) {  // ten minutes
    clock.observe(link.deviceTime(k), link.arrival(k));
    if (k > 200 * 20) worst = std::max(worst, std::abs(clock.hostTime(link.deviceTime(k)) - link.hostSent(k)));
  }
  // Within the link's fixed delay (1.5 ms) plus a fraction of a millisecond, after the first 20 s;
  // the raw arrival times are off by 5.5 ms on average and by tens of ms at worst.
  EXPECT_LT(worst, 0.0025);
  EXPECT_NEAR(clock.driftPpm(), -40, 3);
}

// Left and right foot: started 0.73 s apart, crystals 50 ppm apart; a sample sent at the same host
// instant by both gets the same host time within 2 ms.
TEST(DeviceClock, AlignsTwoDevices) {
  SimulatedLink left{1.7e9, 20, 200, std::mt19937_64(4)};
  SimulatedLink right{1.7e9 + 0.73, -30, 100, std::mt19937_64(5)};
  DeviceClock l;
  DeviceClock r;
  for (std::size_t k = 0; k < 200 * 120; ++k) {
    l.observe(left.deviceTime(k), left.arrival(k));
    if (k % 2 == 0) r.observe(right.deviceTime(k / 2), right.arrival(k / 2));
  }
  // Right's sample 6000 (60 s on its clock): when was it sent, and which of left's device times is that?
  const double sent = right.hostSent(6000);
  const double leftDevice = (sent - left.start) * (1 + left.ppm * 1e-6);
  EXPECT_NEAR(r.hostTime(right.deviceTime(6000)), l.hostTime(leftDevice), 0.002);
  EXPECT_TRUE(std::isnan(DeviceClock().hostTime(1.0)));
}

// A second device's recording put on the first's time base (Review's thigh for a shank, analyze --thigh):
// a sample the second device stamped 12 s, sent at host time 1.7e9 + 111.3 s, is at the first device's
// time for that host instant. Without either clock nothing moves; with only one, a clear refusal.
TEST(DeviceClock, PutsASecondRecordingOnTheFirstsTimeBase) {
  Recording first;
  first.metadata.emplace_back("note", "device_clock: offset_s=1700000100 drift_ppm=20");
  Recording second;
  second.metadata.emplace_back("note", "device_clock: offset_s=1700000099.3 drift_ppm=-30");
  second.time_s = {12.0, 13.0};
  ASSERT_TRUE(putOnTimeBaseOf(second, first));
  const double host = 1700000099.3 + 12.0 * (1 - 30e-6);
  EXPECT_NEAR(second.time_s[0], (host - 1700000100) / (1 + 20e-6), 1e-6);  // 11.2998 s
  EXPECT_NEAR(second.time_s[1] - second.time_s[0], (1 - 30e-6) / (1 + 20e-6), 1e-6);

  Recording plain;
  plain.time_s = {1.0, 2.0};
  Recording alsoPlain = plain;
  ASSERT_TRUE(putOnTimeBaseOf(alsoPlain, plain));
  EXPECT_EQ(alsoPlain.time_s, plain.time_s);
  const auto refused = putOnTimeBaseOf(alsoPlain, first);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("only the first recording has its device clock"), std::string::npos);
}

}  // namespace passo
