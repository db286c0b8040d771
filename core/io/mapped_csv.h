#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "estimation/recording.h"

namespace passo {

// A CSV of another layout read through an explicit mapping of its columns and units (interfaces.md: "Other
// layouts are read by the import layer with an explicit column/unit mapping"): a logger's or a dataset's own
// table (mobgap's "samples,acc_x,...,gyr_z" in g and deg/s, a Shimmer or phone export). The first line that
// is not empty and not a '#' comment is the header; the delimiter is the header's tab, semicolon or comma.
struct CsvMapping {
  std::string time;                // the column of the sample times; empty: the rows are at `rateHz`, the first at 0
  double timeToSeconds = 1;        // the time column's unit in seconds (ms: 0.001)
  std::optional<double> rateHz;    // the sample rate, when the file has no time column (or to declare it)
  std::array<std::string, 3> acc;  // the x, y and z columns
  std::array<std::string, 3> gyr;
  std::optional<std::array<std::string, 3>> mag;
  Unit accUnit = Unit::MetresPerSecond2;
  Unit gyrUnit = Unit::RadiansPerSecond;
  Unit magUnit = Unit::Microtesla;
};

// The recording, times from its first sample. A row with an empty or NaN cell in a mapped column is a lost
// sample (left out, counted in a warning: a hole in the timing); a cell that is not a number, a row short of a
// mapped column (but a cut-off last line, left out with a warning), a mapped column the header lacks, or time
// going backwards is an error naming the file, line and column.
Result<Recording> parseMappedCsv(std::string_view text, const std::string& file, const CsvMapping& mapping);
Result<Recording> readMappedCsv(const std::string& path, const CsvMapping& mapping);

// The header's column names, trimmed: those a mapping can name.
Result<std::vector<std::string>> mappedCsvColumns(std::string_view text, const std::string& file);

// A first mapping of a file's columns, for a person to check before it is read (File > Import another CSV
// layout): each channel's x, y and z by their names (acc_x, Accel X (g), Gyr_Y, gyroscope_z, mag_x, ...),
// the time column by its (time, time_s, t, timestamp; "ms" or "us" in it for its unit); the units from the
// values: an accelerometer whose median magnitude is under 3 reads in g (1 at rest), else m/s^2; a gyroscope
// that reaches over 40 reads in deg/s (40 rad/s is beyond a body's and most gyroscopes' range). Channels not
// found stay empty.
CsvMapping guessCsvMapping(std::string_view text);

}  // namespace passo
