// The Recording screen's stride count for a shank, thigh or lower-back sensor, fed sample by sample:
// against the offline analysis of the whole recording (what Review shows), on the simulated leg at four
// cadences and on the real lower-back walks of mobgap.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "estimation/calibration.h"
#include "estimation/live_segment_strides.h"
#include "estimation/placement_analysis.h"
#include "estimation/simulation_scenarios.h"
#include "io/recording_csv.h"
#include "test_data.h"

namespace passo {
namespace {

struct Counted {
  std::size_t live = 0;      // before finish(): what the screen shows while the patient walks on
  std::size_t finished = 0;  // after it: the recording stopped
  std::size_t offline = 0;   // the analysis of the whole recording
};

Counted countLive(const Recording& si, const std::string& placement) {
  Counted c;
  LiveSegmentStrideCounter counter(placement);
  for (std::size_t k = 0; k < si.size(); ++k) counter.add(si.time_s[k], si.acc[k], si.gyr[k]);
  c.live = counter.strides();
  counter.finish();
  c.finished = counter.strides();
  auto offline = analyzeSegmentPlacement(si, placement);
  if (offline) c.offline = offline->strides.size();
  return c;
}

TEST(LiveSegmentStrides, CountTheSimulatedShankAndThighAsReviewDoes) {
  for (const char* segment : {"shank", "thigh"}) {
    for (const char* cadence : {"90", "100", "110", "120"}) {
      const std::string name = std::string(segment) + "-walk-" + cadence;
      auto sim = simulateLegSession(name, 5);
      ASSERT_TRUE(sim) << name;
      auto si = applyCalibration(sim->recording, truthCalibration(sim->model, sim->site.fieldUt));
      ASSERT_TRUE(si);
      const Counted c = countLive(*si, std::string(segment) + "_right");
      std::printf("[ figures ] live %s: %zu while walking, %zu at the stop, offline %zu\n", name.c_str(), c.live,
                  c.finished, c.offline);
      EXPECT_GE(c.offline, sim->strides.size() - 2) << name;
      EXPECT_EQ(c.finished, c.offline) << name;
      EXPECT_LE(c.live, c.finished) << name;
      EXPECT_GE(c.live + 2, c.finished) << name;  // the last 2.5 s wait for the next swing
    }
  }
}

// Real lower-back walks, a straight walk and daily activities with turns and shuffles (mobgap, McRoberts
// at 100 Hz). The straight walk's live count is the whole analysis's. In daily activities steps near a
// window's edges come and go: measured 95 live against 92 (87 against 86 at algorithm 0.4.9, before the
// turning steps' weight transfers; 134 against 122 while their walking direction came from all of a 20 s
// window, sit-to-stands too; 94 against 91 before a loading peak had to rise from its trough, algorithm 0.4.8;
// 97 when a stride was counted 2.5 s after its end, before the +-5 s gravity average over it was complete).
TEST(LiveSegmentStrides, CountTheRealLowerBackWalks) {
  const auto csv = test::sharedData() / "mobgap-lowerback" / "data_csv" / "HA" / "001";
  PASSO_REQUIRE_FILE(csv / "TimeMeasure1_Test5_Trial1.csv");
  for (const char* trial : {"TimeMeasure1_Test5_Trial1.csv", "TimeMeasure1_Test11_Trial1.csv"}) {
    auto rec = parseRecordingCsv(test::mobgapAsPassoRecording(csv / trial), trial);
    ASSERT_TRUE(rec);
    auto si = toSi(*rec);
    ASSERT_TRUE(si);
    const Counted c = countLive(*si, "waist");
    std::printf("[ figures ] live lower back %s: %zu at the stop, offline %zu\n", trial, c.finished, c.offline);
    ASSERT_GE(c.offline, 8u) << trial;
    const double tolerance =
        std::string(trial).find("Test5") != std::string::npos ? 0 : 0.05 * static_cast<double>(c.offline);
    EXPECT_LE(std::abs(static_cast<double>(c.finished) - static_cast<double>(c.offline)), tolerance) << trial;
  }
}

// Standing still, then nothing but a still sensor: no stride is made up.
TEST(LiveSegmentStrides, CountNothingWithoutWalking) {
  LiveSegmentStrideCounter counter("shank_left");
  for (int k = 0; k < 200 * 30; ++k) {
    counter.add(k / 200.0, Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d(0.001, -0.002, 0.001));
  }
  counter.finish();
  EXPECT_EQ(counter.strides(), 0u);
}

}  // namespace
}  // namespace passo
