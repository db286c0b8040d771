// The foot pipeline against known truth: the walking simulator (every scenario, a random sensor unit
// calibrated by its own simulated calibration session), then the real closed loops of x-io.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "estimation/accel_calibration.h"
#include "estimation/calibration_sessions.h"
#include "estimation/foot_analysis.h"
#include "estimation/gait_events.h"
#include "estimation/gyro_calibration.h"
#include "estimation/mag_calibration.h"
#include "estimation/placement_analysis.h"
#include "estimation/simulation_scenarios.h"
#include "io/analysis_json.h"
#include "io/recording_csv.h"
#include "simulated_unit.h"
#include "test_data.h"

namespace passo {

namespace {

using test::calibrateUnit;
using test::calibrateUnitInField;

struct Scored {
  double lengthRmseM = 0;
  double distanceErrorPct = 0;
  double endErrorPct = 0;
  double heelStrikeMaeS = 0;
  double strideTimeMaeS = 0;
};

Scored score(const FootAnalysis& a, const SimulatedSession& s) {
  Scored out;
  double sq = 0;
  double hs = 0;
  double dur = 0;
  int durN = 0;
  for (std::size_t i = 0; i < s.strides.size(); ++i) {
    sq += std::pow(a.strides[i].length_m - s.strides[i].length_m, 2);
    hs += std::abs(a.strides[i].heelStrike_s.value_or(1e9) - s.strides[i].heelStrike_s);
    if (a.strides[i].duration_s && s.strides[i].duration_s > 0) {
      dur += std::abs(*a.strides[i].duration_s - s.strides[i].duration_s);
      ++durN;
    }
  }
  const auto n = static_cast<double>(s.strides.size());
  out.lengthRmseM = std::sqrt(sq / n);
  out.heelStrikeMaeS = hs / n;
  out.strideTimeMaeS = durN ? dur / durN : 0;
  out.distanceErrorPct = 100 * (a.summary.distance_m - s.distance_m) / s.distance_m;
  // End point: the sensor at its last stance against the truth (both start at the origin; the heading
  // is ENU for both when the magnetometer fixes it, otherwise the first stride's for both).
  const Eigen::Vector3d end = a.navigation.position_m.back();
  Eigen::Vector3d truthEnd = s.truth.back().position_m;
  if (!a.navigation.headingFromMagnetometer) {
    const Eigen::Vector3d first = s.strides.front().endPosition_m - s.strides.front().startPosition_m;
    truthEnd = Eigen::AngleAxisd(-std::atan2(first.y(), first.x()), Eigen::Vector3d::UnitZ()) * truthEnd;
  }
  out.endErrorPct = 100 * (end - truthEnd).norm() / s.distance_m;
  return out;
}

}  // namespace

class SimulatedWalk : public ::testing::TestWithParam<const char*> {};

TEST_P(SimulatedWalk, EveryStrideFoundWithCentimetreLengths) {
  const std::string name = GetParam();
  auto session = simulateScenario(name, 21);
  ASSERT_TRUE(session) << session.error().describe();
  auto si = applyCalibration(session->recording, calibrateUnit(21));
  ASSERT_TRUE(si);
  auto analysis = analyzeFoot(*si);
  ASSERT_TRUE(analysis) << analysis.error().describe();
  ASSERT_EQ(analysis->strides.size(), session->strides.size()) << "every stride found, no extra";
  const Scored s = score(*analysis, *session);
  std::cout << "[ figures ] " << name << ": stride length RMSE " << 100 * s.lengthRmseM << " cm, distance error "
            << s.distanceErrorPct << " %, end-point error " << s.endErrorPct << " % of " << session->distance_m
            << " m, heel strike MAE " << 1000 * s.heelStrikeMaeS << " ms, stride time MAE " << 1000 * s.strideTimeMaeS
            << " ms\n";
  EXPECT_LE(s.lengthRmseM, 0.01);  // issue 4: stride length RMSE <= 1 cm
  // Held to a millimetre: the walks that turn most came out 0.31 (loop), 0.18 (Timed Up and Go) and 0.14 cm
  // (outdoor) while the heading updates moved the foot by their revision of the whole path walked and the
  // smoother put that into the stride ending there (algorithm 0.4.7, navigation_filter.cpp's
  // updateHoldingTheFoot). 0.03-0.08 cm now.
  EXPECT_LE(s.lengthRmseM, 0.001);
  EXPECT_LE(std::abs(s.distanceErrorPct), 0.3);  // distance error <= 0.3 %
  EXPECT_LE(s.heelStrikeMaeS, 0.015);
  EXPECT_LE(s.strideTimeMaeS, 0.015);
  // The outdoor route (680 m, magnetic disturbances) ends 0.10 % from truth with the unit's own
  // calibration (1.0 % before the magnetometer was aligned with the accelerometer): issue 4 asks 0.5 %.
  if (name == "outdoor")
    EXPECT_LE(s.endErrorPct, 0.5);
  else
    EXPECT_LE(s.endErrorPct, 0.8);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SimulatedWalk,
                         ::testing::Values("walk-90", "walk-100", "walk-110", "walk-120", "walk-slow", "walk-frail",
                                           "treadmill", "loop", "stairs", "tug", "outdoor"));

// A frail patient's walk (walk-frail: 0.4 m strides in 2 s, 0.2 m/s): before it lands, the slow swing's foot
// reverses from plantar- to dorsiflexion, its rate passing through zero while it still moves at 0.2 m/s and
// decelerates at 2 m/s^2, which SHOE's statistic barely sees (a horizontal acceleration only changes |f| by
// a^2 / 2g). For 0.05 s it looked still: a zero-velocity update on a moving foot, and the walk came out 13-24 %
// short at 100-400 Hz (37 % with every stride alike). A foot-flat lasts a fifth of its cycle or more; a still
// stretch under 4 % of its cycle (ZeroVelocitySettings::minStanceShare) is taken for none.
TEST(FootAnalysis, AFrailWalksSwingIsNotTakenForAFootFlat) {
  for (double rate : {100.0, 200.0, 400.0}) {
    auto session = simulateScenario("walk-frail", 5, rate);
    ASSERT_TRUE(session);
    auto si = applyCalibration(session->recording, calibrateUnit(5));
    ASSERT_TRUE(si);
    FootAnalysisSettings anyLength;
    anyLength.zeroVelocity.minStanceShare = 0;
    auto a = analyzeFoot(*si);
    auto before = analyzeFoot(*si, anyLength);
    ASSERT_TRUE(a && before);
    ASSERT_EQ(a->strides.size(), session->strides.size()) << rate;
    // Not one sample of a swing (toe-off to heel strike, 10 ms in from each) is taken for still.
    std::size_t stillInSwings = 0, stillInSwingsBefore = 0;
    for (const StrideTruth& t : session->strides) {
      for (std::size_t k = 0; k < si->size(); ++k) {
        if (si->time_s[k] > t.previousToeOff_s + 0.01 && si->time_s[k] < t.heelStrike_s - 0.01) {
          stillInSwings += a->stationary[k] ? 1 : 0;
          stillInSwingsBefore += before->stationary[k] ? 1 : 0;
        }
      }
    }
    const Scored s = score(*a, *session), b = score(*before, *session);
    std::printf(
        "[ figures ] walk-frail at %.0f Hz: RMSE %.2f cm, distance %+.2f %%, still samples in its swings %zu (%zu and "
        "%+.1f %% taking still stretches of any length)\n",
        rate, 100 * s.lengthRmseM, s.distanceErrorPct, stillInSwings, stillInSwingsBefore, b.distanceErrorPct);
    EXPECT_EQ(stillInSwings, 0u) << rate;
    EXPECT_LE(s.lengthRmseM, 0.01) << rate;
    EXPECT_LE(std::abs(s.distanceErrorPct), 0.3) << rate;
    EXPECT_GE(stillInSwingsBefore, session->strides.size() * 5) << rate;
    EXPECT_LT(b.distanceErrorPct, -10) << rate;
  }
}

// The Calibration page's flow (faces and edges, rest, free rotation; no turntable) is as good as a
// Ferraris session once the gyro's gain comes from the flips between the poses. At its nominal gain the
// gyro's scale and axis errors (rates 2-3 % off) make the walks 0.5-2 % short or long.
TEST(FootAnalysis, TheInFieldCalibrationGivesCentimetreStrides) {
  for (std::uint64_t seed : {3u, 4u}) {
    for (const char* name : {"walk-100", "walk-slow", "walk-frail", "loop", "tug"}) {
      auto session = simulateScenario(name, seed);
      ASSERT_TRUE(session);
      auto scored = [&](const Calibration& cal) {
        auto si = applyCalibration(session->recording, cal);
        auto a = analyzeFoot(*si);
        EXPECT_TRUE(a && a->strides.size() == session->strides.size()) << name;
        return score(*a, *session);
      };
      const Scored inField = scored(calibrateUnitInField(seed));
      const Scored nominalGyro = scored(calibrateUnitInField(seed, false));
      std::printf(
          "[ figures ] %s, unit %llu, in-field calibration: RMSE %.2f cm, distance %+.3f %% (nominal gyro "
          "gain: %.2f cm, %+.3f %%)\n",
          name, static_cast<unsigned long long>(seed), 100 * inField.lengthRmseM, inField.distanceErrorPct,
          100 * nominalGyro.lengthRmseM, nominalGyro.distanceErrorPct);
      EXPECT_LE(inField.lengthRmseM, 0.01);
      EXPECT_LE(std::abs(inField.distanceErrorPct), 0.3);
      EXPECT_GT(std::abs(nominalGyro.distanceErrorPct), 0.5);
    }
  }
}

// The magnetometer steers the heading only as the site's field. Without its own calibration (hard and soft
// iron) its field carries the sensor's offset, which turns with the foot: the walk is navigated on the gyro
// alone, and says why. A calibrated one that a steel buckle, strapped on after the calibration, offsets fails
// the strength and dip checks at most stances: the walk is navigated again on the gyro alone, rather than
// steered by the few stances the buckle's field passed at by chance. Before (algorithm 0.4.2) the loop came out
// 16.9 % long with the uncalibrated magnetometer and 0.46 % with the buckle; on the gyro alone -0.007 %.
TEST(FootAnalysis, OnlyTheSitesFieldSteersTheHeading) {
  auto session = simulateScenario("loop", 5);
  ASSERT_TRUE(session);
  const Calibration cal = calibrateUnitInField(5);
  Calibration withoutMag = cal;
  withoutMag.mag.reset();
  auto calibrated = applyCalibration(session->recording, cal);
  auto uncalibratedMag = applyCalibration(session->recording, withoutMag);
  ASSERT_TRUE(calibrated && uncalibratedMag);
  EXPECT_TRUE(uncalibratedMag->magNominalOnly);
  EXPECT_FALSE(calibrated->magNominalOnly);
  Recording noMagnetometer = *calibrated;
  noMagnetometer.mag.clear();
  Recording buckled = *calibrated;
  for (Eigen::Vector3d& m : buckled.mag) m += Eigen::Vector3d(18, -12, 9);  // uT, fixed to the sensor
  auto hasWarning = [](const FootAnalysis& a, const std::string& text) {
    return std::any_of(a.warnings.begin(), a.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };

  auto gyroOnly = analyzeFoot(noMagnetometer);
  auto withField = analyzeFoot(*calibrated);
  auto nominal = analyzeFoot(*uncalibratedMag);
  auto disturbed = analyzeFoot(buckled);
  ASSERT_TRUE(gyroOnly && withField && nominal && disturbed);
  const Scored g = score(*gyroOnly, *session), f = score(*withField, *session), n = score(*nominal, *session),
               d = score(*disturbed, *session);
  std::printf(
      "[ figures ] loop, unit 5: distance %+.3f %% with the calibrated field (end %.3f %%), %+.3f %% on the gyro "
      "alone (end %.3f %%); with an uncalibrated magnetometer %+.3f %%, with a buckle's field %+.3f %%\n",
      f.distanceErrorPct, f.endErrorPct, g.distanceErrorPct, g.endErrorPct, n.distanceErrorPct, d.distanceErrorPct);
  EXPECT_TRUE(withField->navigation.headingFromMagnetometer);
  EXPECT_LE(std::abs(f.distanceErrorPct), 0.3);
  EXPECT_FALSE(nominal->navigation.headingFromMagnetometer);
  EXPECT_EQ(nominal->navigation.magUpdates, 0u);
  EXPECT_TRUE(hasWarning(*nominal, "the magnetometer has no calibration")) << nominal->warnings.size();
  EXPECT_FALSE(disturbed->navigation.headingFromMagnetometer);
  EXPECT_TRUE(hasWarning(*disturbed, "disturbed at most stances: heading from the gyro only"));
  // Both then are the gyro-only walk.
  EXPECT_NEAR(n.distanceErrorPct, g.distanceErrorPct, 1e-9);
  EXPECT_NEAR(d.distanceErrorPct, g.distanceErrorPct, 1e-9);
  EXPECT_LE(std::abs(g.distanceErrorPct), 0.3);
}

TEST(FootAnalysis, StairsAndInclinesClimbTheirHeight) {
  for (const char* name : {"stairs", "treadmill"}) {
    auto session = simulateScenario(name, 4);
    auto si = applyCalibration(session->recording, calibrateUnit(4));
    auto a = analyzeFoot(*si);
    ASSERT_TRUE(a) << a.error().describe();
    const double truth = session->strides.back().endPosition_m.z() - session->strides.front().startPosition_m.z();
    EXPECT_NEAR(a->summary.altitudeChange_m, truth, 0.05) << name;  // within 2 % of 2.5 m
  }
}

// A step back in the middle of a walk: tracked (the foot's path goes back by its length) and flagged, so
// that it is left out of the summary of walking strides.
TEST(FootAnalysis, AStepBackIsTrackedAndFlagged) {
  WalkSpec spec = straightWalkSpec(100, 16);
  spec.strides[8].length_m = -0.5;
  spec.strides[8].duration_s = 1.4;
  auto session = simulateWalkSession("backstep", spec, 12);
  ASSERT_TRUE(session);
  auto a = analyzeFoot(*applyCalibration(session->recording, calibrateUnit(12)));
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->strides.size(), session->strides.size());
  for (std::size_t i = 0; i < a->strides.size(); ++i) {
    EXPECT_NEAR(a->strides[i].length_m, session->strides[i].length_m, 0.02) << i;
    EXPECT_EQ(a->strides[i].flags.backward, i == 8) << i;
  }
  EXPECT_LT(a->strides[8].endPosition_m.x(), a->strides[8].startPosition_m.x() - 0.45);
  EXPECT_NEAR(a->summary.strideLength_m.mean, 1.27, 0.01);  // the step back is not a stride of walking
  EXPECT_EQ(flagNames(a->strides[8].flags), std::vector<std::string>{"backward"});
}

// Samples lost in a swing (a radio link's dropped packets) are integrated across, which misses the swing's
// acceleration in them: 50 ms lost put a walk-100 stride 1.5-2.7 cm off (80 ms: 5-13 cm) and it stayed in
// the summary. Over 30 ms between two samples of its swing, a stride is low quality, left out with a
// warning; 20 ms lost (25 ms between two samples at 200 Hz) cost it a millimetre and it stays. The other
// strides are as before.
TEST(FootAnalysis, AStrideThatLostSamplesInItsSwingIsLeftOut) {
  auto session = simulateScenario("walk-100", 21);
  ASSERT_TRUE(session);
  auto si = applyCalibration(session->recording, calibrateUnit(21));
  ASSERT_TRUE(si);
  const auto whole = analyzeFoot(*si);
  ASSERT_TRUE(whole);
  const StrideTruth& truth = session->strides[10];
  for (const int lost : {4, 10}) {  // 20 and 50 ms at 200 Hz, a third into the swing
    const double at = si->time_s.front() + truth.previousToeOff_s + 0.3 * (truth.heelStrike_s - truth.previousToeOff_s);
    auto a = analyzeFoot(test::withSamplesLost(*si, at, static_cast<std::size_t>(lost)));
    ASSERT_TRUE(a) << a.error().describe();
    ASSERT_EQ(a->strides.size(), whole->strides.size());
    const StrideResult& s = a->strides[10];
    std::cout << "[ figures ] " << 5 * lost << " ms lost in a swing: stride " << 100 * (s.length_m - truth.length_m)
              << " cm off\n";
    const bool left = lost > 5;
    EXPECT_EQ(s.holeInSwing, left) << lost;
    EXPECT_EQ(s.flags.lowQuality, left) << lost;
    EXPECT_EQ(a->summary.strideLength_m.n, whole->summary.strideLength_m.n - (left ? 1 : 0)) << lost;
    if (!left) {
      EXPECT_LT(std::abs(s.length_m - truth.length_m), 0.003);
    }
    EXPECT_EQ(std::any_of(a->warnings.begin(), a->warnings.end(),
                          [](const std::string& w) { return w.find("lost samples for over") != std::string::npos; }),
              left)
        << lost;
    for (std::size_t i = 0; i < a->strides.size(); ++i) {
      if (i != 10) {
        EXPECT_NEAR(a->strides[i].length_m, whole->strides[i].length_m, 0.002) << lost << " " << i;
      }
    }
  }
}

// A unit whose gyro range is too small for this walk's swings (the simulated foot turns at up to 509
// deg/s): at 500 deg/s every swing clips a little, at 300 deg/s badly. The strides are found and flagged
// saturated, left out of the summary with a warning; swings clipped beyond tracking are refused with the
// reason. Nothing is made up and nothing clipped reaches the summary.
TEST(FootAnalysis, SaturatedSwingsAreFlaggedNotTrusted) {
  auto session = simulateScenario("walk-100", 13);
  ASSERT_TRUE(session);
  auto withRange = [&](double degPerS) {
    ImuModel model = session->model;
    model.gyro.rangeRadps = degPerS * 3.14159265358979 / 180;
    const Recording raw = simulateImu(session->truth, model, session->site, 14);
    return analyzeFoot(*applyCalibration(raw, truthCalibration(model, session->site.fieldUt)));
  };
  auto clipped = withRange(500);
  ASSERT_TRUE(clipped) << clipped.error().describe();
  EXPECT_TRUE(std::all_of(clipped->strides.begin(), clipped->strides.end(),
                          [](const StrideResult& s) { return s.flags.saturated; }));
  EXPECT_EQ(clipped->summary.strides, 0u);
  EXPECT_TRUE(std::any_of(clipped->warnings.begin(), clipped->warnings.end(),
                          [](const std::string& w) { return w.find("saturated") != std::string::npos; }));
  auto beyond = withRange(300);
  ASSERT_FALSE(beyond);
  EXPECT_NE(beyond.error().message.find("saturated"), std::string::npos) << beyond.error().message;
  // The same walk within range (2000 deg/s): nothing flagged saturated.
  auto ok = withRange(2000);
  ASSERT_TRUE(ok);
  EXPECT_TRUE(
      std::none_of(ok->strides.begin(), ok->strides.end(), [](const StrideResult& s) { return s.flags.saturated; }));
  EXPECT_EQ(ok->summary.strides, 18u);
}

// A smooth peak whose top the quantisation repeats is no clip. walk-slow's swings peak at 2.4 rad/s, and in
// raw counts one swing's top sat at its 2303 counts for three samples: that stride was flagged saturated, out
// of the summary, with a warning that the walk needs a wider range. A real clip's signal climbs past its limit.
TEST(FootAnalysis, AQuantisedPeakIsNoClip) {
  Recording r;
  r.gyrUnit = Unit::Raw;
  r.nominalGain.gyr = 947.2;
  r.accUnit = Unit::Raw;
  r.nominalGain.acc = 400;
  const auto peakOf = [](double top, double clipAt) {
    std::vector<Eigen::Vector3d> gyr;
    for (int k = -40; k <= 40; ++k) {
      const double value = std::round(top * std::cos(k * 0.01));  // 0.4 s wide at 200 Hz: its top repeats
      gyr.emplace_back(std::min(value, clipAt), 0, 0);
    }
    return gyr;
  };
  const auto clippedAny = [&](const std::vector<Eigen::Vector3d>& gyr) {
    r.gyr = gyr;
    r.acc.assign(gyr.size(), Eigen::Vector3d(0, 0, 3923));
    r.time_s.resize(gyr.size());
    const std::vector<bool> c = clippedSamples(r);
    return std::count(c.begin(), c.end(), true);
  };
  EXPECT_EQ(clippedAny(peakOf(2303, 1e9)), 0);   // its top repeated, no clip
  EXPECT_GE(clippedAny(peakOf(2303, 2200)), 3);  // the same swing through a sensor whose range ends lower
  EXPECT_EQ(clippedAny(peakOf(49, 1e9)), 0);     // a quiet axis: 0.05 rad/s is no sensor's range
  EXPECT_EQ(clippedAny(peakOf(49, 45)), 0);

  auto session = simulateScenario("walk-slow", 4);
  ASSERT_TRUE(session);
  auto a = analyzeFoot(*toSi(session->recording));
  ASSERT_TRUE(a) << a.error().describe();
  EXPECT_TRUE(
      std::none_of(a->strides.begin(), a->strides.end(), [](const StrideResult& s) { return s.flags.saturated; }));
}

TEST(FootAnalysis, RefusesWhatIsNotWalking) {
  auto rest = simulateScenario("gyro-rest", 2);
  auto si = toSi(rest->recording);
  auto standing = analyzeFoot(*si);
  ASSERT_FALSE(standing);
  EXPECT_NE(standing.error().message.find("no walking"), std::string::npos) << standing.error().message;

  auto rotation = simulateScenario("mag-rotation", 2);
  auto moving = analyzeFoot(*toSi(rotation->recording));  // a sensor turned in the hand
  ASSERT_FALSE(moving);
  EXPECT_NE(moving.error().message.find("is the sensor on a foot?"), std::string::npos) << moving.error().message;

  Recording shortOne = *si;
  shortOne.time_s.resize(100);
  shortOne.acc.resize(100);
  shortOne.gyr.resize(100);
  shortOne.mag.resize(100);
  auto tooShort = analyzeFoot(shortOne);
  ASSERT_FALSE(tooShort);
  std::ostringstream expected;  // the duration to the hundredth
  expected << std::fixed << std::setprecision(2)
           << "the recording is too short to analyse: " << shortOne.time_s.back() - shortOne.time_s.front()
           << " s (at least 3 s)";
  EXPECT_EQ(tooShort.error().message, expected.str());
}

// A leg sensor opened as a foot: the simulated thigh at 90 steps/min is still for an instant at each
// reversal of its swing (3-8 % of the cycle), which had made 20 strides of 7 cm at a 47 % incline. The
// shank never stands still. Neither gives strides; the thigh's refusal names the placement.
TEST(FootAnalysis, RefusesALegSensor) {
  for (const double rate : {50.0, 100.0, 200.0, 1000.0}) {
    auto thigh = simulateScenario("thigh-walk-90", 3, rate);
    ASSERT_TRUE(thigh);
    auto a = analyzeFoot(*applyCalibration(thigh->recording, truthCalibration(thigh->model, thigh->site.fieldUt)));
    ASSERT_FALSE(a) << rate << " Hz: " << a->strides.size() << " strides";
    EXPECT_NE(a.error().message.find("on the thigh or the shank"), std::string::npos) << a.error().message;
  }
  for (const char* leg : {"thigh-walk-120", "shank-walk-90", "shank-walk-120"}) {
    auto session = simulateScenario(leg, 3);
    ASSERT_TRUE(session);
    EXPECT_FALSE(analyzeFoot(*toSi(session->recording))) << leg;
  }
  // The foot at the same pace and rates keeps its strides (20-27 % of its cycle still).
  for (const double rate : {50.0, 1000.0}) {
    auto foot = simulateScenario("walk-90", 3, rate);
    auto a = analyzeFoot(*applyCalibration(foot->recording, truthCalibration(foot->model, foot->site.fieldUt)));
    ASSERT_TRUE(a) << rate << " Hz: " << a.error().describe();
    EXPECT_EQ(a->strides.size(), 20u) << rate;
  }
}

// An accelerometer in the wrong units or badly calibrated: the foot stands still at every stance (the
// gyroscope says so) but the accelerometer does not read 1 g there. The error names the accelerometer,
// not the foot.
TEST(FootAnalysis, AnAccelerometerThatDoesNotReadOneGAtRestIsNamed) {
  auto session = simulateScenario("walk-100", 21);
  // Through the unit's true calibration: it reads 1 g at rest, and the factors below are the errors.
  auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
  ASSERT_TRUE(si);
  auto right = analyzeFoot(*si);
  ASSERT_TRUE(right);
  auto warned = [](const FootAnalysis& a) {
    return std::any_of(a.warnings.begin(), a.warnings.end(),
                       [](const std::string& w) { return w.find("calibrate the unit") != std::string::npos; });
  };
  EXPECT_FALSE(warned(*right));
  // A few per cent off: analysed, with a warning.
  for (const double gain : {1.04, 0.93}) {
    Recording off = *si;
    for (Eigen::Vector3d& f : off.acc) f *= gain;
    auto a = analyzeFoot(off);
    ASSERT_TRUE(a) << gain << ": " << a.error().describe();
    EXPECT_TRUE(warned(*a)) << gain;
  }
  for (const double gain : {1.35, 0.7, kStandardGravity}) {  // kStandardGravity: m/s^2 declared as g
    Recording wrong = *si;
    for (Eigen::Vector3d& f : wrong.acc) f *= gain;
    auto a = analyzeFoot(wrong);
    ASSERT_FALSE(a) << gain;
    double reads = 0;
    ASSERT_EQ(std::sscanf(a.error().message.c_str(), "the accelerometer reads %lf g", &reads), 1) << a.error().message;
    EXPECT_NEAR(reads, gain, 0.01 * gain) << a.error().message;
    EXPECT_NE(a.error().message.find("units or its calibration"), std::string::npos) << a.error().message;
  }
}

// A gyroscope in the wrong units: deg/s written as rad/s reads beyond any gyroscope's range (refused
// before anything is analysed, any placement), rad/s written as deg/s never turns like a foot.
TEST(FootAnalysis, AGyroscopeInTheWrongUnitsIsNamed) {
  auto session = simulateScenario("walk-100", 21);
  auto si = toSi(session->recording);
  ASSERT_TRUE(si);
  const double degree = std::numbers::pi / 180;
  Recording asRad = *si, asDeg = *si;
  for (Eigen::Vector3d& w : asRad.gyr) w /= degree;
  for (Eigen::Vector3d& w : asDeg.gyr) w *= degree;
  auto tooFast = analyzeFoot(asRad);
  ASSERT_FALSE(tooFast);
  EXPECT_NE(tooFast.error().message.find("beyond what any gyroscope measures"), std::string::npos)
      << tooFast.error().message;
  EXPECT_NE(tooFast.error().message.find("deg/s written as rad/s"), std::string::npos);
  for (const char* placement : {"shank_left", "thigh_right", "waist"}) {
    auto segment = analyzeSegmentPlacement(asRad, placement);
    ASSERT_FALSE(segment) << placement;
    EXPECT_NE(segment.error().message.find("beyond what any gyroscope measures"), std::string::npos)
        << placement << ": " << segment.error().message;
  }
  auto tooSlow = analyzeFoot(asDeg);
  ASSERT_FALSE(tooSlow);
  EXPECT_NE(tooSlow.error().message.find("rad/s written as deg/s"), std::string::npos) << tooSlow.error().message;
  // The accelerometer's columns in the gyroscope's: a gyroscope that never rests is named.
  Recording swapped = *si;
  std::swap(swapped.acc, swapped.gyr);
  auto neverStill = analyzeFoot(swapped);
  ASSERT_FALSE(neverStill);
  EXPECT_NE(neverStill.error().message.find("the gyroscope never reads under"), std::string::npos)
      << neverStill.error().message;
  // A recording that only stands still is not told its gyroscope is too slow.
  auto rest = analyzeFoot(*toSi(simulateScenario("gyro-rest", 2)->recording));
  ASSERT_FALSE(rest);
  EXPECT_EQ(rest.error().message.find("written as"), std::string::npos) << rest.error().message;
}

// Times in milliseconds or microseconds written as seconds: integrated, they made every swing a thousand
// times too long ("no valid stride ... is the sensor on a foot?"). Every placement names the timestamps.
TEST(FootAnalysis, TimesInTheWrongUnitsAreNamed) {
  auto si = toSi(simulateScenario("walk-100", 21, 100)->recording);
  ASSERT_TRUE(si);
  ASSERT_TRUE(analyzeFoot(*si));
  for (const double factor : {1e3, 1e6}) {
    Recording scaled = *si;
    for (double& t : scaled.time_s) t *= factor;
    for (const bool declared : {true, false}) {
      scaled.headerSampleRateHz = declared ? std::optional<double>(100) : std::nullopt;
      const std::string expected = declared ? "the header declares 100 Hz" : "gait analysis needs 10 Hz at least";
      auto foot = analyzeFoot(scaled);
      ASSERT_FALSE(foot) << factor;
      EXPECT_NE(foot.error().message.find(expected), std::string::npos) << foot.error().message;
      EXPECT_NE(foot.error().message.find("milliseconds or microseconds"), std::string::npos) << foot.error().message;
      for (const char* placement : {"shank_left", "thigh_right", "waist"}) {
        auto segment = analyzeSegmentPlacement(scaled, placement);
        ASSERT_FALSE(segment) << placement;
        EXPECT_NE(segment.error().message.find(expected), std::string::npos)
            << placement << ": " << segment.error().message;
      }
    }
  }
  // A declared rate the timestamps do not keep (half theirs): named, without the question of units.
  Recording slow = *si;
  slow.headerSampleRateHz = 50;
  auto a = analyzeFoot(slow);
  ASSERT_FALSE(a);
  EXPECT_NE(
      a.error().message.find(
          "the header declares 50 Hz but the timestamps are 0.01 s apart (100 Hz): is the header's sample rate right?"),
      std::string::npos)
      << a.error().message;
  EXPECT_EQ(a.error().message.find("milliseconds"), std::string::npos) << a.error().message;
  slow.headerSampleRateHz = 80;  // within the tolerance: analysed
  EXPECT_TRUE(analyzeFoot(slow));
}

TEST(FootAnalysis, SummaryLeavesOutFlaggedStrides) {
  auto session = simulateScenario("loop", 5);
  auto a = analyzeFoot(*applyCalibration(session->recording, calibrateUnit(5)));
  ASSERT_TRUE(a);
  std::size_t turns = 0;
  std::size_t used = 0;
  for (const StrideResult& s : a->strides) {
    turns += s.flags.turn ? 1 : 0;
    used += s.flags.any() ? 0 : 1;
  }
  EXPECT_GE(turns, 20u);  // 8 corners of three 30-degree strides
  EXPECT_EQ(a->summary.strides, used);
  EXPECT_TRUE(a->strides.front().flags.partial);
  EXPECT_TRUE(a->strides.back().flags.partial);
  EXPECT_NEAR(a->summary.strideLength_m.mean, 1.25, 0.01);  // the loop's straight strides
  // Speed is length over stride time: the first stride, with no heel strike before it, has neither
  // (its time from the start of the standing would have read 0.1 m/s).
  EXPECT_FALSE(a->strides.front().duration_s);
  EXPECT_FALSE(a->strides.front().speed_mps);
  for (const StrideResult& s : a->strides) {
    ASSERT_EQ(s.speed_mps.has_value(), s.duration_s.has_value()) << "stride " << s.index;
    if (s.speed_mps) {
      EXPECT_DOUBLE_EQ(*s.speed_mps, s.length_m / *s.duration_s) << "stride " << s.index;
    }
  }
}

// Real closed loops (../shared/data/xio-gait-tracking, MIT): start = end, on a level floor. x-io's own
// script ends 82 mm (0.33 %) and 421 mm (0.70 %) from the start. The horizontal closure beats both; in 3D
// the long walk does and the short one does not yet (0.53 %: 12 cm of height remain, 7 mm a stride).
// One of x-io's closed loops (the x-io layout: Time (s), Gyroscope X/Y/Z (deg/s), Accelerometer X/Y/Z (g))
// analysed with `settings`: its strides, its path length and where it ends (it starts at the origin).
struct LoopEnd {
  std::size_t strides = 0;
  double distance_m = 0;
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();
  double meanInclinePct = 0;  // the summary's strides'
};

static Result<LoopEnd> analyzeXioLoop(const char* file, const FootAnalysisSettings& settings = {}) {
  auto rec = parseRecordingCsv(test::xioAsPassoRecording(test::sharedData() / "xio-gait-tracking" / file), file);
  if (!rec) return tl::unexpected(rec.error());
  auto a = analyzeFoot(*toSi(*rec), settings);
  if (!a) return tl::unexpected(a.error());
  return LoopEnd{a->strides.size(), a->summary.distance_m, a->navigation.position_m.back(), a->summary.inclinePct.mean};
}

// The seed's gait-phase detector (the gyroscope's TH_FS / TH_HO state machine) in place of SHOE: every
// stride of the simulated walks, within a centimetre. It takes the last slow roll of the foot on its heel, and
// the first on its toes, as foot-flat (under TH_FS of rotation), where the sensor still moves at w x r: the
// walks came out 0.1-1.2 % short. The zero-velocity update now expects the horizontal part of that motion,
// the sensor rolling on the floor h below it (NavigationSettings::sensorHeightM): within 0.1 % (the sensor is
// 7 cm up, the default 6 cm). SHOE, whose accelerometer term refuses most of the rockers, stays the default.
TEST(FootAnalysis, TheSeedsGyroDetectorFindsTheSameStrides) {
  FootAnalysisSettings gyro;
  gyro.zeroVelocity.detector = StanceDetector::GyroThreshold;
  FootAnalysisSettings notRolling = gyro;
  notRolling.navigation.sensorHeightM = 0;
  for (const char* name : {"walk-90", "walk-120", "loop", "stairs"}) {
    auto session = simulateScenario(name, 21);
    ASSERT_TRUE(session) << name;
    auto si = applyCalibration(session->recording, calibrateUnit(21));
    ASSERT_TRUE(si);
    auto a = analyzeFoot(*si, gyro);
    ASSERT_TRUE(a) << name << ": " << a.error().describe();
    ASSERT_EQ(a->strides.size(), session->strides.size()) << name;
    const Scored s = score(*a, *session);
    auto still = analyzeFoot(*si, notRolling);
    ASSERT_TRUE(still);
    const Scored withoutRolling = score(*still, *session);
    std::cout << "[ figures ] gyro detector, " << name << ": stride length RMSE " << 100 * s.lengthRmseM
              << " cm, distance error " << s.distanceErrorPct << " % (" << withoutRolling.distanceErrorPct
              << " % expecting no motion at stance), heel strike MAE " << 1000 * s.heelStrikeMaeS << " ms\n";
    EXPECT_LE(s.lengthRmseM, 0.01) << name;
    EXPECT_LE(std::abs(s.distanceErrorPct), 0.15) << name;
    EXPECT_LT(withoutRolling.distanceErrorPct, -0.09) << name;  // short, each of them
    EXPECT_LE(s.heelStrikeMaeS, 0.015) << name;
  }
  PASSO_REQUIRE_FILE(test::sharedData() / "xio-gait-tracking" / "short_walk.csv");
  for (const char* file : {"short_walk.csv", "long_walk.csv"}) {
    auto loop = analyzeXioLoop(file, gyro);
    ASSERT_TRUE(loop) << file << ": " << loop.error().describe();
    const double distance = loop->distance_m;
    std::cout << "[ figures ] gyro detector, " << file << ": " << loop->strides << " strides, " << distance
              << " m, end point " << 100 * loop->end_m.norm() / distance << " %, horizontal "
              << 100 * loop->end_m.head<2>().norm() / distance << " %\n";
    EXPECT_LT(100 * loop->end_m.norm() / distance, 0.8) << file;
  }
}

TEST(FootAnalysis, XioLoopsClose) {
  PASSO_REQUIRE_FILE(test::sharedData() / "xio-gait-tracking" / "short_walk.csv");
  struct Case {
    const char* file;
    double horizontalPct;
    double totalPct;
  };
  // The height from the vertical velocity residual alone and no vertical update in the loading response
  // (navigation_filter.cpp): 1.36 % and 1.03 % before, the loops climbing 19 and 16 mm a stride. The stance's
  // rolling expected (NavigationSettings::sensorHeightM): long 0.48 -> 0.41 %, short 0.52 -> 0.50 %. A standing
  // foot held where it stands (AStandingFootStaysWhereItStands): long 0.41 -> 0.60 %, short 0.50 -> 0.53 %; the
  // long loop's 0.41 % had been its foot sinking 17 cm in the 14 s it stands at the end, to near the start's height.
  for (const Case& c : {Case{"short_walk.csv", 0.25, 0.6}, Case{"long_walk.csv", 0.5, 0.65}}) {
    auto loop = analyzeXioLoop(c.file);
    ASSERT_TRUE(loop) << loop.error().describe();
    const Eigen::Vector3d end = loop->end_m;
    const double distance = loop->distance_m;
    std::cout << "[ figures ] " << c.file << ": " << loop->strides << " strides, " << distance << " m, end point "
              << 1000 * end.norm() << " mm (" << 100 * end.norm() / distance << " %), horizontal "
              << 1000 * end.head<2>().norm() << " mm (" << 100 * end.head<2>().norm() / distance << " %)\n";
    EXPECT_LT(100 * end.head<2>().norm() / distance, c.horizontalPct) << c.file;
    EXPECT_LT(100 * end.norm() / distance, c.totalPct) << c.file;
    // A level floor reads level: the summary's incline was 1.2 % on the short walk.
    std::cout << "[ figures ] " << c.file << ": mean incline " << loop->meanInclinePct << " %\n";
    EXPECT_LT(std::abs(loop->meanInclinePct), 0.5) << c.file;
  }
}

}  // namespace passo

namespace passo {

// A real walk with an unknown mounting: x-io's short loop as if its sensor had been strapped on at another
// orientation (every sample's accelerometer and gyro turned by one rotation: the sensor rotated on the shoe
// about its own centre). Nothing in the analysis reads an axis of the sensor as the foot's (the foot frame
// comes from gravity and the swings; the stance detector and the filter are rotation invariant), so the
// strides, their events and angles and the loop's closure are the same to rounding: a per-axis step (a
// threshold on one axis, a mounting assumed) would show here.
TEST(FootAnalysis, AnotherMountingOfARealWalkGivesTheSameGait) {
  PASSO_REQUIRE_FILE(test::sharedData() / "xio-gait-tracking" / "short_walk.csv");
  const char* file = "short_walk.csv";
  auto rec = parseRecordingCsv(test::xioAsPassoRecording(test::sharedData() / "xio-gait-tracking" / file), file);
  ASSERT_TRUE(rec);
  auto si = toSi(*rec);
  ASSERT_TRUE(si);
  auto asMounted = analyzeFoot(*si);
  ASSERT_TRUE(asMounted);
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, -2, 0.5), Eigen::Vector3d(1, 0, 0)}) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(2.0, axis.normalized()).toRotationMatrix();
    Recording other = *si;
    for (Eigen::Vector3d& f : other.acc) f = turn * f;
    for (Eigen::Vector3d& w : other.gyr) w = turn * w;
    auto a = analyzeFoot(other);
    ASSERT_TRUE(a) << a.error().describe();
    ASSERT_EQ(a->strides.size(), asMounted->strides.size());
    double worstLength = 0, worstHeelStrike = 0, worstStrike = 0;
    for (std::size_t i = 0; i < a->strides.size(); ++i) {
      const StrideResult& s = a->strides[i];
      const StrideResult& t = asMounted->strides[i];
      worstLength = std::max(worstLength, std::abs(s.length_m - t.length_m));
      if (s.heelStrike_s && t.heelStrike_s) {
        worstHeelStrike = std::max(worstHeelStrike, std::abs(*s.heelStrike_s - *t.heelStrike_s));
      }
      if (s.footStrikeAngleDeg && t.footStrikeAngleDeg) {
        worstStrike = std::max(worstStrike, std::abs(*s.footStrikeAngleDeg - *t.footStrikeAngleDeg));
      }
    }
    const double closure = a->navigation.position_m.back().norm(),
                 before = asMounted->navigation.position_m.back().norm();
    std::printf(
        "[ figures ] x-io short walk turned 2 rad about (%.1f, %.1f, %.1f): strides %zu, worst length change %.2g mm, "
        "heel strike %.2g ms, foot-strike angle %.2g deg; end point %.4f mm (%.4f as mounted)\n",
        axis.x(), axis.y(), axis.z(), a->strides.size(), 1000 * worstLength, 1000 * worstHeelStrike, worstStrike,
        1000 * closure, 1000 * before);
    EXPECT_LT(worstLength, 1e-5);
    EXPECT_LT(worstHeelStrike, 1e-6);
    EXPECT_LT(worstStrike, 1e-3);
    EXPECT_NEAR(closure, before, 1e-4);
  }
}

// A long analysis can be cancelled from another thread: it stops with "cancelled", not a partial result.
TEST(FootAnalysis, CanBeCancelled) {
  auto session = simulateScenario("walk-100", 3);
  auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
  std::atomic<bool> cancel{true};
  FootAnalysisSettings settings;
  settings.navigation.cancel = &cancel;
  auto cancelled = analyzeFoot(*si, settings);
  ASSERT_FALSE(cancelled);
  EXPECT_EQ(cancelled.error().message, "cancelled");
  cancel = false;
  EXPECT_TRUE(analyzeFoot(*si, settings));
}

}  // namespace passo

namespace passo {

// The sensor may sit anywhere on the shoe at any orientation: on the instep, on the outer side, on the
// heel counter, upside down, or skewed. The foot frame comes from gravity at stance and the swing's own
// rotation axis, so strides, events and the sagittal angles must not depend on the mounting.
TEST(FootAnalysis, AnyMountingGivesTheSameGait) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  const double deg = std::numbers::pi / 180;
  struct Mounting {
    const char* name;
    Eigen::Quaterniond sensorToFoot;
    Vector3d fromHeel_m;
  };
  const std::vector<Mounting> mountings{
      {"instep",
       Eigen::Quaterniond(AngleAxisd(90 * deg, Vector3d::UnitZ()) * AngleAxisd(-15 * deg, Vector3d::UnitY())),
       {0.13, 0.0, 0.07}},
      {"lateral", Eigen::Quaterniond(AngleAxisd(-90 * deg, Vector3d::UnitX())), {0.10, -0.045, 0.04}},
      {"heel",
       Eigen::Quaterniond(AngleAxisd(180 * deg, Vector3d::UnitZ()) * AngleAxisd(80 * deg, Vector3d::UnitY())),
       {-0.01, 0.0, 0.06}},
      {"upside down", Eigen::Quaterniond(AngleAxisd(180 * deg, Vector3d::UnitX())), {0.13, 0.0, 0.07}},
      {"skewed", Eigen::Quaterniond(AngleAxisd(2.0, Vector3d(1, -2, 0.5).normalized())), {0.12, 0.02, 0.06}},
  };
  for (const Mounting& m : mountings) {
    WalkSpec spec = straightWalkSpec(110, 12);
    spec.sensorToFoot = m.sensorToFoot;
    spec.sensorFromHeel_m = m.fromHeel_m;
    auto session = simulateWalkSession("walk-110", spec, 33);
    ASSERT_TRUE(session) << session.error().describe();
    auto si = applyCalibration(session->recording, calibrateUnit(33));
    ASSERT_TRUE(si);
    auto a = analyzeFoot(*si);
    ASSERT_TRUE(a) << m.name << ": " << a.error().describe();
    ASSERT_EQ(a->strides.size(), session->strides.size()) << m.name;
    const Scored s = score(*a, *session);
    double strike = 0, toeOff = 0;
    int n = 0;
    for (const StrideResult& r : a->strides) {
      if (!r.footStrikeAngleDeg || !r.toeOffAngleDeg || r.flags.partial) continue;
      strike += *r.footStrikeAngleDeg;
      toeOff += *r.toeOffAngleDeg;
      ++n;
    }
    strike /= n;
    toeOff /= n;
    std::cout << "[ figures ] mounting " << m.name << ": stride length RMSE " << 100 * s.lengthRmseM
              << " cm, heel strike MAE " << 1000 * s.heelStrikeMaeS << " ms, foot strike " << strike << " deg, toe-off "
              << toeOff << " deg\n";
    EXPECT_LE(s.lengthRmseM, 0.005) << m.name;
    EXPECT_LE(s.heelStrikeMaeS, 0.015) << m.name;
    EXPECT_NEAR(strike, spec.heelStrikePitchDeg, 1.0) << m.name;
    EXPECT_NEAR(toeOff, spec.toeOffPitchDeg, 1.5) << m.name;
  }
}

// Recording started with the patient already walking: the first samples are a swing, and the alignment
// (gravity) only holds from the first stance. Each stride after it is measured as if the recording had
// started standing.
TEST(FootAnalysis, ARecordingStartedMidStrideAlignsOnItsFirstStance) {
  auto session = simulateScenario("walk-100", 21);
  ASSERT_TRUE(session);
  auto full = applyCalibration(session->recording, calibrateUnit(21));
  ASSERT_TRUE(full);
  // Cut in the middle of the third stride's swing (truth: toe-off to heel strike).
  const double cut = 0.5 * (session->strides[1].toeOff_s + session->strides[2].heelStrike_s);
  const auto first =
      static_cast<std::size_t>(std::lower_bound(full->time_s.begin(), full->time_s.end(), cut) - full->time_s.begin());
  Recording si = *full;
  auto drop = [first](auto& v) {
    if (!v.empty()) v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(first));
  };
  drop(si.time_s);
  drop(si.acc);
  drop(si.gyr);
  drop(si.mag);
  drop(si.clipped);
  auto a = analyzeFoot(si);
  ASSERT_TRUE(a) << a.error().describe();
  // Every later stride found, by its heel strike (the analysis's times start at the first sample).
  const double t0 = si.time_s.front();
  double sq = 0;
  int matched = 0;
  for (std::size_t i = 3; i < session->strides.size(); ++i) {
    for (const StrideResult& r : a->strides) {
      if (r.heelStrike_s && std::abs(*r.heelStrike_s + t0 - session->strides[i].heelStrike_s) < 0.05) {
        sq += std::pow(r.length_m - session->strides[i].length_m, 2);
        ++matched;
      }
    }
  }
  const double rmse = std::sqrt(sq / matched);
  std::cout << "[ figures ] started mid-swing: " << matched << " strides, length RMSE " << 100 * rmse << " cm\n";
  EXPECT_EQ(matched, static_cast<int>(session->strides.size()) - 3);
  // 0.06 cm; 1 cm, with a stride out of the summary, when the swing's attitude was carried into the first
  // stance (and 5-20 cm per stride cut just after a toe-off).
  EXPECT_LE(rmse, 0.003);
  EXPECT_EQ(a->summary.strides, session->strides.size() - 5);  // the partial first and last left out
}

// Samples lost in a swing (a 0.2 s gap): the stride across it is unmeasurable and flagged; the attitude,
// unknown after the gap, is aligned again on gravity at the next stance, so the strides after it are
// measured as before (they carried the swing's lost rotation: 4-14 cm off, one of them in the summary).
TEST(FootAnalysis, AGapInASwingCostsOnlyThatStride) {
  auto session = simulateScenario("walk-100", 21);
  ASSERT_TRUE(session);
  auto full = applyCalibration(session->recording, calibrateUnit(21));
  ASSERT_TRUE(full);
  const StrideTruth& cut = session->strides[8];  // its swing: toe-off of the previous stance to its heel strike
  const double from = cut.heelStrike_s - 0.35, to = from + 0.2;
  Recording si = *full;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < full->size(); ++i) {
    if (full->time_s[i] >= from && full->time_s[i] < to) continue;
    si.time_s[kept] = full->time_s[i];
    si.acc[kept] = full->acc[i];
    si.gyr[kept] = full->gyr[i];
    if (!si.mag.empty()) si.mag[kept] = full->mag[i];
    ++kept;
  }
  for (auto* v : {&si.acc, &si.gyr}) v->resize(kept);
  si.time_s.resize(kept);
  if (!si.mag.empty()) si.mag.resize(kept);
  si.clipped.clear();
  auto a = analyzeFoot(si);
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->strides.size(), session->strides.size());
  double worst = 0;
  for (std::size_t i = 1; i + 1 < a->strides.size(); ++i) {
    const bool acrossGap = i == 8;
    EXPECT_EQ(a->strides[i].flags.lowQuality, acrossGap) << i;
    if (!acrossGap) worst = std::max(worst, std::abs(a->strides[i].length_m - session->strides[i].length_m));
  }
  std::cout << "[ figures ] a 0.2 s gap in a swing: worst other stride " << 100 * worst << " cm; distance "
            << a->summary.distance_m << " m for " << session->distance_m << " m (" << a->summary.distanceAcrossGaps_m
            << " m across the gap; measured, that stride was " << a->strides[8].length_m << " m)\n";
  EXPECT_LT(worst, 0.005);
  EXPECT_NEAR(a->summary.strideLength_m.mean, 1.27, 0.003);
  // The distance walked counts the stride across the gap at the walk's mean speed, and says so.
  EXPECT_NEAR(a->summary.distance_m, session->distance_m, 0.02);
  EXPECT_NEAR(a->summary.distanceAcrossGaps_m, 1.27, 0.03);
  EXPECT_TRUE(std::any_of(a->warnings.begin(), a->warnings.end(),
                          [](const std::string& w) { return w.find("mean speed") != std::string::npos; }));
}

// How far the foot's position moves within its stances of at least `minS` after the first stride (the
// standing before the walk is where the filter aligns), once it stands: the largest distance from where it
// was half a second into the stance (the landing and its updates are over by then), in 3D and in height.
struct StandingMotion {
  std::size_t stances = 0;
  double worst_m = 0, worstHeight_m = 0;
};

StandingMotion motionWhileStanding(const FootAnalysis& a, double minS) {
  StandingMotion m;
  const std::vector<Stance> stances = stancesOf(a.stationary);
  const auto& p = a.navigation.position_m;
  const auto& t = a.navigation.time_s;
  for (std::size_t i = 1; i < stances.size(); ++i) {
    const Stance& s = stances[i];
    if (t[s.last] - t[s.first] < minS) continue;
    ++m.stances;
    std::size_t from = s.first;
    while (t[from] < t[s.first] + 0.5) ++from;
    for (std::size_t k = from; k <= s.last; ++k) {
      m.worst_m = std::max(m.worst_m, (p[k] - p[from]).norm());
      m.worstHeight_m = std::max(m.worstHeight_m, std::abs(p[k].z() - p[from].z()));
    }
  }
  return m;
}

// `once` twice, end to end.
Recording twice(const Recording& once) {
  Recording out = once;
  const double offset = once.time_s.back() + 1 / once.sampleRateHz();
  for (std::size_t i = 0; i < once.size(); ++i) {
    out.time_s.push_back(once.time_s[i] + offset);
    out.acc.push_back(once.acc[i]);
    out.gyr.push_back(once.gyr[i]);
    if (once.hasMag()) out.mag.push_back(once.mag[i]);
  }
  out.clipped.clear();
  return out;
}

// Standing still in the middle of a walk: a walk, 6 s standing, the same walk again (the recording of
// walk-100 twice end to end: the foot stands at the end of the first as at the start of the second).
// Every stride of both is found and measured; the strides into and out of the stand are partial.
TEST(FootAnalysis, StandingStillMidWalk) {
  auto session = simulateScenario("walk-100", 21);
  ASSERT_TRUE(session);
  auto once = applyCalibration(session->recording, calibrateUnit(21));
  ASSERT_TRUE(once);
  auto a = analyzeFoot(twice(*once));
  ASSERT_TRUE(a) << a.error().describe();
  ASSERT_EQ(a->strides.size(), 2 * session->strides.size());
  double worst = 0;
  for (std::size_t i = 0; i < a->strides.size(); ++i) {
    const double truth = session->strides[i % session->strides.size()].length_m;
    worst = std::max(worst, std::abs(a->strides[i].length_m - truth));
  }
  std::cout << "[ figures ] standing 6 s mid-walk: " << a->strides.size() << " strides, worst length error "
            << 100 * worst << " cm\n";
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(a->summary.strideLength_m.mean, 1.27, 0.003);
  EXPECT_NEAR(a->summary.distance_m, 2 * session->distance_m, 0.003 * 2 * session->distance_m);
  EXPECT_TRUE(a->strides[session->strides.size() - 1].flags.partial);  // into the stand
  // Where it stands, it stays (AStandingFootStaysWhereItStands): 26 mm sideways with the heading updates'
  // optimal gain, 14 mm on the gyro alone.
  const StandingMotion stand = motionWhileStanding(*a, 2.0);
  std::printf("[ figures ] standing 6 s mid-walk: the foot moves %.2f mm (%.2f mm in height)\n", 1000 * stand.worst_m,
              1000 * stand.worstHeight_m);
  EXPECT_EQ(stand.stances, 2u);  // the pause, and the walk's end
  EXPECT_LT(stand.worst_m, 0.002);
}

// A foot that stands still stays where it stands. The zero-angular-rate update, which learns the gyro's
// bias once the foot has been quiet for half a second, must not move it: through the model's correlation
// of that bias with the whole walk's drift it did, sample after sample with the foot's tiny turns
// (x-io's long loop: 17 cm down and 8 cm sideways in the 14 s standing at its end, and back up 5 cm), and so
// did the magnetometer's heading updates (the simulated pause of StandingStillMidWalk: 26 mm). A pause carried
// that into the next stride (and every stance its heading update's: SimulatedWalk's strides).
TEST(FootAnalysis, AStandingFootStaysWhereItStands) {
  PASSO_REQUIRE_FILE(test::sharedData() / "xio-gait-tracking" / "long_walk.csv");
  for (const char* file : {"short_walk.csv", "long_walk.csv"}) {
    auto rec = parseRecordingCsv(test::xioAsPassoRecording(test::sharedData() / "xio-gait-tracking" / file), file);
    ASSERT_TRUE(rec);
    auto a = analyzeFoot(*toSi(*rec));
    ASSERT_TRUE(a) << a.error().describe();
    const StandingMotion m = motionWhileStanding(*a, 2.0);
    std::printf("[ figures ] x-io %s, standing at its end: the foot moves %.2f mm (%.2f mm in height)\n", file,
                1000 * m.worst_m, 1000 * m.worstHeight_m);
    EXPECT_EQ(m.stances, 1u) << file;
    // What is left is the rolling the update expects of the foot's own turns: it turns at up to 4 deg/s in
    // the recordings' last seconds.
    EXPECT_LT(m.worst_m, 0.015) << file;
    EXPECT_LT(m.worstHeight_m, 0.005) << file;
  }
}

}  // namespace passo
