// Our Ferraris / six-position calibration against imucal's published results on its own sessions
// (../shared/data/imucal, MIT, mad-lab-fau/imucal at 8716e4c): the same equations, so the same numbers.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "estimation/accel_calibration.h"
#include "estimation/calibration.h"
#include "estimation/gyro_calibration.h"
#include "estimation/gyro_flips.h"
#include "estimation/static_segments.h"
#include "test_data.h"

namespace passo {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180;

struct Row {
  std::string part;
  Eigen::Vector3d acc;
  Eigen::Vector3d gyr;
};

// The three layouts of these files:
//   Labelled  "part,samples,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z" (annotated_session.csv)
//   GyroFirst "n_samples,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z"    (example_ferraris_session.csv, ferraris_example.csv)
//   AccFirst  "n_samples,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z"    (the eGait CSVs)
enum class Layout { Labelled, GyroFirst, AccFirst };

std::vector<Row> readRows(const std::filesystem::path& path, Layout layout) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    Row r;
    auto vec = [&](std::size_t first) {
      return Eigen::Vector3d(std::stod(cells[first]), std::stod(cells[first + 1]), std::stod(cells[first + 2]));
    };
    switch (layout) {
      case Layout::Labelled:
        r.part = cells[0];
        r.acc = vec(2);
        r.gyr = vec(5);
        break;
      case Layout::GyroFirst:
        r.gyr = vec(1);
        r.acc = vec(4);
        break;
      case Layout::AccFirst:
        r.acc = vec(1);
        r.gyr = vec(4);
        break;
    }
    rows.push_back(r);
  }
  return rows;
}

const std::array<std::string, 6> kFaces{"x_p", "x_a", "y_p", "y_a", "z_p", "z_a"};
const std::array<std::string, 3> kTurns{"x_rot", "y_rot", "z_rot"};

Eigen::Matrix3d matrix(const nlohmann::json& j) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j[r][c].get<double>();
  return m;
}

Eigen::Vector3d vector(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

void expectRelative(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& theirs, double tolerance, const char* what) {
  const double scale = theirs.cwiseAbs().maxCoeff();
  EXPECT_LE((ours - theirs).cwiseAbs().maxCoeff() / scale, tolerance) << what << "\nours\n"
                                                                      << ours << "\ntheirs\n"
                                                                      << theirs;
}

}  // namespace

TEST(ImucalReference, FerrarisOnTheAnnotatedSessionReproducesExampleCal) {
  const auto dir = test::sharedData() / "imucal";
  PASSO_REQUIRE_FILE(dir / "annotated_session.csv");
  FerrarisSections sections;
  sections.sampleRateHz = 204.8;  // the data README
  for (const Row& r : readRows(dir / "annotated_session.csv", Layout::Labelled)) {
    for (std::size_t f = 0; f < 6; ++f) {
      if (r.part == kFaces[f]) {
        sections.staticAcc[f].push_back(r.acc);
        sections.staticGyr[f].push_back(r.gyr);
      }
    }
    for (std::size_t t = 0; t < 3; ++t) {
      if (r.part == kTurns[t]) {
        sections.turnAcc[t].push_back(r.acc);
        sections.turnGyr[t].push_back(r.gyr);
      }
    }
  }
  // imucal's session: g = 9.81 and turns of -360 degrees (its turns went "the wrong way").
  const FerrarisCalibration cal = ferrarisCalibration(sections, 9.81, -2 * std::numbers::pi);
  std::ifstream in(dir / "example_cal.json");
  const nlohmann::json ref = nlohmann::json::parse(in);

  const ScaleAndMisalignment acc = splitGain(cal.accel.gain);
  expectRelative(acc.scale, matrix(ref["K_a"]).diagonal(), 1e-6, "K_a");
  expectRelative(acc.misalignment, matrix(ref["R_a"]), 1e-6, "R_a");
  expectRelative(cal.accel.bias, vector(ref["b_a"]), 1e-6, "b_a");

  // imucal's gyro unit is deg/s; ours rad/s: K per rad/s * (pi/180) = K per deg/s.
  const ScaleAndMisalignment gyr = splitGain(cal.gyro.gain);
  expectRelative(gyr.scale * kRadPerDeg, matrix(ref["K_g"]).diagonal(), 1e-6, "K_g");
  expectRelative(gyr.misalignment, matrix(ref["R_g"]), 1e-6, "R_g");
  expectRelative(cal.gyro.bias, vector(ref["b_g"]), 1e-6, "b_g");
  ASSERT_TRUE(cal.gyro.gSensitivity);
  expectRelative(*cal.gyro.gSensitivity, matrix(ref["K_ga"]), 1e-6, "K_ga");
}

TEST(ImucalReference, CalibratedFerrarisSessionMatchesImucalsFirstRows) {
  const auto dir = test::sharedData() / "imucal";
  PASSO_REQUIRE_FILE(dir / "example_ferraris_session.csv");
  const std::vector<Row> rows = readRows(dir / "example_ferraris_session.csv", Layout::GyroFirst);
  std::ifstream in(dir / "example_ferraris_session_list.json");
  const nlohmann::json list = nlohmann::json::parse(in);
  FerrarisSections sections;
  sections.sampleRateHz = 102.4;  // not 204.8: a documented mistake in imucal's own example (data README)
  auto section = [&](const std::string& name) {
    return std::pair<std::size_t, std::size_t>{list[name]["start"].get<std::size_t>(),
                                               list[name]["end"].get<std::size_t>()};
  };
  for (std::size_t f = 0; f < 6; ++f) {
    const auto [a, b] = section(kFaces[f]);
    for (std::size_t i = a; i < b; ++i) {  // positional, end exclusive
      sections.staticAcc[f].push_back(rows[i].acc);
      sections.staticGyr[f].push_back(rows[i].gyr);
    }
  }
  for (std::size_t t = 0; t < 3; ++t) {
    const auto [a, b] = section(kTurns[t]);
    for (std::size_t i = a; i < b; ++i) {
      sections.turnAcc[t].push_back(rows[i].acc);
      sections.turnGyr[t].push_back(rows[i].gyr);
    }
  }
  const FerrarisCalibration cal = ferrarisCalibration(sections, 9.81, -2 * std::numbers::pi);
  const std::vector<Row> expected = readRows(dir / "ferraris_example.csv", Layout::GyroFirst);
  ASSERT_EQ(expected.size(), 50u);
  double worstAcc = 0;
  double worstGyr = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Eigen::Vector3d acc = applyAccel(cal.accel, rows[i].acc);
    const Eigen::Vector3d gyr = applyGyro(cal.gyro, rows[i].gyr, acc) / kRadPerDeg;
    worstAcc = std::max(worstAcc, (acc - expected[i].acc).cwiseAbs().maxCoeff());
    worstGyr = std::max(worstGyr, (gyr - expected[i].gyr).cwiseAbs().maxCoeff());
  }
  // Values are around 9.8 m/s^2 and 0.05 deg/s: 1e-9 absolute is far below what any formula change moves.
  EXPECT_LT(worstAcc, 1e-9);
  EXPECT_LT(worstGyr, 1e-9);
}

// The flips on a real unit (imucal's hand-placed Ferraris session, 102.4 Hz): found without its annotation
// (8 moves between still poses, the 3 turns), and the gyro's turns and the accelerometer's gravity
// disagree by 0.6-0.9 deg over them however the gyro is turned or scaled: hand-placed faces, a six-face
// accelerometer. The turns' gain is kept, unaligned, and the flips' fit is refused with the figure.
TEST(ImucalReference, TheRealSessionsFlipsAreCheckedAgainstGravity) {
  const auto dir = test::sharedData() / "imucal";
  PASSO_REQUIRE_FILE(dir / "example_ferraris_session.csv");
  Recording session;
  for (const Row& r : readRows(dir / "example_ferraris_session.csv", Layout::GyroFirst)) {
    session.time_s.push_back(static_cast<double>(session.time_s.size()) / 102.4);
    session.acc.push_back(r.acc);               // m/s^2
    session.gyr.push_back(r.gyr * kRadPerDeg);  // deg/s
  }
  auto accel = calibrateAccelerometer(session);
  ASSERT_TRUE(accel) << accel.error().describe();
  auto gyro = calibrateGyroscope(session, accel->calibration);
  ASSERT_TRUE(gyro) << gyro.error().describe();
  EXPECT_EQ(gyro->calibration.method, "rotations");
  EXPECT_EQ(gyro->turns.size(), 3u);
  EXPECT_EQ(gyro->flips, 8u);
  EXPECT_FALSE(gyro->alignmentDeg);
  GyroCalibration rest = gyro->calibration;
  rest.gain = Eigen::Matrix3d::Identity();
  auto fromFlips =
      gyroGainByFlips(gyroFlips(session, findStaticSegments(session), accel->calibration, rest), rest.gain);
  ASSERT_FALSE(fromFlips);
  std::printf("[ figures ] imucal's real session: %s\n", fromFlips.error().message.c_str());
  EXPECT_NE(fromFlips.error().message.find("disagree by 0."), std::string::npos) << fromFlips.error().message;
}

// eGait's compact calibration (../shared/data/egait-calibration, MIT, gaitmap-datasets at 61cc27a):
// acc = (raw - (p+m)/2) / ((p-m)/2) in g, gyro = (raw - b) / 2.731 in deg/s, per axis.
TEST(EgaitReference, TwoPointCalibrationReproducesTheCalibratedCsv) {
  const auto dir = test::sharedData() / "egait-calibration";
  PASSO_REQUIRE_FILE(dir / "A917.csv");
  // P115_E4_left was recorded with unit A917, the right foot with A6DF.
  for (const auto& [recording, unit] :
       std::map<std::string, std::string>{{"P115_E4_left", "A917"}, {"P115_E4_right", "A6DF"}}) {
    const auto u = test::readEgaitUnit(dir / (unit + ".csv"));
    const Calibration cal = twoPointCalibration(u[0], u[1], u[2], 2.731);
    auto raw = readRows(dir / (recording + ".csv"), Layout::AccFirst);
    auto calibrated = readRows(dir / (recording + "_calibrated.csv"), Layout::AccFirst);
    ASSERT_EQ(raw.size(), calibrated.size());
    double worstAcc = 0;
    double worstGyr = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const Eigen::Vector3d accG = applyAccel(*cal.accel, raw[i].acc) / kStandardGravity;
      const Eigen::Vector3d gyrDeg = applyGyro(*cal.gyro, raw[i].gyr, accG) / kRadPerDeg;
      worstAcc = std::max(worstAcc, (accG - calibrated[i].acc).cwiseAbs().maxCoeff());
      worstGyr = std::max(worstGyr, (gyrDeg - calibrated[i].gyr).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worstAcc, 1e-9) << recording;
    EXPECT_LT(worstGyr, 1e-9) << recording;
  }
}

}  // namespace passo
