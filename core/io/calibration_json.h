#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "estimation/accel_calibration.h"
#include "estimation/calibration.h"
#include "estimation/error.h"
#include "estimation/gyro_calibration.h"
#include "estimation/mag_calibration.h"

namespace passo {

// The calibration file of interfaces.md ("Calibration file"), format "passo-calibration", version 1.
// Besides the contract's fields each block carries its gain split (scale factors and misalignment
// angles), the gyro its g-sensitivity when measured, and a "report" with the calibration's quality, so
// that a later calibration of the same unit can be compared with this one.

Result<Calibration> parseCalibrationJson(const std::string& text, const std::string& file);
Result<Calibration> readCalibrationJson(const std::string& path);

// Blocks as JSON; `report` may be null.
nlohmann::ordered_json accelBlockJson(const AccelCalibration& accel, const AccelCalibrationResult* report = nullptr);
nlohmann::ordered_json gyroBlockJson(const GyroCalibration& gyro, const GyroCalibrationResult* report = nullptr);
nlohmann::ordered_json magBlockJson(const MagCalibration& mag, const MagCalibrationResult* report = nullptr);

// A whole file from a Calibration (no reports).
nlohmann::ordered_json calibrationJson(const Calibration& calibration);

// Adds (or replaces) one block in the calibration file at `path`, keeping the other blocks and their
// reports; creates the file when it does not exist. Written atomically.
Result<void> updateCalibrationFile(const std::string& path, const std::string& blockName,
                                   const nlohmann::ordered_json& block, const std::string& device);

// The current UTC time as ISO-8601 ("2026-12-13T16:50:00Z").
std::string isoTimestampNow();

}  // namespace passo
