#pragma once

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace passo::test {

// ../shared/data (the public recordings, each with its source in its README), or the
// PASSO_SHARED_DATA environment variable when set.
inline std::filesystem::path sharedData() {
  if (const char* env = std::getenv("PASSO_SHARED_DATA")) return env;
  return PASSO_SHARED_DATA_DIR;
}

inline std::filesystem::path resources() {
  return PASSO_RESOURCES_DIR;
}

inline std::filesystem::path testData() {
  return PASSO_TEST_DATA_DIR;
}

// An x-io Gait-Tracking CSV ("Time (s), Gyroscope X/Y/Z (deg/s), Accelerometer X/Y/Z (g)") as the text of
// a Passo recording, values untouched (what resources/demo/convert_xio.sh does).
inline std::string xioAsPassoRecording(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // x-io's header
  std::string out = "# passo-recording: 1\n# units: acc=g gyr=deg/s\ntime_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 7) continue;
    out += c[0] + ',' + c[4] + ',' + c[5] + ',' + c[6] + ',' + c[1] + ',' + c[2] + ',' + c[3] + '\n';
  }
  return out;
}

// An eGait unit's compact calibration file (../shared/data/egait-calibration): +1 g counts, -1 g counts and
// gyro bias counts, one row each, x y z.
inline std::array<Eigen::Vector3d, 3> readEgaitUnit(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::array<Eigen::Vector3d, 3> rows;
  std::string line;
  for (Eigen::Vector3d& row : rows) {
    std::getline(in, line);
    std::stringstream ss(line);
    std::string cell;
    for (int c = 0; c < 3; ++c) {
      std::getline(ss, cell, ',');
      row[c] = std::stod(cell);
    }
  }
  return rows;
}

// A mobgap example CSV ("samples,acc_x..z (g),gyr_x..z (deg/s)" at 100 Hz, a lower-back sensor) as the
// text of a Passo recording.
inline std::string mobgapAsPassoRecording(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::string text =
      "# passo-recording: 1\n# sample_rate_hz: 100\n# units: acc=g gyr=deg/s\n# placement: waist\n"
      "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  while (std::getline(in, line)) {
    const auto comma = line.find(',');
    text += std::to_string(std::stod(line.substr(0, comma)) / 100.0) + line.substr(comma) + "\n";
  }
  return text;
}

}  // namespace passo::test

// Skips the test when a shared recording is not on this machine.
#define PASSO_REQUIRE_FILE(path)                                                 \
  do {                                                                           \
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "not found: " << (path); \
  } while (0)
