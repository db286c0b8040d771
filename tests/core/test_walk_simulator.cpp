// The walking simulator's truth is kinematically consistent: its rate and specific force integrate back to
// its own orientation and path (strapdown integration with the true initial state, no aiding).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "estimation/calibration.h"
#include "estimation/live_gait.h"
#include "estimation/quintic.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/walk_simulator.h"

namespace passo {

namespace {

constexpr double kG = 9.81;

WalkSpec straightWalk(int strides, double cadence) {
  WalkSpec spec;
  for (int i = 0; i < strides; ++i) {
    StrideSpec s;
    s.duration_s = 120.0 / cadence;  // the seed's cadence counts steps per minute
    s.length_m = seedStrideLengthM(cadence);
    spec.strides.push_back(s);
  }
  return spec;
}

// Strapdown integration of the truth's own signals (midpoint rate, trapezoid acceleration).
void integrateBack(const WalkTruth& truth, double& worstAngleDeg, double& worstPositionM) {
  const auto& m = truth.motion;
  Eigen::Quaterniond q = m.front().sensorToNav;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d p = m.front().position_m;
  Eigen::Vector3d aPrev = q * m.front().specificForce_mps2 - Eigen::Vector3d(0, 0, kG);
  worstAngleDeg = 0;
  worstPositionM = 0;
  for (std::size_t k = 1; k < m.size(); ++k) {
    const double dt = m[k].time_s - m[k - 1].time_s;
    const Eigen::Vector3d w = 0.5 * (m[k - 1].angularRate_radps + m[k].angularRate_radps) * dt;
    if (w.norm() > 0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()))).normalized();
    const Eigen::Vector3d a = m[k].sensorToNav * m[k].specificForce_mps2 - Eigen::Vector3d(0, 0, kG);
    const Eigen::Vector3d vNext = v + 0.5 * (aPrev + a) * dt;
    p += 0.5 * (v + vNext) * dt;
    v = vNext;
    aPrev = a;
    worstAngleDeg = std::max(worstAngleDeg, q.angularDistance(m[k].sensorToNav) * 180 / std::numbers::pi);
    worstPositionM = std::max(worstPositionM, (p - m[k].position_m).norm());
  }
}

}  // namespace

TEST(Quintic, MatchesItsSixBoundaryConditions) {
  const QuinticSegment q(0.7, 1.0, -2.0, 3.0, 4.0, 5.0, -6.0);
  double p, v, a;
  q.evaluate(0, p, v, a);
  EXPECT_NEAR(p, 1.0, 1e-12);
  EXPECT_NEAR(v, -2.0, 1e-12);
  EXPECT_NEAR(a, 3.0, 1e-12);
  q.evaluate(0.7, p, v, a);
  EXPECT_NEAR(p, 4.0, 1e-10);
  EXPECT_NEAR(v, 5.0, 1e-10);
  EXPECT_NEAR(a, -6.0, 1e-9);
}

TEST(WalkSimulator, SignalsIntegrateBackToThePose) {
  WalkSpec spec = straightWalk(10, 110);
  spec.heelStrikeImpacts = false;  // impacts are velocity steps: checked separately below
  spec.sensorToFoot = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  spec.strides[4].turnDeg = 30;
  spec.strides[6].rise_m = 0.17;
  const WalkTruth truth = simulateWalk(spec, 1000, kG);
  double angle = 0;
  double position = 0;
  integrateBack(truth, angle, position);
  EXPECT_LT(angle, 0.01);      // degrees after ~20 s at 1 kHz
  EXPECT_LT(position, 0.005);  // metres over ~13 m of walking (trapezoid error at 1 kHz)
}

TEST(WalkSimulator, ImpactsKeepOrientationAndAddOnlyVibration) {
  // 4 kHz: the impact is a sharp pulse, and any velocity error of the check's own integration stays.
  const WalkTruth truth = simulateWalk(straightWalk(6, 100), 4000, kG);
  double angle = 0;
  double position = 0;
  integrateBack(truth, angle, position);
  EXPECT_LT(angle, 0.01);
  EXPECT_LT(position, 0.005);
  double peak = 0;
  for (const MotionSample& m : truth.motion) peak = std::max(peak, m.specificForce_mps2.norm());
  EXPECT_GT(peak, 15.0);  // heel strikes are felt
}

// Each sample is its interval's mean (an ideal anti-aliasing filter): at 200 Hz the heel strikes' ringing,
// sampled at the same phase every stride, no longer integrates to a velocity step. The specific force of an
// ideal sensor, rotated by the true attitude and integrated (trapezoids) over walk-120's 20 strides, leaves
// the foot nearly still at the last foot-flat.
TEST(WalkSimulator, SamplesAtTwoHundredHertzDoNotAliasTheHeelStrikes) {
  const WalkTruth truth = simulateWalk(straightWalk(20, 120), 200, kG);
  const std::vector<MotionSample>& m = truth.motion;
  const double still = 0.5 * (truth.strides.back().footFlat_s + truth.strides.back().heelOff_s);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  auto accelerationAt = [&](std::size_t k) {
    return Eigen::Vector3d(m[k].sensorToNav * m[k].specificForce_mps2 - Eigen::Vector3d(0, 0, kG));
  };
  for (std::size_t k = 1; k < m.size() && m[k].time_s <= still; ++k)
    v += 0.5 * (accelerationAt(k - 1) + accelerationAt(k)) * (m[k].time_s - m[k - 1].time_s);
  std::cout << "[ figures ] walk-120 at 200 Hz, an ideal sensor: velocity at the last foot-flat " << 1000 * v.norm()
            << " mm/s (vertical " << 1000 * v.z() << ")\n";
  // 7.2 mm/s, 0.36 mm/s a stride (123 mm/s when each sample was the instant's; 6.2 mm/s with 32 points a
  // sample instead of 8: the rest is the attitude turning within each interval, which the trapezoids leave out).
  EXPECT_LT(v.norm(), 0.012);
}

TEST(WalkSimulator, StridesFollowTheSeedsTableAndRollOnTheFloorAtFootFlat) {
  WalkSpec spec = straightWalk(8, 90);
  const WalkTruth truth = simulateWalk(spec, 200, kG);
  ASSERT_EQ(truth.strides.size(), 8u);
  for (std::size_t k = 1; k < truth.strides.size(); ++k) {
    EXPECT_NEAR(truth.strides[k].length_m, 1.16, 1e-9);
    EXPECT_NEAR(truth.strides[k].duration_s, 120.0 / 90, 1e-9);  // the seed's table: 1.33 s
  }
  EXPECT_NEAR(truth.distance_m, 8 * 1.16, 1e-9);
  // Between foot-flat and heel-off the foot rolls about its long axis (the sensor's x here) and back: its
  // rate peaks at 3.43 A / T (the bump 64 tau^3 (1 - tau)^3), 13.8 deg/s over walk-90's 0.373 s foot-flat,
  // and the sensor comes back to where it was at foot-flat, 7 cm above the contact.
  const StrideTruth& s = truth.strides[3];
  const double flat = s.heelOff_s - s.footFlat_s;
  double peakDegps = 0, offAxis = 0;
  Eigen::Vector3d atFootFlat = Eigen::Vector3d::Zero(), atHeelOff = Eigen::Vector3d::Zero();
  for (const MotionSample& m : truth.motion) {
    if (m.time_s > s.footFlat_s && m.time_s < s.heelOff_s) {
      peakDegps = std::max(peakDegps, std::abs(m.angularRate_radps.x()) * 180 / std::numbers::pi);
      offAxis = std::max(offAxis, m.angularRate_radps.tail<2>().norm());
    }
    if (std::abs(m.time_s - s.footFlat_s) < 1e-9) atFootFlat = m.position_m;
    if (std::abs(m.time_s - s.heelOff_s) < 2.5e-3) atHeelOff = m.position_m;
  }
  EXPECT_NEAR(flat, 0.28 * 120.0 / 90, 1e-9);
  EXPECT_NEAR(peakDegps, 3.4346 * spec.footFlatRollDeg / flat, 0.3);
  EXPECT_LT(offAxis, 1e-9);
  EXPECT_LT((atHeelOff - atFootFlat).norm(), 1e-6);
  // With no roll the foot-flat is still: zero rate, gravity only.
  spec.footFlatRollDeg = 0;
  for (const MotionSample& m : simulateWalk(spec, 200, kG).motion) {
    if (m.time_s > s.footFlat_s + 0.01 && m.time_s < s.heelOff_s - 0.01) {
      EXPECT_LT(m.angularRate_radps.norm(), 1e-9);
      EXPECT_NEAR(m.specificForce_mps2.norm(), kG, 1e-9);
    }
  }
  EXPECT_DOUBLE_EQ(seedStrideLengthM(105), (1.27 + 1.33) / 2);
}

}  // namespace passo

namespace passo {

// The live counter sees every stride of the seed's walks as the samples arrive: the simulated truth's
// count, the first stride (from standing) included.
TEST(LiveStrideCounter, CountsEveryStrideOfTheSimulatedWalks) {
  for (const char* name : {"walk-90", "walk-120", "walk-slow", "walk-frail", "loop"}) {
    auto session = simulateScenario(name, 7);
    ASSERT_TRUE(session);
    auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
    ASSERT_TRUE(si);
    LiveStrideCounter counter;
    for (std::size_t i = 0; i < si->size(); ++i) counter.add(si->time_s[i], si->acc[i], si->gyr[i]);
    EXPECT_EQ(counter.strides(), session->strides.size()) << name;
  }
}

}  // namespace passo

namespace passo {

// The wizard's stillness meter: still time grows at rest, resets on a movement; the face from gravity.
TEST(LiveStillness, MeasuresRestAndTellsTheFace) {
  LiveStillness meter;
  double still = 0;
  for (int k = 0; k <= 400; ++k) still = meter.add(k / 200.0, Eigen::Vector3d(0, 0.3, -9.8), Eigen::Vector3d::Zero());
  EXPECT_NEAR(still, 2.0, 0.01);
  EXPECT_EQ(faceUp(meter.meanForce()).face, 5);  // -z up: the force points along -z
  EXPECT_NEAR(faceUp(meter.meanForce()).offAxisDeg, std::atan2(0.3, 9.8) * 180 / std::numbers::pi, 1e-9);
  EXPECT_EQ(meter.add(2.005, Eigen::Vector3d(0, 0.3, -9.8), Eigen::Vector3d(0.5, 0, 0)), 0.0);
  EXPECT_EQ(faceUp(Eigen::Vector3d(9.8, 0, 0)).face, 0);
}

}  // namespace passo
