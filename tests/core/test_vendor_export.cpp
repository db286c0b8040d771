// Commercial systems' exports (../shared/data/vendor-exports, Apache-2.0, from opensim-core): APDM Mobility
// Lab CSV in both layouts and Xsens MT Manager text in its delimiters, read into Passo recordings.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "io/recording_csv.h"
#include "io/vendor_export.h"
#include "test_data.h"

namespace passo {
namespace {

std::string exportFile(const char* name) {
  return (test::sharedData() / "vendor-exports" / name).string();
}

const ExportedSensor* sensorNamed(const std::vector<ExportedSensor>& sensors, const std::string& label) {
  for (const ExportedSensor& s : sensors) {
    if (s.label == label) return &s;
  }
  return nullptr;
}

std::string metadata(const Recording& r, const std::string& key) {
  for (const auto& [k, v] : r.metadata) {
    if (k == key) return v;
  }
  return {};
}

TEST(VendorExport, ApdmFormat7HasEverySensorWithItsPlacement) {
  PASSO_REQUIRE_FILE(exportFile("APDM/apdm_format7.csv"));
  auto sensors = readVendorExport(exportFile("APDM/apdm_format7.csv"));
  ASSERT_TRUE(sensors) << sensors.error().describe();
  ASSERT_EQ(sensors->size(), 6u);
  const std::vector<std::pair<std::string, std::string>> expected{
      {"Lumbar", "waist"}, {"Right Ankle", "shank_right"}, {"Left Ankle", "shank_left"}, {"Left Foot", "foot_left"},
      {"Chest", ""},       {"Right Foot", "foot_right"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ((*sensors)[i].label, expected[i].first);
    EXPECT_EQ((*sensors)[i].recording.placement, expected[i].second) << expected[i].first;
  }
  const Recording& lumbar = sensors->front().recording;
  ASSERT_EQ(lumbar.size(), 3u);
  EXPECT_EQ(metadata(lumbar, "device"), "APDM 5718");
  EXPECT_EQ(metadata(lumbar, "started"), "2019-02-22T23:51:44Z");  // 1550879504438281 us
  EXPECT_DOUBLE_EQ(lumbar.time_s[0], 0.0);
  EXPECT_NEAR(lumbar.time_s[1], 7812e-6, 1e-9);  // microseconds: 128 Hz
  EXPECT_DOUBLE_EQ(lumbar.acc[0].x(), -9.982604);
  EXPECT_DOUBLE_EQ(lumbar.gyr[0].y(), -0.085719);
  EXPECT_DOUBLE_EQ(lumbar.mag[0].z(), -7.779168);
  const Recording& rightAnkle = (*sensors)[1].recording;
  EXPECT_DOUBLE_EQ(rightAnkle.acc[0].x(), -9.900204);
  EXPECT_EQ(rightAnkle.accUnit, Unit::MetresPerSecond2);
  EXPECT_EQ(rightAnkle.gyrUnit, Unit::RadiansPerSecond);
}

TEST(VendorExport, ApdmLabelledLayoutReadsItsUnitsAndRate) {
  PASSO_REQUIRE_FILE(exportFile("APDM/imuData01.csv"));
  auto sensors = readVendorExport(exportFile("APDM/imuData01.csv"));
  ASSERT_TRUE(sensors) << sensors.error().describe();
  ASSERT_EQ(sensors->size(), 4u);
  const ExportedSensor* still = sensorNamed(*sensors, "Static");
  ASSERT_NE(still, nullptr);
  EXPECT_EQ(still->recording.size(), 1024u);
  EXPECT_EQ(still->recording.headerSampleRateHz, 128.0);
  EXPECT_NEAR(still->recording.sampleRateHz(), 128.0, 1e-9);
  EXPECT_DOUBLE_EQ(still->recording.acc[0].z(), 9.804986382);
  EXPECT_DOUBLE_EQ(still->recording.gyr[0].x(), 0.002136296);
  EXPECT_DOUBLE_EQ(still->recording.mag[0].x(), 31.27780876);
  EXPECT_NE(sensorNamed(*sensors, "Lower"), nullptr);
  // The lying-still sensor reads gravity: the channels are the accelerometer's.
  auto si = toSi(still->recording);
  ASSERT_TRUE(si);
  EXPECT_NEAR(si->acc[10].norm(), 9.81, 0.05);
}

TEST(VendorExport, XsensInEveryDelimiterWithLostSamples) {
  PASSO_REQUIRE_FILE(exportFile("Xsens/MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt"));
  // MT Manager 2022 writes no Update Rate and, here, no SampleTimeFine: the rate must be given.
  auto unknown = readVendorExport(exportFile("Xsens/MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt"));
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("times are unknown"), std::string::npos) << unknown.error().describe();
  EXPECT_TRUE(needsSampleRate(unknown.error()));  // what the GUI asks the clinician for
  // Without a PacketCounter a rate cannot place the samples (lost ones leave no trace): not a rate question.
  std::ifstream in(exportFile("Xsens/MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("PacketCounter");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "Counter");
  auto noCounter = parseVendorExport(text, "no_counter.txt", 100.0);
  ASSERT_FALSE(noCounter);
  EXPECT_FALSE(needsSampleRate(noCounter.error()));
  EXPECT_NE(noCounter.error().message.find("no PacketCounter"), std::string::npos) << noCounter.error().describe();
  for (const char* name :
       {"Xsens/MT2022_ACC_GYRO_ROT_MAT_COMMA_00B42D4B.txt", "Xsens/MT2022_ACC_GYRO_ROT_MAT_SEMICOLON_00B42D4B.txt"}) {
    auto sensors = readVendorExport(exportFile(name), 100.0);
    ASSERT_TRUE(sensors) << name << ": " << sensors.error().describe();
    ASSERT_EQ(sensors->size(), 1u);
    const Recording& r = sensors->front().recording;
    EXPECT_EQ(metadata(r, "device"), "Xsens 00B42D4B") << name;
    ASSERT_EQ(r.size(), 5u) << name;
    EXPECT_NEAR(r.time_s[4], 0.04, 1e-12) << name;  // PacketCounter 51400..51404 at 100 Hz
    EXPECT_DOUBLE_EQ(r.acc[0].z(), 9.922524) << name;
    EXPECT_DOUBLE_EQ(r.gyr[4].z(), -0.001358) << name;
    EXPECT_FALSE(r.hasMag());
  }
  // A NaN cell: that sample is lost, the others kept, and the warning says so.
  auto withNan = readVendorExport(exportFile("Xsens/MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt"), 100.0);
  ASSERT_TRUE(withNan) << withNan.error().describe();
  const Recording& r = withNan->front().recording;
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r.acc[0].x(), 0.057993);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("1 samples"), std::string::npos) << r.warnings[0];
  // The Update Rate in the header times an older export.
  auto mt46 = readVendorExport(exportFile("Xsens/MT46_01-000_00B42D4D.txt"));
  ASSERT_TRUE(mt46) << mt46.error().describe();
  EXPECT_EQ(mt46->front().recording.headerSampleRateHz, 100.0);
  EXPECT_NEAR(mt46->front().recording.time_s.back(), 0.04, 1e-12);
}

const ExtraColumn* extraColumn(const Recording& r, const std::string& name) {
  for (const ExtraColumn& c : r.extraColumns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

// The vendor's own orientation quaternion of sample k (w, x, y, z), from the recording's extra columns.
std::optional<Eigen::Quaterniond> vendorQuaternion(const Recording& r, std::size_t k) {
  const ExtraColumn *w = extraColumn(r, "orientation_w"), *x = extraColumn(r, "orientation_x"),
                    *y = extraColumn(r, "orientation_y"), *z = extraColumn(r, "orientation_z");
  if (!w || !x || !y || !z) return std::nullopt;
  return Eigen::Quaterniond(w->values[k], x->values[k], y->values[k], z->values[k]);
}

// What the exports hold beside the inertial channels is kept, as the recording's extra columns (written
// to and read back from Passo's CSV): the vendor's orientation (quaternion, Euler angles, matrix), the
// barometer and the temperature.
TEST(VendorExport, TheVendorsOrientationAndBarometerAreKept) {
  PASSO_REQUIRE_FILE(exportFile("APDM/apdm_format7.csv"));
  // Format 7 writes the barometer's double as its 64-bit pattern (4636858284341460992): 101.72 kPa.
  auto format7 = readVendorExport(exportFile("APDM/apdm_format7.csv"));
  ASSERT_TRUE(format7) << format7.error().describe();
  for (const ExportedSensor& sensor : *format7) {
    const ExtraColumn* pressure = extraColumn(sensor.recording, "pressure_kpa");
    ASSERT_NE(pressure, nullptr) << sensor.label;
    for (double p : pressure->values) EXPECT_TRUE(p > 95 && p < 105) << sensor.label << ": " << p << " kPa";
    for (std::size_t k = 0; k < sensor.recording.size(); ++k) {
      const auto q = vendorQuaternion(sensor.recording, k);
      ASSERT_TRUE(q) << sensor.label;
      EXPECT_NEAR(q->norm(), 1.0, 1e-3) << sensor.label;
    }
  }
  EXPECT_NEAR(extraColumn(format7->front().recording, "pressure_kpa")->values[0], 101.7194, 1e-4);
  // The older layout names its units: kPa and deg C (the same lab's 100.54 kPa).
  auto labelled = readVendorExport(exportFile("APDM/imuData01.csv"));
  ASSERT_TRUE(labelled);
  const Recording& still = sensorNamed(*labelled, "Static")->recording;
  EXPECT_DOUBLE_EQ(extraColumn(still, "pressure_kpa")->values[0], 100.5398712);
  EXPECT_DOUBLE_EQ(extraColumn(still, "temperature_c")->values[0], 22.75069427);
  ASSERT_TRUE(vendorQuaternion(still, 0));
  EXPECT_NEAR(vendorQuaternion(still, 0)->norm(), 1.0, 1e-3);
  // Xsens: the quaternion (q0 the scalar), Euler angles and the matrix, Mat[i][j] row i, column j: the
  // quaternion's own rotation matrix.
  auto xsens = readVendorExport(exportFile("Xsens/MT2022_ACC_GYRO_ROT_ALL_TAB_NAN_00B42D4B.txt"), 100.0);
  ASSERT_TRUE(xsens);
  const Recording& r = xsens->front().recording;
  ASSERT_EQ(r.extraColumns.size(), 4u + 3u + 9u);
  for (std::size_t k = 0; k < r.size(); ++k) {
    const Eigen::Matrix3d fromQuaternion = vendorQuaternion(r, k)->normalized().toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const std::string name = "orientation_m" + std::to_string(i + 1) + std::to_string(j + 1);
        EXPECT_NEAR(extraColumn(r, name)->values[k], fromQuaternion(i, j), 1e-4) << name;
      }
    }
  }
  EXPECT_DOUBLE_EQ(extraColumn(r, "yaw_deg")->values[0], -116.105209);
  // Through Passo's recording CSV and back.
  auto back = parseRecordingCsv(formatRecordingCsv(r), "roundtrip.csv");
  ASSERT_TRUE(back) << back.error().describe();
  ASSERT_EQ(back->extraColumns.size(), r.extraColumns.size());
  for (std::size_t c = 0; c < r.extraColumns.size(); ++c) {
    EXPECT_EQ(back->extraColumns[c].name, r.extraColumns[c].name);
    EXPECT_EQ(back->extraColumns[c].values, r.extraColumns[c].values);
  }
  // A quantity with no number for a sample kept is left out, and said so (the recording's CSV has no
  // empty cells).
  std::ifstream in(exportFile("Xsens/MT46_01-000_00B42D4D.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("0.414280");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "NaN");
  auto holed = parseVendorExport(text, "holed.txt");
  ASSERT_TRUE(holed) << holed.error().describe();
  const Recording& h = holed->front().recording;
  EXPECT_EQ(h.size(), 5u);
  EXPECT_EQ(extraColumn(h, "orientation_w"), nullptr);
  EXPECT_NE(extraColumn(h, "orientation_x"), nullptr);
  ASSERT_EQ(h.warnings.size(), 1u);
  EXPECT_NE(h.warnings[0].find("orientation_w of 'Xsens' not kept: 1 of its samples have no usable number"),
            std::string::npos)
      << h.warnings[0];
}

TEST(VendorExport, WhatCannotBeAnalysedIsNamed) {
  PASSO_REQUIRE_FILE(exportFile("Xsens/MT2022_ACC_00B42D4B.txt"));
  for (const char* name : {"Xsens/MT2022_ACC_00B42D4B.txt", "Xsens/MT_012005D6-000_sit_to_stand-000_00B421ED.txt"}) {
    auto r = readVendorExport(exportFile(name), 100.0);
    ASSERT_FALSE(r) << name;
    EXPECT_NE(r.error().message.find("no complete accelerometer and gyroscope"), std::string::npos)
        << r.error().describe();
    EXPECT_EQ(r.error().file, exportFile(name));
  }
  auto bad = parseVendorExport(
      "Test Name:,t\nSample Rate:,100,Hz\nTime,A/Acceleration/X,A/Acceleration/Y,"
      "A/Acceleration/Z,A/Angular Velocity/X,A/Angular Velocity/Y,A/Angular Velocity/Z\n"
      "s,m/s^2,m/s^2,m/s^2,rad/s,rad/s,rad/s\n0,1,2,3,4,5,6\n0.01,1,2,x3,4,5,6\n",
      "bad.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().describe(), "bad.csv:6:4: not a number: 'x3'");
  // Epoch microseconds of opposite signs: their difference is beyond a double.
  auto huge = parseVendorExport(
      "Format=7,1,,,Left Foot\nTime,Accelerometer,,,Gyroscope,,\n,X,Y,Z,X,Y,Z\n-1e308,1,2,3,4,5,6\n1e308,1,2,3,4,5,6\n",
      "huge.csv");
  ASSERT_FALSE(huge);
  EXPECT_EQ(huge.error().describe(), "huge.csv:5:1: time out of range");
  // fuzz_vendor_export's first crash (crash-e1f5d8e9...): a start 1.55e22 s after 1970 made the start time
  // a time_t out of range. No recording started then: the samples are read, no start time is written.
  auto farFuture = parseVendorExport(
      "Format=7,1,,,Left "
      "Foot\nTime,Accelerometer,,,Gyroscope,,\n,X,Y,Z,X,Y,Z\n1.55e28,1,2,3,4,5,6\n1.55e28,1,2,3,4,5,6\n",
      "future.csv");
  ASSERT_TRUE(farFuture) << farFuture.error().describe();
  EXPECT_EQ(metadata(farFuture->front().recording, "started"), "");
  EXPECT_EQ(farFuture->front().recording.size(), 2u);
  EXPECT_FALSE(parseVendorExport("time_s,acc_x\n", "passo.csv"));
  EXPECT_FALSE(isVendorExport("# passo-recording: 1\n"));
  // Opened as a Passo recording, an export says what it is and what to do.
  auto asRecording = readRecordingCsv(exportFile("APDM/apdm_format7.csv"));
  ASSERT_FALSE(asRecording);
  EXPECT_NE(asRecording.error().message.find("import it first"), std::string::npos) << asRecording.error().describe();
  EXPECT_TRUE(isVendorExport("Format=7,5718,,,Lumbar\n"));
  // A Passo recording written from an export reads back the same samples.
  auto sensors = readVendorExport(exportFile("APDM/imuData01.csv"));
  ASSERT_TRUE(sensors);
  auto back = parseRecordingCsv(formatRecordingCsv(sensors->front().recording), "back.csv");
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->size(), sensors->front().recording.size());
  EXPECT_EQ(back->acc.back(), sensors->front().recording.acc.back());
}

}  // namespace
}  // namespace passo
