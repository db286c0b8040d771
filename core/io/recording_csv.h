#pragma once

#include <string>
#include <string_view>

#include "estimation/error.h"
#include "estimation/recording.h"

namespace passo {

// Beyond any raw count of a 32-bit converter and any clock in seconds: a value the recording CSV refuses,
// as a corrupt file's (letting it through would overflow to infinity in the unit conversion).
inline constexpr double kLargestPlausibleValue = 1e12;

// Passo's recording CSV, exactly as interfaces.md ("Recording CSV") defines it.
// Errors name the file, the line and the column (1-based).
Result<Recording> readRecordingCsv(const std::string& path);

// The same over text already in memory; `fileName` is used in error messages only.
Result<Recording> parseRecordingCsv(std::string_view text, const std::string& fileName);

// The CSV text of a recording; numbers in the shortest form that reads back exactly, independent of
// the locale.
std::string formatRecordingCsv(const Recording& recording);

// Writes the CSV so that the file is complete or absent (never partial).
Result<void> writeRecordingCsv(const Recording& recording, const std::string& path);

}  // namespace passo
