// A CSV of another layout read through an explicit mapping of its columns and units (io/mapped_csv.h): the
// Mobilise-D example data's own table (../shared/data/mobgap-lowerback: samples, acc in g, gyr in deg/s),
// and the refusals, each naming the file, line and column.
#include <gtest/gtest.h>

#include "io/mapped_csv.h"
#include "io/recording_csv.h"
#include "io/text_file.h"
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

// The first mapping offered for a person to check: mobgap's table (acc in g, gyr in deg/s, a sample index
// and no time), and a logger's names with units in brackets, in m/s^2 and rad/s, timed in milliseconds.
TEST(MappedCsv, AMappingIsGuessedFromTheNamesAndTheValues) {
  const auto file =
      test::sharedData() / "mobgap-lowerback" / "data_csv" / "HA" / "001" / "TimeMeasure1_Test5_Trial1.csv";
  PASSO_REQUIRE_FILE(file);
  const std::string mobgap = readTextFile(file.string()).value();
  auto columns = mappedCsvColumns(mobgap, file.string());
  ASSERT_TRUE(columns);
  EXPECT_EQ(*columns, (std::vector<std::string>{"samples", "acc_x", "acc_y", "acc_z", "gyr_x", "gyr_y", "gyr_z"}));
  const CsvMapping m = guessCsvMapping(mobgap);
  EXPECT_EQ(m.acc, (std::array<std::string, 3>{"acc_x", "acc_y", "acc_z"}));
  EXPECT_EQ(m.gyr, (std::array<std::string, 3>{"gyr_x", "gyr_y", "gyr_z"}));
  EXPECT_FALSE(m.mag);
  EXPECT_TRUE(m.time.empty());  // "samples" is an index, not a time
  EXPECT_EQ(m.accUnit, Unit::StandardGravity);
  EXPECT_EQ(m.gyrUnit, Unit::DegreesPerSecond);

  const std::string logger =
      "Time (ms);Gyro Z [rad/s];Accel X (m/s^2);Accel Y (m/s^2);Accel Z (m/s^2);Gyro X [rad/s];Gyro Y [rad/s];"
      "Mag X;Mag Y;Mag Z\n"
      "0;0.1;0.2;0.1;9.8;0.3;-0.2;20;1;-40\n"
      "10;12.5;0.3;0.2;9.7;-3;0.1;20;1;-40\n";
  const CsvMapping l = guessCsvMapping(logger);
  EXPECT_EQ(l.acc, (std::array<std::string, 3>{"Accel X (m/s^2)", "Accel Y (m/s^2)", "Accel Z (m/s^2)"}));
  EXPECT_EQ(l.gyr, (std::array<std::string, 3>{"Gyro X [rad/s]", "Gyro Y [rad/s]", "Gyro Z [rad/s]"}));
  ASSERT_TRUE(l.mag);
  EXPECT_EQ((*l.mag)[2], "Mag Z");
  EXPECT_EQ(l.time, "Time (ms)");
  EXPECT_DOUBLE_EQ(l.timeToSeconds, 1e-3);
  EXPECT_EQ(l.accUnit, Unit::MetresPerSecond2);
  EXPECT_EQ(l.gyrUnit, Unit::RadiansPerSecond);
  auto read = parseMappedCsv(logger, "logger.csv", l);
  ASSERT_TRUE(read) << read.error().describe();
  EXPECT_DOUBLE_EQ(read->time_s[1], 0.01);
  EXPECT_EQ(read->gyr[1], Eigen::Vector3d(-3, 0.1, 12.5));

  // x-io's own export (its gyroscope before its accelerometer, units in brackets): the guess reads it as the
  // tests' conversion of it does, repeated timestamps and all.
  const auto xio = test::sharedData() / "xio-gait-tracking" / "short_walk.csv";
  PASSO_REQUIRE_FILE(xio);
  const std::string xioText = readTextFile(xio.string()).value();
  const CsvMapping x = guessCsvMapping(xioText);
  EXPECT_EQ(x.time, "Time (s)");
  EXPECT_EQ(x.gyr[0], "Gyroscope X (deg/s)");
  EXPECT_EQ(x.acc[2], "Accelerometer Z (g)");
  EXPECT_EQ(x.accUnit, Unit::StandardGravity);
  EXPECT_EQ(x.gyrUnit, Unit::DegreesPerSecond);
  auto mapped = parseMappedCsv(xioText, xio.string(), x);
  auto converted = parseRecordingCsv(test::xioAsPassoRecording(xio), xio.string());
  ASSERT_TRUE(mapped && converted);
  ASSERT_EQ(mapped->size(), converted->size());
  for (std::size_t k = 0; k < mapped->size(); ++k) {
    ASSERT_DOUBLE_EQ(mapped->time_s[k], converted->time_s[k]) << k;
    ASSERT_EQ(mapped->acc[k], converted->acc[k]) << k;
    ASSERT_EQ(mapped->gyr[k], converted->gyr[k]) << k;
  }

  const CsvMapping none = guessCsvMapping("a,b,c\n1,2,3\n");
  EXPECT_TRUE(none.acc[0].empty());
  EXPECT_TRUE(none.gyr[0].empty());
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
  EXPECT_EQ(refused(header + "0,0,0,9.8,0,0\n0.01,0,0,9.8,0,0,0\n"),
            "walk.csv:2:7: short row: 6 fields, the mapping reads 7");
  // ... but a last line cut off is left out, and said so.
  auto cut = parseMappedCsv(header + "0,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n0.02,0,0,9", "walk.csv", m);
  ASSERT_TRUE(cut) << cut.error().describe();
  EXPECT_EQ(cut->size(), 2u);
  ASSERT_EQ(cut->warnings.size(), 1u);
  EXPECT_EQ(cut->warnings[0], "walk.csv:4: the last line is incomplete (file cut off?) and was ignored");
  EXPECT_EQ(refused(header), "walk.csv:1: no samples: the header is the file's last line");
  EXPECT_EQ(refused(header + "0,0,0,9.8,0,,0\n0.01,0,0,NaN,0,0,0\n"),
            "walk.csv:1: no samples: every row lacks a number in a mapped column");
  EXPECT_EQ(refused("\n# only a comment\n"), "walk.csv: empty file: no header line");
  CsvMapping noTime = inertial(Unit::MetresPerSecond2, Unit::RadiansPerSecond);
  EXPECT_EQ(refused(header + "0,0,0,9.8,0,0,0\n", noTime),
            "walk.csv: the samples' times are unknown: map a time column or give the sample rate");
}

}  // namespace
}  // namespace passo
