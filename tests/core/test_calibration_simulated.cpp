// Calibration against known simulated truth: a random MEMS unit (randomImuModel), calibration sessions as
// performed by hand (calibration_sessions.h), and independent check poses never used by the calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/SVD>

#include "estimation/accel_calibration.h"
#include "estimation/calibration_comparison.h"
#include "estimation/calibration_sessions.h"
#include "estimation/gyro_calibration.h"
#include "estimation/imu_simulator.h"
#include "estimation/mag_calibration.h"
#include "simulated_unit.h"

namespace passo {

namespace {

constexpr double kRate = 200;
constexpr double kDeg = 180 / std::numbers::pi;
const SiteField kSite{};

struct Session {
  std::vector<MotionSample> truth;
  Recording raw;
};

Session simulate(const MotionScript& script, const ImuModel& model, std::uint64_t seed) {
  Session s;
  s.truth = script.sample(kRate, kSite.gravityMps2);
  s.raw = simulateImu(s.truth, model, kSite, seed);
  return s;
}

// RMS of |f| - g over the check poses' means, with a calibration.
double checkNormErrorRms(const AccelCalibration& cal, const Session& check) {
  const auto poses = findStaticSegments(check.raw);
  double sum = 0;
  for (const Segment& p : poses)
    sum += std::pow(applyAccel(cal, segmentMean(check.raw.acc, p)).norm() - kSite.gravityMps2, 2);
  return std::sqrt(sum / static_cast<double>(poses.size()));
}

// The rotation from the body frame to a calibrated accelerometer's frame (Wahba's problem, SVD): the frame
// its upper-triangular convention fixes, found from check poses' calibrated and true specific forces.
Eigen::Matrix3d accelerometerFrame(const AccelCalibration& cal, const Session& check) {
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  for (const Segment& p : findStaticSegments(check.raw)) {
    b += applyAccel(cal, segmentMean(check.raw.acc, p)) *
         check.truth[(p.begin + p.end) / 2].specificForce_mps2.transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant();
  return svd.matrixU() * d * svd.matrixV().transpose();
}

// RMS error of a calibrated gyro's rates, relative to the rates, over a free rotation: against the true
// rates in the accelerometer's frame, the frame the navigation integrates both in.
double gyroRateError(const AccelCalibration& accel, const GyroCalibration& gyro, const ImuModel& model,
                     std::uint64_t seed) {
  const Eigen::Matrix3d frame = accelerometerFrame(accel, simulate(checkPosesScript(seed), model, 500 + seed));
  const Session check = simulate(magRotationScript(seed + 50, 20), model, 400 + seed);
  double errSq = 0;
  double rateSq = 0;
  for (std::size_t i = 0; i < check.raw.size(); ++i) {
    const Eigen::Vector3d w = applyGyro(gyro, check.raw.gyr[i], applyAccel(accel, check.raw.acc[i]));
    errSq += (w - frame * check.truth[i].angularRate_radps).squaredNorm();
    rateSq += check.truth[i].angularRate_radps.squaredNorm();
  }
  return std::sqrt(errSq / rateSq);
}

}  // namespace

// The simulator's own consistency: integrating its angular rate gives back its orientation, and its
// specific force is gravity rotated into the sensor frame.
TEST(Simulator, MotionIsKinematicallyConsistent) {
  const auto motion = magRotationScript(7, 20).sample(kRate, 9.81);
  Eigen::Quaterniond q = motion.front().sensorToNav;
  double worst = 0;
  for (std::size_t k = 1; k < motion.size(); ++k) {
    // Minimum-jerk rotation about a fixed axis: the midpoint rate integrates it to second order.
    const Eigen::Vector3d w = 0.5 * (motion[k - 1].angularRate_radps + motion[k].angularRate_radps) / kRate;
    if (w.norm() > 0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
    worst = std::max(worst, q.angularDistance(motion[k].sensorToNav));
    const Eigen::Vector3d f = motion[k].sensorToNav.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    ASSERT_LT((f - motion[k].specificForce_mps2).norm(), 1e-12);
  }
  EXPECT_LT(worst * kDeg, 0.01);  // after 20 s of rotation, 4000 steps
}

TEST(Simulator, SameSeedSameSession) {
  const ImuModel model = randomImuModel(3);
  const auto a = simulate(freeHandScript(5), model, 11);
  const auto b = simulate(freeHandScript(5), model, 11);
  EXPECT_EQ(a.raw.acc, b.raw.acc);
  EXPECT_EQ(a.raw.gyr, b.raw.gyr);
  EXPECT_NE(simulate(freeHandScript(5), model, 12).raw.acc, a.raw.acc);
}

TEST(AccelCalibrationSim, SixPositionFindsTheFacesAndIsExactOnAJig) {
  for (std::uint64_t unit : {1u, 2u, 3u}) {
    const ImuModel model = randomImuModel(unit);
    const Session check = simulate(checkPosesScript(unit), model, 200 + unit);
    // On a jig (faces exactly along gravity) the seed's equations are exact: only noise remains.
    const Session jig = simulate(sixPositionScript(unit, true, 0.0), model, 100 + unit);
    auto exact = calibrateAccelerometer(jig.raw);
    ASSERT_TRUE(exact) << exact.error().describe();
    EXPECT_EQ(exact->calibration.method, "six-position");
    ASSERT_EQ(exact->poses.size(), 9u);  // six faces + three holds after the turns
    for (const PoseReport& p : exact->poses) EXPECT_GE(p.face, 0);
    const ScaleAndMisalignment truth = splitGain(model.accel.gain);
    EXPECT_LT((exact->split.scale - truth.scale).cwiseQuotient(truth.scale).cwiseAbs().maxCoeff(), 2e-4);
    EXPECT_LT((exact->calibration.gain - model.accel.gain).norm() / model.accel.gain.norm(), 2e-4);
    EXPECT_LT(checkNormErrorRms(exact->calibration, check), 0.005);

    // Placed by hand, 3 degrees off each face: the method's own limit (it takes each face as exact).
    const Session hand = simulate(sixPositionScript(unit, true, 3.0), model, 100 + unit);
    auto placed = calibrateAccelerometer(hand.raw);
    ASSERT_TRUE(placed);
    const double error = checkNormErrorRms(placed->calibration, check);
    std::cout << "[ figures ] six-position unit " << unit << ": check |f| error RMS "
              << checkNormErrorRms(exact->calibration, check) << " m/s^2 on a jig, " << error
              << " m/s^2 placed by hand (3 deg)\n";
    EXPECT_LT(error, 0.15);
  }
}

TEST(AccelCalibrationSim, FreeHandFrom18PosesIsWithin5mmps2) {
  double worst = 0;
  for (std::uint64_t unit : {4u, 5u, 6u}) {
    const ImuModel model = randomImuModel(unit);
    const Session session = simulate(freeHandScript(unit, 18), model, 100 + unit);
    auto result = calibrateAccelerometer(session.raw);
    ASSERT_TRUE(result) << result.error().describe();
    EXPECT_EQ(result->calibration.method, "free-hand");
    EXPECT_EQ(result->poses.size(), 18u);
    const Session check = simulate(checkPosesScript(unit), model, 200 + unit);
    const double error = checkNormErrorRms(result->calibration, check);
    worst = std::max(worst, error);
    // The seed's flip method on the same unit, from its own six-face session, for comparison.
    auto flips = calibrateAccelerometer(simulate(sixPositionScript(unit, false), model, 300 + unit).raw);
    ASSERT_TRUE(flips);
    const double seed = checkNormErrorRms(flips->calibration, check);
    std::cout << "[ figures ] free-hand unit " << unit << ": check |f| error RMS " << error
              << " m/s^2 (the seed's flip method: " << seed << ")\n";
    EXPECT_LE(error, seed);
  }
  EXPECT_LE(worst, 0.005);
}

TEST(AccelCalibrationSim, TooFewPosesSaysWhatIsMissing) {
  const ImuModel model = randomImuModel(8);
  MotionScript script(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()));
  script.hold(4).rotateTo(Eigen::Quaterniond::Identity(), 2).hold(4);  // +x and +z only
  auto result = calibrateAccelerometer(simulate(script, model, 1).raw);
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("no pose with the -x, +y, -y, -z axis along gravity"), std::string::npos)
      << result.error().message;
  EXPECT_NE(result.error().message.find("found 2 static poses"), std::string::npos) << result.error().message;
}

TEST(GyroCalibrationSim, TurnsGiveRatesWithinOnePercent) {
  for (std::uint64_t unit : {1u, 2u}) {
    const ImuModel model = randomImuModel(unit);
    const Session session = simulate(sixPositionScript(unit, true), model, 100 + unit);
    auto accel = calibrateAccelerometer(session.raw);
    ASSERT_TRUE(accel);
    auto gyro = calibrateGyroscope(session.raw, accel->calibration);
    ASSERT_TRUE(gyro) << gyro.error().describe();
    EXPECT_EQ(gyro->calibration.method, "rotations");
    ASSERT_EQ(gyro->turns.size(), 3u);
    // Six faces fix the accelerometer's directions less well than free-hand poses: the flips disagree with
    // the gyro by more than kFlipAgreementDeg after any rotation, so it is not applied.
    EXPECT_FALSE(gyro->alignmentDeg);
    // Checked on motion the calibration never saw: a free rotation.
    const double relative = gyroRateError(accel->calibration, gyro->calibration, model, unit);
    std::cout << "[ figures ] gyro unit " << unit << ": rate error " << 100 * relative << " % RMS\n";
    EXPECT_LT(relative, 0.01);
  }
}

// The gyro turned onto the accelerometer's axes by the flips between still poses. The accelerometer from a
// free-hand session (its own frame by convention), the gyro from the flips and turns: unaligned, the two
// frames are about a degree apart in a random unit, and a foot that turns during a swing takes that for
// motion (1-3 % on the simulated Timed Up and Go's turning strides).
TEST(GyroCalibrationSim, AlignedWithTheAccelerometerByTheFlips) {
  for (std::uint64_t unit : {1u, 2u, 3u}) {
    const ImuModel model = randomImuModel(unit);
    auto accel = calibrateAccelerometer(simulate(freeHandScript(unit + 300), model, 300 + unit).raw);
    ASSERT_TRUE(accel);
    const Session flips = simulate(sixPositionScript(unit + 100, true), model, 100 + unit);
    auto aligned = calibrateGyroscope(flips.raw, accel->calibration);
    ASSERT_TRUE(aligned && aligned->alignmentDeg);
    GyroCalibrationSettings settings;
    settings.alignToAccelerometer = false;
    auto unaligned = calibrateGyroscope(flips.raw, accel->calibration, settings);
    ASSERT_TRUE(unaligned && !unaligned->alignmentDeg);
    const double withAlignment = gyroRateError(accel->calibration, aligned->calibration, model, unit);
    const double without = gyroRateError(accel->calibration, unaligned->calibration, model, unit);
    std::cout << "[ figures ] gyro unit " << unit << ": alignment " << *aligned->alignmentDeg
              << " deg; rate error in the accelerometer's frame " << 100 * withAlignment << " % aligned, "
              << 100 * without << " % not\n";
    EXPECT_LT(withAlignment, 0.003);
    EXPECT_LT(withAlignment, 0.5 * without);
  }
  // A rest session has no flips: the gain stays, nothing is aligned.
  const ImuModel model = randomImuModel(4);
  auto accel = calibrateAccelerometer(simulate(freeHandScript(304), model, 304).raw);
  ASSERT_TRUE(accel);
  auto rest = calibrateGyroscope(simulate(restScript(30), model, 4).raw, accel->calibration);
  ASSERT_TRUE(rest);
  EXPECT_FALSE(rest->alignmentDeg);
}

// The in-field calibration has no turntable: the gyro's gain from the accelerometer's free-hand poses
// (Tedaldi et al. 2014), in that session itself or with the bias of a rest session; and from the
// Calibration page's six faces and six edges. The nominal gain is a random unit's scale and axis errors
// (rates 1.9-2.9 % off); from the flips 0.10-0.11 %.
TEST(GyroCalibrationSim, GainFromTheAccelerometersFreeHandFlips) {
  for (std::uint64_t unit : {1u, 2u, 3u}) {
    const ImuModel model = randomImuModel(unit);
    const Session poses = simulate(freeHandScript(unit + 300), model, 300 + unit);
    auto accel = calibrateAccelerometer(poses.raw);
    ASSERT_TRUE(accel);
    auto own = calibrateGyroscope(poses.raw, accel->calibration);
    ASSERT_TRUE(own);
    EXPECT_EQ(own->calibration.method, "flips");
    EXPECT_GE(own->flips, 12u);  // of 17 moves between the 18 poses; a move of under 20 deg is no flip
    auto rest = calibrateGyroscope(simulate(restScript(30), model, 600 + unit).raw, accel->calibration);
    ASSERT_TRUE(rest);
    EXPECT_EQ(rest->calibration.method, "rest");
    auto combined = gyroGainFromFlipSession(poses.raw, accel->calibration, rest->calibration);
    ASSERT_TRUE(combined);
    EXPECT_EQ(combined->bias, rest->calibration.bias);  // the rest's bias is kept
    const double nominal = gyroRateError(accel->calibration, rest->calibration, model, unit);
    const double flips = gyroRateError(accel->calibration, own->calibration, model, unit);
    const double restAndFlips = gyroRateError(accel->calibration, *combined, model, unit);
    std::cout << "[ figures ] gyro unit " << unit << ": rate error in the accelerometer's frame " << 100 * nominal
              << " % nominal gain, " << 100 * flips << " % from the free-hand flips, " << 100 * restAndFlips
              << " % with the rest's bias\n";
    EXPECT_GT(nominal, 0.01);
    EXPECT_LT(flips, 0.002);
    EXPECT_LT(restAndFlips, 0.002);

    const Session edges = simulate(facesAndEdgesScript(unit + 100), model, 700 + unit);
    auto edgesAccel = calibrateAccelerometer(edges.raw);
    ASSERT_TRUE(edgesAccel);
    auto edgesRest = calibrateGyroscope(simulate(restScript(30), model, 800 + unit).raw, edgesAccel->calibration);
    ASSERT_TRUE(edgesRest);
    auto fromEdges = gyroGainFromFlipSession(edges.raw, edgesAccel->calibration, edgesRest->calibration);
    ASSERT_TRUE(fromEdges);
    const double edgeError = gyroRateError(edgesAccel->calibration, *fromEdges, model, unit);
    std::cout << "[ figures ] gyro unit " << unit << ": from six faces and six edges " << 100 * edgeError << " %\n";
    EXPECT_LT(edgeError, 0.002);
  }
  // Samples lost in the middle of a move (a busy computer, a radio link): that move's turn cannot be
  // integrated, and is left out; the others give the gain as before.
  for (std::uint64_t unit : {1u, 2u, 3u}) {
    const ImuModel model = randomImuModel(unit);
    Session edges = simulate(facesAndEdgesScript(unit + 100), model, 700 + unit);
    auto accel = calibrateAccelerometer(edges.raw);
    ASSERT_TRUE(accel);
    auto rest = calibrateGyroscope(simulate(restScript(30), model, 800 + unit).raw, accel->calibration);
    ASSERT_TRUE(rest);
    // 0.3 s lost at the fastest turn of the session's third move.
    const std::vector<Segment> poses = findStaticSegments(edges.raw);
    ASSERT_GE(poses.size(), 4u);
    std::size_t fastest = poses[2].end;
    for (std::size_t k = poses[2].end; k < poses[3].begin; ++k) {
      if (edges.raw.gyr[k].norm() > edges.raw.gyr[fastest].norm()) fastest = k;
    }
    Recording& r = edges.raw;
    const auto from = static_cast<std::ptrdiff_t>(fastest), to = from + static_cast<std::ptrdiff_t>(0.3 * kRate);
    r.time_s.erase(r.time_s.begin() + from, r.time_s.begin() + to);
    r.acc.erase(r.acc.begin() + from, r.acc.begin() + to);
    r.gyr.erase(r.gyr.begin() + from, r.gyr.begin() + to);
    if (r.hasMag()) r.mag.erase(r.mag.begin() + from, r.mag.begin() + to);
    if (!r.clipped.empty()) r.clipped.erase(r.clipped.begin() + from, r.clipped.begin() + to);
    auto withGap = gyroGainFromFlipSession(r, accel->calibration, rest->calibration);
    ASSERT_TRUE(withGap) << withGap.error().describe();
    const double error = gyroRateError(accel->calibration, *withGap, model, unit);
    std::cout << "[ figures ] gyro unit " << unit << ": six faces and six edges with 0.3 s lost in a move "
              << 100 * error << " %\n";
    EXPECT_LT(error, 0.002);
  }
  // Six faces alone turn the sensor too little about some axes (five flips): no gain.
  {
    const ImuModel model = randomImuModel(1);
    const Session faces = simulate(sixPositionScript(101, false), model, 701);
    auto accel = calibrateAccelerometer(faces.raw);
    ASSERT_TRUE(accel);
    auto rest = calibrateGyroscope(simulate(restScript(30), model, 801).raw, accel->calibration);
    ASSERT_TRUE(rest);
    EXPECT_FALSE(gyroGainFromFlipSession(faces.raw, accel->calibration, rest->calibration));
  }
  // Flips about one axis only leave the others' gain unknown: none.
  const ImuModel model = randomImuModel(5);
  MotionScript rocking(Eigen::Quaterniond::Identity());
  rocking.hold(2);
  for (int k = 0; k < 8; ++k)
    rocking.rotate(Eigen::Vector3d::UnitX(), (k % 2 ? -1 : 1) * std::numbers::pi / 2, 1.5).hold(2);
  const Session oneAxis = simulate(rocking, model, 5);
  auto accel = calibrateAccelerometer(simulate(freeHandScript(305), model, 305).raw);
  ASSERT_TRUE(accel);
  auto rocked = calibrateGyroscope(oneAxis.raw, accel->calibration);
  ASSERT_TRUE(rocked);
  EXPECT_EQ(rocked->calibration.method, "rest");
}

TEST(GyroCalibrationSim, RestGivesBiasAndWarnsOnWarmUp) {
  ImuModel model = randomImuModel(9);
  auto rest = calibrateGyroscope(simulate(restScript(30), model, 1).raw);
  ASSERT_TRUE(rest) << rest.error().describe();
  EXPECT_EQ(rest->calibration.method, "rest");
  // Bias within 0.05 deg/s of truth (noise 0.07 deg/s per sample over 6000 samples, instability 0.02).
  const Eigen::Vector3d truthBias =
      model.gyro.bias + model.gyro.gSensitivity * Eigen::Vector3d(0, 0, kSite.gravityMps2);
  EXPECT_LT(((rest->calibration.bias - truthBias) / 938.7).norm() * kDeg, 0.05);
  EXPECT_TRUE(rest->warnings.empty());

  model.gyro.warmupDriftRadps = 1.0 / kDeg;  // a cold sensor: 1 deg/s of drift over a minute
  MotionScript warming;
  warming.hold(10).rotate(Eigen::Vector3d::UnitX(), 0.3, 2).hold(10).rotate(Eigen::Vector3d::UnitX(), -0.3, 2).hold(10);
  auto cold = calibrateGyroscope(simulate(warming, model, 2).raw);
  ASSERT_TRUE(cold);
  ASSERT_FALSE(cold->warnings.empty());
  EXPECT_NE(cold->warnings[0].find("warm up"), std::string::npos);
}

TEST(GyroCalibrationSim, NoRestIsAnError) {
  const ImuModel model = randomImuModel(10);
  auto result = calibrateGyroscope(simulate(magRotationScript(3, 20), model, 1).raw);
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("never still long enough"), std::string::npos);
}

// The calibrated field's direction against the truth over a unit's check poses (12 static poses), RMS.
double fieldDirectionErrorRmsDeg(const MagCalibration& cal, const ImuModel& model, std::uint64_t unit) {
  const Session check = simulate(checkPosesScript(unit), model, 200 + unit);
  const auto poses = findStaticSegments(check.raw);
  EXPECT_GE(poses.size(), 10u);
  double sumSq = 0;
  for (const Segment& p : poses) {
    const Eigen::Vector3d measured = applyMag(cal, segmentMean(check.raw.mag, p));
    const Eigen::Vector3d truth = check.truth[p.begin].sensorToNav.conjugate() * kSite.magneticFieldNav();
    sumSq += std::pow(std::acos(std::clamp(measured.normalized().dot(truth.normalized()), -1.0, 1.0)) * kDeg, 2);
  }
  return std::sqrt(sumSq / static_cast<double>(poses.size()));
}

TEST(MagCalibrationSim, FieldDirectionWithinAThirdOfADegree) {
  for (std::uint64_t unit : {1u, 2u, 3u}) {
    const ImuModel model = randomImuModel(unit);
    const Session session = simulate(magRotationScript(unit, 60), model, 100 + unit);
    MagCalibrationSettings settings;
    settings.fieldUt = kSite.fieldUt;
    settings.alignToAccelerometer = false;  // the ellipsoid's own frame: the simulated magnetometer's
    auto result = calibrateMagnetometer(session.raw, settings);
    ASSERT_TRUE(result) << result.error().describe();
    EXPECT_GT(result->coveragePct, 80);
    EXPECT_TRUE(result->warnings.empty());
    const double rms = fieldDirectionErrorRmsDeg(result->calibration, model, unit);
    std::cout << "[ figures ] mag unit " << unit << ": direction error RMS " << rms << " deg, field residual "
              << result->calibration.residualUt << " uT, coverage " << result->coveragePct << " %\n";
    EXPECT_LT(rms, 0.3);
  }
}

// What headings depend on: the magnetometer and the accelerometer in one frame. After the alignment the
// angle between the calibrated field and gravity is the site's dip in every check pose; without it, it
// is off by the two sensors' misalignment (about a degree in a random unit), which the navigation would
// read as a heading error changing with the direction of walking.
TEST(MagCalibrationSim, AlignedWithTheAccelerometerTheDipHoldsInEveryPose) {
  for (std::uint64_t unit : {1u, 2u, 3u}) {
    const ImuModel model = randomImuModel(unit);
    const Session poses = simulate(freeHandScript(unit + 300), model, 300 + unit);
    auto accel = calibrateAccelerometer(poses.raw);
    ASSERT_TRUE(accel);
    const Session session = simulate(magRotationScript(unit, 60), model, 100 + unit);
    MagCalibrationSettings settings;
    settings.fieldUt = kSite.fieldUt;
    settings.accel = accel->calibration;
    auto aligned = calibrateMagnetometer(session.raw, settings);
    ASSERT_TRUE(aligned) << aligned.error().describe();
    ASSERT_TRUE(aligned->alignmentDeg);
    settings.alignToAccelerometer = false;
    auto unaligned = calibrateMagnetometer(session.raw, settings);
    ASSERT_TRUE(unaligned);
    // The dip: the angle below the horizontal of the field, from the specific force (up) and the field.
    const Eigen::Vector3d fieldNav = kSite.magneticFieldNav();
    const double trueDip = std::asin(-fieldNav.normalized().z()) * kDeg;
    const Session check = simulate(checkPosesScript(unit), model, 200 + unit);
    auto dipRms = [&](const MagCalibration& mag) {
      double sumSq = 0;
      const auto segments = findStaticSegments(check.raw);
      for (const Segment& p : segments) {
        const Eigen::Vector3d up = applyAccel(accel->calibration, segmentMean(check.raw.acc, p)).normalized();
        const Eigen::Vector3d m = applyMag(mag, segmentMean(check.raw.mag, p)).normalized();
        sumSq += std::pow(std::asin(-up.dot(m)) * kDeg - trueDip, 2);
      }
      return std::sqrt(sumSq / static_cast<double>(segments.size()));
    };
    const double withAlignment = dipRms(aligned->calibration), without = dipRms(unaligned->calibration);
    std::cout << "[ figures ] mag unit " << unit << ": alignment " << *aligned->alignmentDeg
              << " deg; dip error RMS over the check poses " << withAlignment << " deg aligned, " << without
              << " deg not\n";
    EXPECT_LT(withAlignment, 0.1);
    EXPECT_LT(withAlignment, without);
  }
}

// A phone carried past the sensor for 8 s of the minute's rotation: its field, added to the site's, puts
// those samples off the ellipsoid. They are rejected, the calibration says so (and what to do), and the
// field's direction keeps the undisturbed calibration's accuracy.
TEST(MagCalibrationSim, ADisturbanceDuringTheRotationIsRejectedAndSaid) {
  const ImuModel model = randomImuModel(2);
  Session session = simulate(magRotationScript(2, 60), model, 102);
  test::carryAPhonePast(session.raw, 20, 28);
  std::size_t disturbed = 0;
  for (double t : session.raw.time_s) disturbed += t > 20 && t < 28 ? 1 : 0;
  MagCalibrationSettings settings;
  settings.fieldUt = kSite.fieldUt;
  settings.alignToAccelerometer = false;
  auto result = calibrateMagnetometer(session.raw, settings);
  ASSERT_TRUE(result) << result.error().describe();
  std::cout << "[ figures ] mag unit 2 with a phone passing: " << result->rejected << " samples rejected of "
            << disturbed << " disturbed (" << session.raw.size() << " in all), field residual "
            << result->calibration.residualUt << " uT\n";
  // The weakest part of the phone's field (its first and last moments) stays within the fit's noise.
  EXPECT_GE(result->rejected, disturbed * 3 / 4);
  EXPECT_LE(result->rejected, disturbed + session.raw.size() / 20);
  EXPECT_EQ(result->warnings.size(), 1u);
  if (!result->warnings.empty()) {
    EXPECT_NE(result->warnings[0].find(std::to_string(result->rejected) + " samples were rejected as disturbed"),
              std::string::npos)
        << result->warnings[0];
    // And when: the phone's 20-28 s.
    double from = 0, to = 0;
    ASSERT_EQ(std::sscanf(result->warnings[0].c_str() + result->warnings[0].find("most between"),
                          "most between %lf and %lf s", &from, &to),
              2)
        << result->warnings[0];
    EXPECT_GE(from, 20.0);
    EXPECT_LE(from, 22.0);
    EXPECT_GE(to, 26.0);
    EXPECT_LE(to, 28.0);
  }
  const double rms = fieldDirectionErrorRmsDeg(result->calibration, model, 2);
  std::cout << "[ figures ] mag unit 2 with a phone passing: direction error RMS " << rms << " deg\n";
  EXPECT_LT(rms, 0.3);
}

TEST(MagCalibrationSim, TooLittleRotationIsRefused) {
  const ImuModel model = randomImuModel(4);
  MotionScript flat;
  flat.hold(1);
  for (int k = 0; k < 4; ++k) flat.rotate(Eigen::Vector3d::UnitZ(), 2 * std::numbers::pi, 6);
  auto planar = calibrateMagnetometer(simulate(flat, model, 1).raw);
  ASSERT_FALSE(planar);
  EXPECT_NE(planar.error().message.find("of the sphere"), std::string::npos) << planar.error().message;
  MotionScript tilt;
  tilt.hold(1).rotate(Eigen::Vector3d::UnitX(), 0.5, 3).rotate(Eigen::Vector3d::UnitY(), 0.5, 3);
  auto small = calibrateMagnetometer(simulate(tilt, model, 2).raw);
  ASSERT_FALSE(small);
}

}  // namespace passo

namespace passo {

TEST(CalibrationComparison, ReportsScaleAxisAndBiasChanges) {
  AccelCalibration earlier{Eigen::Vector3d(10, 20, 30), Eigen::Matrix3d::Identity() * 400, 0, "six-position"};
  AccelCalibration later = earlier;
  later.gain(0, 0) *= 1.01;  // x scale up 1 %
  later.gain.row(1) = Eigen::AngleAxisd(0.5 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                      later.gain.row(1).transpose();  // y axis turned 0.5 degrees
  later.bias += Eigen::Vector3d(0, 0, 40);            // 0.1 m/s^2 on z
  const GainComparison c = compare(earlier, later);
  EXPECT_NEAR(c.scaleChangePct.x(), 1.0, 1e-9);
  EXPECT_NEAR(c.scaleChangePct.y(), 0.0, 1e-9);
  EXPECT_NEAR(c.axisChangeDeg, 0.5, 1e-9);
  EXPECT_NEAR(c.biasChangeSi.z(), 0.1, 1e-12);
}

}  // namespace passo
