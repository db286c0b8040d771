#include <gtest/gtest.h>

#include "estimation/calibration.h"
#include "estimation/simulation_scenarios.h"
#include "io/calibration_json.h"

namespace passo {

TEST(CalibrationJson, RoundTripsEveryBlock) {
  Calibration c;
  c.device = "unit-7";
  c.created = "2026-12-13T10:00:00Z";
  Eigen::Matrix3d g;
  g << 401.5, 2.25, -1.0, -3.5, 398.0, 0.5, 1.0, 0.125, 403.0;
  c.accel = AccelCalibration{Eigen::Vector3d(1, -2, 3), g, 0.002, "six-position"};
  c.gyro = GyroCalibration{Eigen::Vector3d(4, 5, 6), g * 2.3, Eigen::Matrix3d::Identity() * 0.01, "rotations"};
  c.mag = MagCalibration{Eigen::Vector3d(100, -50, 20), g / 60, 48, 0.3, "ellipsoid"};
  const std::string text = calibrationJson(c).dump(2);
  auto back = parseCalibrationJson(text, "cal.json");
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->device, "unit-7");
  EXPECT_EQ(back->accel->gain, g);
  EXPECT_EQ(back->accel->bias, c.accel->bias);
  EXPECT_EQ(back->gyro->gSensitivity, c.gyro->gSensitivity);
  EXPECT_EQ(back->mag->softIron, c.mag->softIron);
  EXPECT_EQ(back->mag->fieldUt, 48);
  EXPECT_EQ(text.find("\"format\""), 4u);  // the contract's fields first, as interfaces.md lists them
}

TEST(CalibrationJson, BadFilesNameThePlace) {
  auto expectError = [](const std::string& text, const std::string& message) {
    auto c = parseCalibrationJson(text, "cal.json");
    ASSERT_FALSE(c) << text;
    EXPECT_EQ(c.error().describe(), message);
  };
  expectError("{",
              "cal.json:1:2: invalid JSON: syntax error while parsing object key - unexpected end of input; "
              "expected string literal");
  // Regression, found by fuzz_calibration_json: a number beyond double threw out of the parser.
  expectError("{\"format\": 938.787940e72919}", "cal.json: invalid JSON: number overflow parsing '938.787940e72919'");
  // Regression, found by fuzz_calibration_json (crash-97bf1f18...): a number as the device's name threw out of
  // the reader.
  expectError("{\"format\": \"passo-calibration\", \"version\": 1, \"device\": 77903587498}",
              "cal.json: not a valid calibration file: type must be string, but is number");
  expectError("{\"format\": \"other\"}",
              "cal.json: not a Passo calibration file (\"format\": \"passo-calibration\" missing)");
  expectError("{\"format\": \"passo-calibration\", \"version\": 2}",
              "cal.json: unsupported calibration version (this program reads 1)");
  expectError(
      "{\"format\": \"passo-calibration\", \"version\": 1, \"gyro\": {\"bias\": [0,0,0], \"gain\": [[1,0,0],[0,1,0]]}}",
      "cal.json: gyro.gain: expected a 3x3 array of numbers (rows)");
  expectError(
      "{\"format\": \"passo-calibration\", \"version\": 1, \"accel\": {\"bias\": [0,0,0], \"gain\": "
      "[[1,0,0],[0,1,0],[0,0,0]]}}",
      "cal.json: accel.gain: the matrix is singular");
  expectError(
      "{\"format\": \"passo-calibration\", \"version\": 1, \"mag\": {\"hard_iron\": [0,0,0], "
      "\"soft_iron\": [[1,0,0],[0,1,0],[0,0,1]]}}",
      "cal.json: mag.field_uT: missing");
}

// Applying the unit's true calibration to its simulated raw recording gives back the true signals.
TEST(ApplyCalibration, TruthCalibrationRecoversTrueSignals) {
  auto session = simulateScenario("mag-rotation", 5);
  ASSERT_TRUE(session);
  const Calibration truth = truthCalibration(session->model, session->site.fieldUt);
  auto si = applyCalibration(session->recording, truth);
  ASSERT_TRUE(si) << si.error().describe();
  EXPECT_EQ(si->accUnit, Unit::MetresPerSecond2);
  double accErr = 0;
  double gyrErr = 0;
  const std::size_t n = si->size();
  for (std::size_t i = 0; i < n; ++i) {
    accErr += (si->acc[i] - session->truth[i].specificForce_mps2).squaredNorm();
    gyrErr += (si->gyr[i] - session->truth[i].angularRate_radps).squaredNorm();
  }
  // Only noise and quantisation remain: 0.02 m/s^2 and 0.07 deg/s (+ 0.02 deg/s instability) per axis.
  EXPECT_LT(std::sqrt(accErr / static_cast<double>(n) / 3), 0.025);
  EXPECT_LT(std::sqrt(gyrErr / static_cast<double>(n) / 3), 0.0025);
}

}  // namespace passo
