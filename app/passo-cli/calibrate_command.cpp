// passo-cli calibrate accel|gyro|mag SESSION.csv -o cal.json (interfaces.md)
#include <iostream>

#include "commands.h"
#include "estimation/accel_calibration.h"
#include "estimation/gyro_calibration.h"
#include "estimation/mag_calibration.h"
#include "io/calibration_json.h"
#include "io/recording_csv.h"

namespace passo::cli {

namespace {

std::string deviceOf(const Recording& rec) {
  for (const auto& [key, value] : rec.metadata) {
    if (key == "device") return value;
  }
  return {};
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "passo-cli: warning: " << w << '\n';
}

}  // namespace

int badInput(const std::string& message) {
  std::cerr << "passo-cli: " << message << '\n';
  return kExitBadInput;
}

int calibrate(const std::string& sensor, const std::string& session, const std::string& output, double fieldUt,
              const std::string& flipSession) {
  auto rec = readRecordingCsv(session);
  if (!rec) return badInput(rec.error().describe());
  nlohmann::ordered_json block;
  if (sensor == "accel") {
    auto result = calibrateAccelerometer(*rec);
    if (!result) return badInput(session + ": " + result.error().describe());
    printWarnings(result->warnings);
    block = accelBlockJson(result->calibration, &*result);
    std::cerr << "passo-cli: accelerometer: " << result->calibration.method << " from " << result->poses.size()
              << " poses, residual " << result->calibration.residualMps2 << " m/s^2\n";
  } else if (sensor == "gyro") {
    // The accelerometer block of the same file (when there) corrects g-sensitivity.
    std::optional<AccelCalibration> accel;
    if (auto existing = readCalibrationJson(output); existing && existing->accel) accel = existing->accel;
    auto result = calibrateGyroscope(*rec, accel);
    if (!result) return badInput(session + ": " + result.error().describe());
    if (!flipSession.empty()) {
      if (!accel) return badInput("--flips needs the accelerometer's block in " + output + " (calibrate accel first)");
      auto flips = readRecordingCsv(flipSession);
      if (!flips) return badInput(flips.error().describe());
      auto withGain = gyroGainFromFlipSession(*flips, *accel, result->calibration);
      if (!withGain) return badInput(flipSession + ": no gyro gain from its poses: " + withGain.error().message);
      result->calibration = *withGain;
    }
    printWarnings(result->warnings);
    block = gyroBlockJson(result->calibration, &*result);
    std::cerr << "passo-cli: gyro: " << result->calibration.method << " from " << result->restS << " s of rest and "
              << result->turns.size() << " turns";
    if (result->alignmentDeg) std::cerr << ", turned " << *result->alignmentDeg << " deg onto the accelerometer's axes";
    std::cerr << "\n";
  } else {
    MagCalibrationSettings settings;
    settings.fieldUt = fieldUt;
    // The accelerometer block of the same file (when there): the magnetometer is aligned with it.
    if (auto existing = readCalibrationJson(output); existing && existing->accel) settings.accel = existing->accel;
    auto result = calibrateMagnetometer(*rec, settings);
    if (!result) return badInput(session + ": " + result.error().describe());
    printWarnings(result->warnings);
    block = magBlockJson(result->calibration, &*result);
    std::cerr << "passo-cli: magnetometer: coverage " << result->coveragePct << " %, residual "
              << result->calibration.residualUt << " uT\n";
  }
  auto written = updateCalibrationFile(output, sensor, block, deviceOf(*rec));
  if (!written) return badInput(written.error().describe());
  return kExitOk;
}

}  // namespace passo::cli
