// Orientation filters against the simulator's true orientation: free rotation of a unit through its own
// exact calibration, with and without a magnetic disturbance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "estimation/calibration.h"
#include "estimation/calibration_sessions.h"
#include "estimation/imu_simulator.h"
#include "estimation/orientation_filter.h"
#include "estimation/simulation_scenarios.h"

namespace passo {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

Recording calibrated(const std::vector<MotionSample>& motion, const SiteField& site, std::uint64_t seed) {
  const ImuModel model = randomImuModel(seed);
  const Calibration c = truthCalibration(model, site.fieldUt);
  return *applyCalibration(simulateImu(motion, model, site, seed + 1), c);
}

// RMS angle between estimate and truth (both sensor to ENU).
double rmsErrorDeg(const OrientationEstimate& e, const std::vector<MotionSample>& truth) {
  double sq = 0;
  for (std::size_t k = 0; k < truth.size(); ++k)
    sq += std::pow(e.sensorToNav[k].angularDistance(truth[k].sensorToNav), 2);
  return std::sqrt(sq / static_cast<double>(truth.size())) * kDeg;
}

}  // namespace

TEST(OrientationFilter, BothFiltersTrackAFreeRotation) {
  const SiteField site;
  MotionScript script;
  script.hold(1);
  std::mt19937_64 rng(3);
  while (script.duration_s() < 60) {
    script.rotateTo(randomOrientation(rng), 2.5);
    script.hold(0.5);
  }
  const auto motion = script.sample(200, site.gravityMps2);
  const Recording si = calibrated(motion, site, 3);
  for (const auto method : {OrientationMethod::Complementary, OrientationMethod::Ekf}) {
    auto e = estimateOrientation(si, method);
    ASSERT_TRUE(e) << e.error().describe();
    EXPECT_TRUE(e->headingFromMagnetometer);
    const double rms = rmsErrorDeg(*e, motion);
    std::cout << "[ figures ] " << (method == OrientationMethod::Ekf ? "EKF" : "complementary")
              << ": orientation RMS error " << rms << " deg over 60 s of rotation\n";
    EXPECT_LT(rms, method == OrientationMethod::Ekf ? 1.0 : 2.0);
  }
}

TEST(OrientationFilter, RejectsAMagneticDisturbance) {
  // Walking past a ferrous object: the EKF must refuse the disturbed field, not turn with it.
  SiteField site;
  const WalkTruth walk = simulateWalk(straightWalkSpec(100, 20), 200, site.gravityMps2);
  MagneticDisturbance d;
  d.position_m = walk.strides[10].endPosition_m + Eigen::Vector3d(0, 0.5, 0);
  d.field_uT = Eigen::Vector3d(25, -20, 10);
  d.radius_m = 1.0;
  site.disturbances.push_back(d);
  const Recording si = calibrated(walk.motion, site, 5);
  OrientationSettings trusting;
  trusting.magStrengthTolerance = 10;  // a filter without the check, for comparison
  trusting.magDipToleranceDeg = 90;
  auto checked = estimateOrientation(si, OrientationMethod::Ekf);
  auto naive = estimateOrientation(si, OrientationMethod::Ekf, trusting);
  ASSERT_TRUE(checked && naive);
  EXPECT_GT(checked->magRejected, 100u);
  const double withCheck = rmsErrorDeg(*checked, walk.motion);
  const double without = rmsErrorDeg(*naive, walk.motion);
  std::cout << "[ figures ] walking past a disturbance: orientation RMS " << withCheck << " deg with the field check, "
            << without << " deg without\n";
  EXPECT_LT(withCheck, 0.7 * without);
}

}  // namespace passo
