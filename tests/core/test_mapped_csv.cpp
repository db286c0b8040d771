// A CSV of another layout read through an explicit mapping of its columns and units (io/mapped_csv.h): the
// Mobilise-D example data's own table (../shared/data/mobgap-lowerback: samples, acc in g, gyr in deg/s),
// and the refusals, each naming the file, line and column.
#include <gtest/gtest.h>

#include "io/mapped_csv.h"
#include "io/recording_csv.h"
#include "test_data.h"

namespace passo {
namespace {

CsvMapping inertial(Unit acc, Unit gyr) {
  CsvMapping m;
  m.acc = {"acc_x", "acc_y", "acc_z"};
  m.gyr = {"gyr_x", "gyr_y", "gyr_z"};
  m.accUnit = acc;
  m.gyrUnit = gyr;
  return m;
}

// Read with its sample index as the time (at 100 Hz), mobgap's trial is the recording the tests' own
// conversion of it gives (test_data.h), sample for sample.
TEST(MappedCsv, MobgapsTableIsTheRecordingItHolds) {
  const auto file =
      test::sharedData() / "mobgap-lowerback" / "data_csv" / "HA" / "001" / "TimeMeasure1_Test5_Trial1.csv";
  PASSO_REQUIRE_FILE(file);
  CsvMapping m = inertial(Unit::StandardGravity, Unit::DegreesPerSecond);
  m.time = "samples";
  m.timeToSeconds = 0.01;
  auto mapped = readMappedCsv(file.string(), m);
  ASSERT_TRUE(mapped) << mapped.error().describe();
  auto converted = parseRecordingCsv(test::mobgapAsPassoRecording(file), file.string());
  ASSERT_TRUE(converted);
  ASSERT_EQ(mapped->size(), 1246u);
  ASSERT_EQ(mapped->size(), converted->size());
  EXPECT_EQ(mapped->accUnit, Unit::StandardGravity);
  EXPECT_EQ(mapped->gyrUnit, Unit::DegreesPerSecond);
  EXPECT_FALSE(mapped->hasMag());
  for (std::size_t k = 0; k < mapped->size(); ++k) {
    ASSERT_NEAR(mapped->time_s[k], converted->time_s[k], 1e-9) << k;
    ASSERT_EQ(mapped->acc[k], converted->acc[k]) << k;
    ASSERT_EQ(mapped->gyr[k], converted->gyr[k]) << k;
  }
  // Without the time column, the rows at the rate given: the same times.
  CsvMapping atRate = inertial(Unit::StandardGravity, Unit::DegreesPerSecond);
  atRate.rateHz = 100;
  auto rows = readMappedCsv(file.string(), atRate);
  ASSERT_TRUE(rows);
  EXPECT_NEAR(rows->time_s.back(), 12.45, 1e-9);
  EXPECT_DOUBLE_EQ(rows->sampleRateHz(), 100);
}

// Semicolons or tabs, comment lines, a magnetometer, milliseconds; a row with an empty or NaN cell is a lost
// sample, said in a warning.
TEST(MappedCsv, DelimitersUnitsAndLostRows) {
  CsvMapping m = inertial(Unit::MetresPerSecond2, Unit::RadiansPerSecond);
  m.mag = {"mx", "my", "mz"};
  m.time = "t_ms";
  m.timeToSeconds = 1e-3;
  const std::string rows =
      "# exported by a logger\n"
      "t_ms;acc_x;acc_y;acc_z;gyr_x;gyr_y;gyr_z;mx;my;mz\n"
      "1000;0;0;9.81;0.1;0.2;0.3;20;0;-40\n"
      "1010;0;0;9.80;0.1;;0.3;20;0;-40\n"
      "1020;0;0;9.79;0.1;0.2;NaN;20;0;-40\n"
      "1030;0.5;0;9.81;0.1;0.2;0.3;21;0;-40\n";
  for (char delimiter : {';', '\t'}) {
    std::string text = rows;
    for (char& c : text) {
      if (c == ';') c = delimiter;
    }
    auto r = parseMappedCsv(text, "logger.csv", m);
    ASSERT_TRUE(r) << r.error().describe();
    ASSERT_EQ(r->size(), 2u);
    EXPECT_DOUBLE_EQ(r->time_s[1], 0.03);
    EXPECT_EQ(r->acc[1], Eigen::Vector3d(0.5, 0, 9.81));
    EXPECT_EQ(r->mag[1], Eigen::Vector3d(21, 0, -40));
    ASSERT_EQ(r->warnings.size(), 1u);
    EXPECT_EQ(r->warnings[0], "2 rows with empty or NaN cells left out (lost samples: holes in the timing)");
  }
}

TEST(MappedCsv, RefusalsNameTheFileLineAndColumn) {
  CsvMapping m = inertial(Unit::MetresPerSecond2, Unit::RadiansPerSecond);
  m.time = "t";
  auto refused = [&](const std::string& text, const CsvMapping& mapping = {}) {
    auto r = parseMappedCsv(text, "walk.csv", mapping.acc[0].empty() ? m : mapping);
    return r ? std::string("accepted") : r.error().describe();
  };
  const std::string header = "t,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  EXPECT_EQ(refused("t,acc_x,acc_y,acc_z,gyr_x,gyr_y\n0,0,0,9.8,0,0\n"), "walk.csv:1: no column 'gyr_z' in the header");
  EXPECT_EQ(refused(header + "0,0,0,9.8,0,0,0\n0.01,0,zero,9.8,0,0,0\n"), "walk.csv:3:3: not a number: 'zero'");
  EXPECT_EQ(refused(header + "0.02,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n"), "walk.csv:3:1: time goes backwards");
  EXPECT_EQ(refused(header), "walk.csv:1: no samples: the header is the file's last line");
  EXPECT_EQ(refused("\n# only a comment\n"), "walk.csv: empty file: no header line");
  CsvMapping noTime = inertial(Unit::MetresPerSecond2, Unit::RadiansPerSecond);
  EXPECT_EQ(refused(header + "0,0,0,9.8,0,0,0\n", noTime),
            "walk.csv: the samples' times are unknown: map a time column or give the sample rate");
}

}  // namespace
}  // namespace passo
