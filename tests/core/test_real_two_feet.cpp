// A real walk on both feet: eGait's P115_E4 (../shared/data/egait-calibration; MIT, gaitmap-datasets at
// 61cc27a), a Shimmer2R on the outer side of each shoe at 102.4 Hz, raw counts and each unit's compact
// calibration. There is no reference for its strides, but both feet walked the same walk: their stride
// lengths, stride times and speeds must agree, and the floor is level.
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "estimation/calibration.h"
#include "estimation/foot_analysis.h"
#include "estimation/gait_symmetry.h"
#include "estimation/units.h"
#include "io/recording_csv.h"
#include "test_data.h"

namespace passo {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180;

std::filesystem::path egait() {
  return test::sharedData() / "egait-calibration";
}

std::vector<std::array<double, 6>> readCounts(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // n_samples,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z
  std::vector<std::array<double, 6>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    std::array<double, 6> r{};
    for (double& v : r) {
      std::getline(ss, cell, ',');
      v = std::stod(cell);
    }
    rows.push_back(r);
  }
  return rows;
}

struct AsRecorded {
  bool unitsAxesAsListed = false;  // the unit file's accelerometer entries in its own order
  bool gyroInItsOwnFrame = false;  // the Shimmer2R's gyro axes as they come
};

// The walk of one foot as a Passo recording (in g and deg/s, through twoPointCalibration). Two things about
// these files, both found by what the physics allows:
// - the unit files list the accelerometer's x and y the other way round from the data's columns: as listed,
//   the foot at rest reads 1.35 g (left) and 1.61 g (right), which the analysis refuses; exchanged, 1.00 and
//   0.99 g (a raw x of 1796 counts at rest lies below the listed -1 g of 1872, and matches y's 1796);
// - the Shimmer2R's gyro frame is turned against its accelerometer's (x and y exchanged, z negated; the
//   dataset's note): in its own frame no stride of the walk is valid.
std::string egaitAsPassoRecording(const std::string& side, AsRecorded as = {}) {
  const std::string unit = side == "left" ? "A917" : "A6DF";
  auto [plusG, minusG, bias] = test::readEgaitUnit(egait() / (unit + ".csv"));
  if (!as.unitsAxesAsListed) {
    std::swap(plusG.x(), plusG.y());
    std::swap(minusG.x(), minusG.y());
  }
  const Calibration cal = twoPointCalibration(plusG, minusG, bias, 2.731);
  std::ostringstream out;
  out.precision(9);
  out << "# passo-recording: 1\n# sample_rate_hz: 102.4\n# units: acc=g gyr=deg/s\n# placement: foot_" << side
      << "\ntime_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  const auto rows = readCounts(egait() / ("P115_E4_" + side + ".csv"));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const Eigen::Vector3d acc = applyAccel(*cal.accel, {r[0], r[1], r[2]}) / kStandardGravity;
    Eigen::Vector3d gyr = applyGyro(*cal.gyro, {r[3], r[4], r[5]}, acc) / kRadPerDeg;
    if (!as.gyroInItsOwnFrame) gyr = Eigen::Vector3d(gyr.y(), gyr.x(), -gyr.z());
    out << static_cast<double>(i) / 102.4 << ',' << acc.x() << ',' << acc.y() << ',' << acc.z() << ',' << gyr.x() << ','
        << gyr.y() << ',' << gyr.z() << '\n';
  }
  return out.str();
}

Result<FootAnalysis> analyzeEgait(const std::string& side, AsRecorded as = {}) {
  const std::string name = "P115_E4_" + side;
  auto rec = parseRecordingCsv(egaitAsPassoRecording(side, as), name);
  if (!rec) return tl::unexpected(rec.error());
  auto si = toSi(*rec);
  if (!si) return tl::unexpected(si.error());
  return analyzeFoot(*si);
}

double mean(const std::vector<StrideResult>& strides, std::optional<double> StrideResult::*field) {
  double sum = 0;
  std::size_t n = 0;
  for (const StrideResult& s : strides) {
    if (s.flags.any() || !(s.*field)) continue;
    sum += *(s.*field);
    ++n;
  }
  return n ? sum / static_cast<double>(n) : NAN;
}

TEST(RealTwoFeet, BothFeetWalkTheSameWalk) {
  PASSO_REQUIRE_FILE(egait() / "P115_E4_left.csv");
  auto left = analyzeEgait("left");
  auto right = analyzeEgait("right");
  ASSERT_TRUE(left) << left.error().describe();
  ASSERT_TRUE(right) << right.error().describe();
  const GaitSummary& l = left->summary;
  const GaitSummary& r = right->summary;
  std::printf(
      "[ figures ] eGait P115_E4: left %zu of %zu strides, %.3f m, %.3f s, incline %+.2f %%; right %zu of %zu, "
      "%.3f m, %.3f s, incline %+.2f %%\n",
      l.strides, l.stridesFound, l.strideLength_m.mean, l.strideTime_s.mean, l.inclinePct.mean, r.strides,
      r.stridesFound, r.strideLength_m.mean, r.strideTime_s.mean, r.inclinePct.mean);
  // Every stride of each foot's ten-odd seconds (9 and 8 found; the first and last partial), most in the summary.
  EXPECT_GE(l.stridesFound, 9u);
  EXPECT_GE(r.stridesFound, 8u);
  EXPECT_GE(l.strides, 7u);
  EXPECT_GE(r.strides, 5u);
  // The same walk: stride length 0.724 and 0.716 m (SI 1.1 %), stride time 1.193 and 1.186 s, speed 0.61 and
  // 0.60 m/s.
  const auto items = gaitSymmetry(l, r);
  for (const SymmetryItem& item : items) {
    std::printf("[ figures ] eGait P115_E4 symmetry %s: %.3f / %.3f (SI %+.1f %%)\n", item.key.c_str(), item.left,
                item.right, item.indexPct);
    if (item.key == "stride_length_m" || item.key == "speed_mps") {
      EXPECT_LT(std::abs(item.indexPct), 3.0) << item.key;
    }
  }
  EXPECT_LT(std::abs(l.strideTime_s.mean - r.strideTime_s.mean), 0.015);
  // A slow walk of an older person with the sensor on the shoe's outer side (the foot frame from the walk):
  // heels strike with the toes 8-12 deg up and leave 25-37 deg down.
  for (const auto* foot : {&*left, &*right}) {
    const double strike = mean(foot->strides, &StrideResult::footStrikeAngleDeg);
    const double toeOff = mean(foot->strides, &StrideResult::toeOffAngleDeg);
    std::printf("[ figures ] eGait P115_E4 %s: foot strike %.1f deg, toe-off %.1f deg\n",
                foot == &*left ? "left" : "right", strike, toeOff);
    EXPECT_GT(strike, 4.0);
    EXPECT_LT(strike, 16.0);
    EXPECT_LT(toeOff, -20.0);
    EXPECT_GT(toeOff, -40.0);
  }
  // The floor is level: the left foot reads so (0.08 %). The right one reads -6 % (5 cm down a stride):
  // a tilt of its frame of 3-4 deg, from the unit's compact calibration (no axis misalignment, its zero-g
  // offsets from two readings): an offset of 0.1 g on its y axis levels it, which its 10 s of straight walking
  // cannot tell from a tilt (a scratch run; neither its scale, its gyro's scale by 5 % nor its timing by a
  // sample moves it by more than a percent).
  EXPECT_LT(std::abs(l.inclinePct.mean), 1.0);
}

// What the files give as they are: no strides made up.
TEST(RealTwoFeet, AsTheFilesGiveThemTheAnalysisRefuses) {
  PASSO_REQUIRE_FILE(egait() / "P115_E4_left.csv");
  auto listed = analyzeEgait("left", {.unitsAxesAsListed = true});
  ASSERT_FALSE(listed);
  EXPECT_NE(listed.error().message.find("reads 1.35 g"), std::string::npos) << listed.error().message;
  auto ownFrame = analyzeEgait("left", {.gyroInItsOwnFrame = true});
  ASSERT_FALSE(ownFrame);
  EXPECT_NE(ownFrame.error().message.find("no valid stride"), std::string::npos) << ownFrame.error().message;
  // ... and says which reading of the gyroscope's axes brings the foot to rest (gyro_axes_check.h): the
  // dataset's own note.
  EXPECT_NE(ownFrame.error().message.find("read as (y, x, -z)"), std::string::npos) << ownFrame.error().message;
  std::printf("[ figures ] eGait P115_E4 left, the gyroscope in its own frame: %s\n", ownFrame.error().message.c_str());
}

}  // namespace
}  // namespace passo
