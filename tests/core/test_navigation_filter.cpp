// The zero-velocity-aided filter itself (navigation_filter.h), on simulated walks whose true path is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "estimation/calibration.h"
#include "estimation/gait_events.h"
#include "estimation/navigation_filter.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/zero_velocity.h"
#include "simulated_unit.h"

namespace passo {
namespace {

// Every stance cut to `keep_s` about its middle: the brief foot-flat of an equinus gait (a foot that lands on its
// forefoot and barely rests its heel) or of a brisk walk, where the foot stands still for a tenth of a second.
std::vector<bool> briefStances(const std::vector<bool>& stationary, const std::vector<double>& time_s, double keep_s) {
  std::vector<bool> out(stationary.size(), false);
  for (const Stance& s : stancesOf(stationary)) {
    const double middle = 0.5 * (time_s[s.first] + time_s[s.last]);
    for (std::size_t k = s.first; k <= s.last; ++k) out[k] = std::abs(time_s[k] - middle) <= 0.5 * keep_s;
  }
  return out;
}

// The largest error of the height at the stances' middles against the truth, from the first stance on.
double worstStanceHeightError(const NavigationSolution& nav, const SimulatedSession& session,
                              const std::vector<bool>& stationary) {
  const std::vector<Stance> stances = stancesOf(stationary);
  const std::size_t first = stances.front().first;
  double worst = 0;
  for (const Stance& s : stances) {
    const std::size_t k = (s.first + s.last) / 2;
    const double estimated = nav.position_m[k].z() - nav.position_m[first].z();
    const double truth = session.truth[k].position_m.z() - session.truth[first].position_m.z();
    worst = std::max(worst, std::abs(estimated - truth));
  }
  return worst;
}

}  // namespace

// The loading response's window without a vertical update (NavigationSettings::loadingResponseS, 0.1 s) is at
// most half the stance: a foot that stands still for 0.08 s still gets its vertical velocity zeroed, where the
// whole window would leave such stances with no vertical update at all, the vertical velocity left as the swing
// ended (1.6-3.2 mm/s here with seeds 3, 8, 21; 49-52 mm/s with a 0.05 m/s^2 accelerometer drift the
// calibration does not know, against 0.16-0.30 mm/s with the cap).
TEST(NavigationFilter, ABriefFootFlatStillHoldsTheHeight) {
  auto session = simulateScenario("walk-120", 8);
  ASSERT_TRUE(session);
  auto si = applyCalibration(session->recording, test::calibrateUnit(8));
  ASSERT_TRUE(si);
  ASSERT_EQ(session->truth.size(), si->size());
  const std::vector<bool> stationary = detectZeroVelocity(*si);

  auto whole = navigate(*si, stationary);
  ASSERT_TRUE(whole) << whole.error().describe();
  const double wholeError = worstStanceHeightError(*whole, *session, stationary);

  const std::vector<bool> brief = briefStances(stationary, si->time_s, 0.08);
  auto cut = navigate(*si, brief);
  ASSERT_TRUE(cut) << cut.error().describe();
  const double briefError = worstStanceHeightError(*cut, *session, brief);
  double worstVerticalSpeed = 0;  // at the end of each brief stance
  for (const Stance& st : stancesOf(brief))
    worstVerticalSpeed = std::max(worstVerticalSpeed, std::abs(cut->velocity_mps[st.last].z()));

  std::cout << "[ figures ] walk-120's worst stance height error: " << 1000 * wholeError << " mm with its stances, "
            << 1000 * briefError << " mm with 0.08 s of each, whose vertical velocity ends within "
            << 1000 * worstVerticalSpeed << " mm/s\n";
  // 0.10 mm/s (3.2 mm/s with the whole window in each brief stance). The heights: 12 and 7 mm (8.8 mm with the
  // whole window: over 20 strides an accurate sensor hardly drifts in height either way). They were 52 and
  // 81 mm while the simulator's samples aliased the heel strikes' ringing (walk_simulator.cpp): the walk
  // climbed 2.6 mm a stride.
  EXPECT_LT(worstVerticalSpeed, 0.0005);
  EXPECT_LT(wholeError, 0.02);
  EXPECT_LT(briefError, 0.012);
}

namespace {

// A foot rocking on the floor: a sensor h above its contact, standing 1 s, then pitching A (1 - cos 2 pi f t) / 2
// about that contact (x-io's real foot-flats turn at 7-16 deg/s like this). The truth's tilt, and the sensor's
// horizontal velocity, at every sample.
struct Rocking {
  Recording recording;
  std::vector<Eigen::Matrix3d> sensorToNav;
  std::vector<double> horizontalSpeed_mps;
};

Rocking rockingOnTheFloor(double h, double amplitudeDeg, double frequencyHz, double seconds) {
  const double fs = 200, g = 9.81, a = amplitudeDeg * std::numbers::pi / 180, w = 2 * std::numbers::pi * frequencyHz;
  Rocking out;
  for (int k = 0; k < static_cast<int>(seconds * fs); ++k) {
    const double t = k / fs, u = std::max(0.0, t - 1);
    // From 0 to A and back, smoothly from rest: A (1 - cos w t) / 2.
    const double th = 0.5 * a * (1 - std::cos(w * u)), thd = 0.5 * a * w * std::sin(w * u);
    const double thdd = t < 1 ? 0 : 0.5 * a * w * w * std::cos(w * u);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()).toRotationMatrix();
    // p = (h sin th, 0, h cos th) about the contact at the origin.
    const Eigen::Vector3d acc(h * (thdd * std::cos(th) - thd * thd * std::sin(th)), 0,
                              h * (-thdd * std::sin(th) - thd * thd * std::cos(th)));
    out.recording.time_s.push_back(t);
    out.recording.gyr.emplace_back(0, thd, 0);
    out.recording.acc.push_back(r.transpose() * (acc + Eigen::Vector3d(0, 0, g)));
    out.sensorToNav.push_back(r);
    out.horizontalSpeed_mps.push_back(std::abs(h * thd * std::cos(th)));
  }
  return out;
}

// The largest tilt error (the angle between the estimated and true up, in the sensor frame) from `from_s` on,
// degrees.
double worstTiltDeg(const NavigationSolution& nav, const Rocking& truth, double from_s) {
  double worst = 0;
  for (std::size_t k = 0; k < nav.sensorToNav.size(); ++k) {
    if (nav.time_s[k] < from_s) continue;
    const Eigen::Vector3d estimated = nav.sensorToNav[k].inverse() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = truth.sensorToNav[k].transpose() * Eigen::Vector3d::UnitZ();
    worst = std::max(worst, std::acos(std::clamp(estimated.dot(up), -1.0, 1.0)) * 180 / std::numbers::pi);
  }
  return worst;
}

}  // namespace

// The zero-velocity update expects a stance's rolling on the floor (NavigationSettings::sensorHeightM): a
// foot rocking 3 deg and back each second (9.4 deg/s at its fastest), 6 cm under the sensor, flagged still,
// keeps its tilt and its velocity true. Expecting no motion, the update stops the sensor's h w (1 cm/s) and
// reads what it stopped as a tilt error, 25 times the other's.
TEST(NavigationFilter, AFootRockingOnTheFloorKeepsItsTilt) {
  const Rocking rocking = rockingOnTheFloor(0.06, 3, 1, 11);
  // Standing, then rocking: two stances, so the first alignment is the level standing's.
  std::vector<bool> still(rocking.recording.size(), true);
  still[200] = false;
  NavigationSettings expectingNoMotion;
  expectingNoMotion.sensorHeightM = 0;
  auto rolling = navigate(rocking.recording, still);
  auto fixed = navigate(rocking.recording, still, expectingNoMotion);
  ASSERT_TRUE(rolling && fixed);
  const double withRolling = worstTiltDeg(*rolling, rocking, 0), without = worstTiltDeg(*fixed, rocking, 0);
  const auto worstSpeedError = [&](const NavigationSolution& nav) {
    double worst = 0;
    for (std::size_t k = 0; k < nav.velocity_mps.size(); ++k) {
      worst = std::max(worst, std::abs(nav.velocity_mps[k].head<2>().norm() - rocking.horizontalSpeed_mps[k]));
    }
    return worst;
  };
  const double speedError = worstSpeedError(*rolling), speedErrorWithout = worstSpeedError(*fixed);
  std::printf(
      "[ figures ] a foot rocking on the floor: worst tilt error %.4f deg (%.4f deg expecting no motion), "
      "worst horizontal speed error %.2f mm/s (%.2f mm/s)\n",
      withRolling, without, 1000 * speedError, 1000 * speedErrorWithout);
  EXPECT_LT(withRolling, 0.005);
  EXPECT_GT(without, 5 * withRolling);
  EXPECT_LT(speedError, 0.0005);
  EXPECT_GT(speedErrorWithout, 0.009);  // the rocking's own 9.9 mm/s: the update stops it
}

}  // namespace passo
