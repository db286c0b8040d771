#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "estimation/foot_trajectory.h"
#include "io/recording_csv.h"
#include "test_data.h"

namespace passo {

namespace {

constexpr double kG = kStandardGravity;

// Known truth, kinematically consistent: a sensor mounted with orientation `mount` (sensor to nav at
// rest) stands still, then moves along `heading` with a(t) = A sin(2 pi t / T) for one period T (the
// velocity rises and returns to zero; displacement A T^2 / (2 pi)) while pitching about the nav y axis
// by theta(t) = Theta (1 - cos(2 pi t / T)) / 2, as a foot rolls through its swing.
// Sensor to nav R(t) = Ry(theta) M; specific force f = R^T (a + g z); rate w = M^T theta' y.
Recording stridesWithKnownLength(int strides, double amplitude, double period, const Eigen::Quaterniond& mount,
                                 double heading, double rateHz = 200) {
  constexpr double kPitch = 0.6;  // rad, peak of the swing's pitch excursion
  Recording rec;
  const double dt = 1.0 / rateHz;
  const Eigen::Vector3d direction(std::cos(heading), std::sin(heading), 0);
  const Eigen::Vector3d pitchAxis = Eigen::Vector3d::UnitZ().cross(direction);
  double t = 0;
  auto add = [&](const Eigen::Vector3d& navAcc, double pitch, double pitchRate) {
    const Eigen::Quaterniond sensorToNav = Eigen::Quaterniond(Eigen::AngleAxisd(pitch, pitchAxis)) * mount;
    rec.time_s.push_back(t);
    rec.acc.push_back(sensorToNav.conjugate() * (navAcc + kG * Eigen::Vector3d::UnitZ()));
    rec.gyr.push_back(mount.conjugate() * (pitchRate * pitchAxis));
    t += dt;
  };
  const auto still = static_cast<int>(0.6 * rateHz);
  const auto n = static_cast<int>(period * rateHz);
  for (int s = 0; s < strides; ++s) {
    for (int k = 0; k < still; ++k) add(Eigen::Vector3d::Zero(), 0, 0);
    for (int k = 0; k < n; ++k) {
      const double phase = 2 * std::numbers::pi * k / n;
      add(direction * amplitude * std::sin(phase), kPitch * (1 - std::cos(phase)) / 2,
          kPitch * std::numbers::pi / period * std::sin(phase));
    }
  }
  for (int k = 0; k < still; ++k) add(Eigen::Vector3d::Zero(), 0, 0);
  return rec;
}

}  // namespace

TEST(FootTrajectory, RecoversKnownStrideLengthsAtAnyMounting) {
  // 3 strides of A T^2/(2 pi) = 8 * 0.8^2 / (2 pi) = 0.8149 m each.
  const double amplitude = 8;
  const double period = 0.8;
  const double strideLength = amplitude * period * period / (2 * std::numbers::pi);
  const Eigen::Quaterniond mount(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const Recording rec = stridesWithKnownLength(3, amplitude, period, mount, 0.9);
  auto path = trackFoot(rec);
  ASSERT_TRUE(path) << path.error().describe();
  EXPECT_EQ(path->stanceCount(), 4u);
  const Eigen::Vector3d end = path->position_m.back();
  // Tolerance 5 mm over 2.44 m: trapezoidal integration of a 200 Hz sine is accurate far beyond that.
  EXPECT_NEAR(end.x(), 3 * strideLength, 0.005);
  EXPECT_NEAR(end.y(), 0.0, 0.005);  // x is the heading of the first stride (interfaces.md)
  EXPECT_NEAR(end.z(), 0.0, 0.005);
  EXPECT_NEAR(path->pathLengthM(), 3 * strideLength, 0.005);
}

TEST(FootTrajectory, TiltStaysLockedToGravityDespiteGyroBias) {
  // 20 s still with a 0.01 rad/s gyro bias: open loop the tilt would drift by 0.2 rad; the gravity
  // re-alignment at stance must hold it (a wrong sign in the correction would make it worse instead).
  Recording rec;
  for (int k = 0; k < 4000; ++k) {
    rec.time_s.push_back(k * 0.005);
    rec.acc.emplace_back(0, 0, kG);
    rec.gyr.emplace_back(0.01, 0, 0);
  }
  auto path = trackFoot(rec);
  ASSERT_TRUE(path) << path.error().describe();
  const Eigen::Vector3d up = path->sensorToNav.back() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, up.z())), 0.01);
}

TEST(FootTrajectory, RefusesARecordingThatNeverStandsStill) {
  Recording rec;
  for (int k = 0; k < 400; ++k) {
    rec.time_s.push_back(k * 0.005);
    rec.acc.emplace_back(3 * std::sin(k * 0.1), 0, kG);
    rec.gyr.emplace_back(2.0, 0, 0);
  }
  auto path = trackFoot(rec);
  ASSERT_FALSE(path);
  EXPECT_NE(path.error().message.find("never stands still"), std::string::npos);
}

// Real data: x-io's short walk is a closed loop (../shared/data/xio-gait-tracking/README: start = end);
// x-io's own script ends 82 mm from the start (0.33 % of the path).
TEST(FootTrajectory, XioShortWalkClosesTheLoop) {
  const auto demo = test::resources() / "demo" / "xio_short_walk.csv";
  PASSO_REQUIRE_FILE(demo);
  auto raw = readRecordingCsv(demo.string());
  ASSERT_TRUE(raw) << raw.error().describe();
  auto si = toSi(*raw);
  ASSERT_TRUE(si);
  auto path = trackFoot(*si);
  ASSERT_TRUE(path) << path.error().describe();
  const double length = path->pathLengthM();
  const double closure = path->position_m.back().norm();
  std::cout << "[ figures ] xio short walk: path " << length << " m, end error " << closure * 1000 << " mm ("
            << 100 * closure / length << " %), " << path->stanceCount() << " stances\n";
  EXPECT_GT(length, 20.0);
  EXPECT_LT(length, 30.0);
  EXPECT_LT(closure / length, 0.015);
}

}  // namespace passo
