// The gyroscope's axes against the accelerometer's (gyro_axes_check.h), on simulated walks whose axes are
// known and on x-io's real loops; eGait's Shimmer2R, whose gyroscope is turned against its accelerometer,
// is in test_real_two_feet.cpp.
#include <gtest/gtest.h>

#include "estimation/gait_events.h"
#include "estimation/gyro_axes_check.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/zero_velocity.h"
#include "io/recording_csv.h"
#include "simulated_unit.h"
#include "test_data.h"

namespace passo {
namespace {

Recording simulatedWalk(const char* scenario) {
  auto session = simulateScenario(scenario, 21);
  EXPECT_TRUE(session) << scenario;
  auto si = applyCalibration(session->recording, test::calibrateUnit(21));
  EXPECT_TRUE(si) << scenario;
  return *si;
}

std::optional<GyroAxesMismatch> check(const Recording& si) {
  return gyroAxesMismatch(si, stancesOf(detectZeroVelocity(si, {})));
}

TEST(GyroAxesCheck, ARecordingsOwnAxesPass) {
  for (const char* scenario : {"walk-90", "walk-120", "walk-slow", "walk-frail", "loop", "stairs"}) {
    const auto mismatch = check(simulatedWalk(scenario));
    EXPECT_FALSE(mismatch) << scenario << ": " << describeAxes(mismatch->axes);
  }
  PASSO_REQUIRE_FILE(test::sharedData() / "xio-gait-tracking" / "short_walk.csv");
  for (const char* file : {"short_walk.csv", "long_walk.csv"}) {
    auto rec = parseRecordingCsv(test::xioAsPassoRecording(test::sharedData() / "xio-gait-tracking" / file), file);
    ASSERT_TRUE(rec);
    const auto mismatch = check(*toSi(*rec));
    EXPECT_FALSE(mismatch) << file << ": " << describeAxes(mismatch->axes);
  }
}

// A gyroscope recorded in another frame than the accelerometer's: the reading that undoes it is found (on
// a foot that turns mostly about one axis, the other two axes' signs can matter little: the found reading
// need only bring the movements to rest and undo the main axis).
TEST(GyroAxesCheck, ExchangedOrReversedAxesAreFoundAndNamed) {
  const Recording walk = simulatedWalk("walk-90");
  Eigen::Matrix3d exchanged;  // x and y exchanged, z reversed (eGait's Shimmer2R)
  exchanged << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  Eigen::Matrix3d rolled;  // x <- z, y <- x, z <- y
  rolled << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Eigen::Matrix3d reversed = -Eigen::Matrix3d::Identity();  // a left-handed gyroscope
  for (const Eigen::Matrix3d& recorded : {exchanged, rolled, reversed}) {
    Recording other = walk;
    for (Eigen::Vector3d& w : other.gyr) w = recorded * w;
    const auto mismatch = check(other);
    ASSERT_TRUE(mismatch) << describeAxes(recorded);
    std::printf("[ figures ] gyro recorded as %s: read as %s, %.2f m/s at the next stance (%.2f as recorded)\n",
                describeAxes(recorded).c_str(), describeAxes(mismatch->axes).c_str(), mismatch->remappedMps,
                mismatch->asRecordedMps);
    EXPECT_LT(mismatch->remappedMps, 0.3);
    EXPECT_GT(mismatch->asRecordedMps, 1.5);
    // The foot's main axis of rotation, x in the simulated sensor, is read back as x.
    EXPECT_EQ((mismatch->axes * recorded).col(0), Eigen::Vector3d::UnitX()) << describeAxes(mismatch->axes);
  }
  EXPECT_EQ(describeAxes(exchanged), "(y, x, -z)");
}

}  // namespace
}  // namespace passo
