#include "io/vendor_export.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "io/recording_csv.h"
#include "io/text_fields.h"
#include "io/text_file.h"

namespace passo {

namespace {

// Seconds since 1970 as the recorder's `# started:` (the workspace's calibration of the day); nothing for a
// time no recording can have started at (before 1970 or after the year 5000).
std::optional<std::string> startedAt(double epoch_s) {
  if (!(epoch_s >= 0 && epoch_s < 1e11)) return std::nullopt;
  return isoUtc(static_cast<std::time_t>(std::floor(epoch_s)));
}

// A quantity the export has beside the inertial channels, kept as an extra column of the recording under
// Passo's name for it: the vendor's own orientation estimate (quaternion, sensor to its earth frame; Euler
// angles; the rotation matrix), the barometer, the temperature.
struct ExtraSource {
  std::string name;  // "orientation_w", "pressure_kpa", ...
  int column = -1;
  bool bitPattern = false;  // Mobility Lab's Format 7 barometer: a double's 64 bits written as an integer
};

// Where a sensor's channels are in a row: a column per axis, -1 where the export has none.
struct Columns {
  std::array<int, 3> acc{-1, -1, -1};
  std::array<int, 3> gyr{-1, -1, -1};
  std::array<int, 3> mag{-1, -1, -1};
  std::vector<ExtraSource> extra;
  [[nodiscard]] static bool complete(const std::array<int, 3>& c) {
    return std::all_of(c.begin(), c.end(), [](int i) { return i >= 0; });
  }
};

int axisIndex(std::string_view axis) {
  if (axis == "X" || axis == "x") return 0;
  if (axis == "Y" || axis == "y") return 1;
  if (axis == "Z" || axis == "z") return 2;
  return -1;
}

// A row's cell: a number, a lost value (empty or NaN: the vendors' way of saying a sample is missing), or
// text that is neither (an error).
enum class Cell { Number, Lost, Bad };

Cell readCell(std::string_view field, double& value) {
  if (isLostCell(field)) return Cell::Lost;
  const auto number = fieldNumber(trim(field));
  if (!number) return Cell::Bad;
  value = *number;
  return Cell::Number;
}

// One vector of a row: read into `out`, lost (a cell empty or NaN), or bad (`badColumn` is not a number).
enum class Row { Sample, Lost, Bad };

Row readVector(const std::vector<std::string_view>& fields, const std::array<int, 3>& columns, Eigen::Vector3d& out,
               int& badColumn) {
  bool lost = false;
  for (int axis = 0; axis < 3; ++axis) {
    const auto c = static_cast<std::size_t>(columns[static_cast<std::size_t>(axis)]);
    double value = 0;
    const Cell cell = c < fields.size() ? readCell(fields[c], value) : Cell::Lost;
    if (cell == Cell::Bad) {
      if (badColumn < 0) badColumn = static_cast<int>(c);  // the row's first bad cell is the one named
      return Row::Bad;
    }
    lost = lost || cell == Cell::Lost;
    out[axis] = value;
  }
  return lost ? Row::Lost : Row::Sample;
}

// Mobility Lab's Format 7 exports write the barometer's value (a double, kPa) as its 64-bit pattern printed
// as an integer: 4636858284341460992 is 0x40596E0AE0000000, 101.72 kPa (the older layout of the same
// sensors gives its 100.54 kPa as a number). A value that is no such pattern stays as it is.
double fromBitPattern(double value) {
  if (!(value >= 0x1p62 && value < 0x1p64)) return value;
  const auto bits = static_cast<std::uint64_t>(value);
  double decoded = 0;
  std::memcpy(&decoded, &bits, sizeof decoded);
  return std::isfinite(decoded) ? decoded : value;
}

// One sensor's samples being read: a row at a time, with its time in seconds.
struct SensorReader {
  ExportedSensor sensor;
  Columns columns;
  std::size_t lost = 0;
  std::vector<std::vector<double>> extra;  // one per columns.extra, NaN where a kept sample's cell is lost

  Result<void> add(const std::vector<std::string_view>& fields, double time_s, const std::string& file,
                   std::size_t line) {
    Eigen::Vector3d acc, gyr, mag = Eigen::Vector3d::Zero();
    int bad = -1;
    const bool withMag = Columns::complete(columns.mag);
    const Row rows[3] = {readVector(fields, columns.acc, acc, bad), readVector(fields, columns.gyr, gyr, bad),
                         withMag ? readVector(fields, columns.mag, mag, bad) : Row::Sample};
    if (std::find(std::begin(rows), std::end(rows), Row::Bad) != std::end(rows)) {
      return fail("not a number: '" + std::string(fields[static_cast<std::size_t>(bad)]) + "'", file, line,
                  static_cast<std::size_t>(bad) + 1);
    }
    if (std::find(std::begin(rows), std::end(rows), Row::Lost) != std::end(rows)) {
      ++lost;
      return {};
    }
    Recording& r = sensor.recording;
    if (!std::isfinite(time_s)) return fail("time out of range", file, line, 1);
    if (!r.time_s.empty() && time_s < r.time_s.back()) {
      return fail("time goes backwards", file, line, 1);
    }
    extra.resize(columns.extra.size());
    for (std::size_t e = 0; e < columns.extra.size(); ++e) {
      const ExtraSource& source = columns.extra[e];
      const auto c = static_cast<std::size_t>(source.column);
      double value = NAN;
      if (c < fields.size() && readCell(fields[c], value) == Cell::Bad) {
        return fail("not a number: '" + std::string(fields[c]) + "'", file, line, c + 1);
      }
      extra[e].push_back(source.bitPattern ? fromBitPattern(value) : value);
    }
    r.time_s.push_back(time_s);
    r.acc.push_back(acc);
    r.gyr.push_back(gyr);
    if (withMag) r.mag.push_back(mag);
    return {};
  }

  // The extra columns of the recording: those with a number for every sample kept that the recording CSV
  // can hold (a quantity exported for some samples only, or out of range, is left out, and said so).
  void keepExtraColumns() {
    Recording& r = sensor.recording;
    for (std::size_t e = 0; e < extra.size(); ++e) {
      const auto missing = std::count_if(extra[e].begin(), extra[e].end(),
                                         [](double v) { return !(std::abs(v) <= kLargestPlausibleValue); });
      if (missing == 0) {
        r.extraColumns.push_back({columns.extra[e].name, std::move(extra[e])});
      } else {
        r.warnings.push_back(columns.extra[e].name + " of '" + sensor.label + "' not kept: " + std::to_string(missing) +
                             " of its samples have no usable number");
      }
    }
  }

  // The finished recording: time from its first sample, the lost samples said.
  Result<ExportedSensor> finish(const std::string& file) {
    Recording& r = sensor.recording;
    if (r.time_s.size() < 2) {
      return fail("sensor '" + sensor.label + "' has fewer than two complete samples", file);
    }
    const double t0 = r.time_s.front();
    for (double& t : r.time_s) t -= t0;
    keepExtraColumns();
    if (lost > 0) {
      r.warnings.push_back(std::to_string(lost) + " samples of '" + sensor.label +
                           "' with empty or NaN cells left out (lost samples: holes in the timing)");
    }
    r.placement = placementOfLabel(sensor.label);
    return std::move(sensor);
  }
};

Result<void> requireChannels(const SensorReader& s, const std::string& file) {
  if (!Columns::complete(s.columns.acc) || !Columns::complete(s.columns.gyr)) {
    return fail("sensor '" + s.sensor.label +
                    "' has no complete accelerometer and gyroscope columns (X, Y, Z): gait analysis needs both "
                    "(export them)",
                file);
  }
  return {};
}

void describe(Recording& r, const char* source, const std::string& device) {
  r.metadata.emplace_back("source", source);
  if (!device.empty()) r.metadata.emplace_back("device", device);
}

Result<std::vector<ExportedSensor>> finishAll(std::vector<SensorReader>& readers, const std::string& file) {
  std::vector<ExportedSensor> out;
  for (SensorReader& reader : readers) {
    auto sensor = reader.finish(file);
    if (!sensor) return tl::unexpected(sensor.error());
    out.push_back(std::move(*sensor));
  }
  return out;
}

// The quaternion's part an APDM axis names ("S" or "Scalar", "X", "Y", "Z") as Passo's extra column.
std::optional<std::string> quaternionPart(std::string_view axis) {
  if (axis == "S" || axis == "Scalar") return "orientation_w";
  if (const int a = axisIndex(axis); a >= 0) return std::string("orientation_") + static_cast<char>('x' + a);
  return std::nullopt;
}

// APDM "Format=7": line 1 holds each sensor's id and label above its block, line 2 the quantities, line 3
// the axes; then the rows, time in microseconds. Units: m/s^2, rad/s, uT (Mobility Lab's).
Result<std::vector<ExportedSensor>> parseApdmFormat7(const std::vector<std::string_view>& lines,
                                                     const std::string& file) {
  if (lines.size() < 4) return fail("an APDM export needs three header lines and a sample", file, lines.size());
  const auto ids = splitFields(lines[0]), quantities = splitFields(lines[1]), axes = splitFields(lines[2]);
  std::vector<SensorReader> readers;
  std::string quantity;
  for (std::size_t c = 1; c < quantities.size(); ++c) {
    if (!trim(quantities[c]).empty()) quantity = std::string(trim(quantities[c]));
    if (quantity == "Accelerometer" && !trim(quantities[c]).empty()) {
      readers.emplace_back();
      describe(readers.back().sensor.recording, "APDM Mobility Lab export", "");
    }
    if (readers.empty()) continue;
    SensorReader& s = readers.back();
    if (c < ids.size() && !trim(ids[c]).empty()) {
      const std::string_view cell = trim(ids[c]);
      if (fieldNumber(cell)) {
        s.sensor.recording.metadata.emplace_back("device", "APDM " + std::string(cell));
      } else {
        s.sensor.label = std::string(cell);
      }
    }
    const std::string_view axisName = c < axes.size() ? trim(axes[c]) : std::string_view{};
    if (quantity == "Barometer" && axisName.empty()) {
      s.columns.extra.push_back({"pressure_kpa", static_cast<int>(c), true});
    }
    if (quantity == "Orientation") {
      if (const auto name = quaternionPart(axisName)) s.columns.extra.push_back({*name, static_cast<int>(c)});
    }
    const int axis = axisIndex(axisName);
    if (axis < 0) continue;
    const auto a = static_cast<std::size_t>(axis);
    if (quantity == "Accelerometer") s.columns.acc[a] = static_cast<int>(c);
    if (quantity == "Gyroscope") s.columns.gyr[a] = static_cast<int>(c);
    if (quantity == "Magnetometer") s.columns.mag[a] = static_cast<int>(c);
  }
  if (readers.empty()) return fail("an APDM export without an Accelerometer column", file, 2);
  for (std::size_t i = 0; i < readers.size(); ++i) {
    if (readers[i].sensor.label.empty()) readers[i].sensor.label = "sensor " + std::to_string(i + 1);
    if (auto ok = requireChannels(readers[i], file); !ok) return tl::unexpected(ok.error());
  }
  std::optional<double> first_us;  // subtracted before scaling: epoch microseconds exceed a double's seconds
  for (std::size_t l = 3; l < lines.size(); ++l) {
    if (trim(lines[l]).empty()) continue;
    const auto fields = splitFields(lines[l]);
    double time_us = 0;
    if (readCell(fields[0], time_us) != Cell::Number) return fail("not a time in microseconds", file, l + 1, 1);
    if (!first_us) first_us = time_us;
    for (SensorReader& s : readers) {
      if (auto ok = s.add(fields, (time_us - *first_us) * 1e-6, file, l + 1); !ok) return tl::unexpected(ok.error());
    }
  }
  if (const auto started = first_us ? startedAt(*first_us * 1e-6) : std::nullopt) {
    for (SensorReader& s : readers) s.sensor.recording.metadata.emplace_back("started", *started);
  }
  return finishAll(readers, file);
}

// The older APDM layout: "Test Name:", "Sample Rate:,128,Hz", then "Label/Quantity/Axis" column names and
// a row of units; time in seconds.
Result<std::vector<ExportedSensor>> parseApdmLabelled(const std::vector<std::string_view>& lines,
                                                      const std::string& file) {
  std::size_t header = 0;
  std::optional<double> rate;
  for (; header < lines.size() && !lines[header].starts_with("Time,"); ++header) {
    const auto fields = splitFields(lines[header]);
    if (fields.size() > 1 && trim(fields[0]) == "Sample Rate:") rate = fieldNumber(trim(fields[1]));
  }
  if (header + 2 >= lines.size()) return fail("an APDM export without its 'Time,...' header and units", file);
  const auto names = splitFields(lines[header]), units = splitFields(lines[header + 1]);
  std::vector<SensorReader> readers;
  for (std::size_t c = 1; c < names.size(); ++c) {
    const auto parts = splitFields(names[c], '/');
    if (parts.size() != 3) continue;
    const std::string label(trim(parts[0]));
    auto reader =
        std::find_if(readers.begin(), readers.end(), [&](const SensorReader& s) { return s.sensor.label == label; });
    if (reader == readers.end()) {
      readers.emplace_back();
      readers.back().sensor.label = label;
      describe(readers.back().sensor.recording, "APDM Mobility Lab export", "");
      reader = readers.end() - 1;
    }
    const std::string_view quantity = trim(parts[1]);
    const std::string_view unit = c < units.size() ? trim(units[c]) : std::string_view{};
    if (quantity == "Orientation") {
      if (const auto name = quaternionPart(trim(parts[2])))
        reader->columns.extra.push_back({*name, static_cast<int>(c)});
    }
    if (quantity == "Pressure" && unit == "kPa") reader->columns.extra.push_back({"pressure_kpa", static_cast<int>(c)});
    if (quantity == "Temperature" && unit == "deg C") {
      reader->columns.extra.push_back({"temperature_c", static_cast<int>(c)});
    }
    const int axis = axisIndex(trim(parts[2]));
    if (axis < 0) continue;
    Recording& r = reader->sensor.recording;
    auto place = [&](std::array<int, 3>& columns, Quantity q, Unit& declared) -> Result<void> {
      const auto parsed = parseUnit(q, unit);
      if (!parsed) return fail("unknown unit '" + std::string(unit) + "'", file, header + 2, c + 1);
      declared = *parsed;
      columns[static_cast<std::size_t>(axis)] = static_cast<int>(c);
      return {};
    };
    Result<void> ok;
    if (quantity == "Acceleration") ok = place(reader->columns.acc, Quantity::Acceleration, r.accUnit);
    if (quantity == "Angular Velocity") ok = place(reader->columns.gyr, Quantity::AngularRate, r.gyrUnit);
    if (quantity == "Magnetic Field") ok = place(reader->columns.mag, Quantity::MagneticField, r.magUnit);
    if (!ok) return tl::unexpected(ok.error());
  }
  if (readers.empty()) return fail("an APDM export without 'Label/Quantity/Axis' columns", file, header + 1);
  for (SensorReader& s : readers) {
    if (auto ok = requireChannels(s, file); !ok) return tl::unexpected(ok.error());
    s.sensor.recording.headerSampleRateHz = rate;
  }
  for (std::size_t l = header + 2; l < lines.size(); ++l) {
    if (trim(lines[l]).empty()) continue;
    const auto fields = splitFields(lines[l]);
    double time = 0;
    if (readCell(fields[0], time) != Cell::Number) return fail("not a time in seconds", file, l + 1, 1);
    for (SensorReader& s : readers) {
      if (auto ok = s.add(fields, time, file, l + 1); !ok) return tl::unexpected(ok.error());
    }
  }
  return finishAll(readers, file);
}

// Passo's name for an Xsens orientation column: Quat_q0..q3 (q0 the scalar), Roll / Pitch / Yaw (deg),
// Mat[i][j] (row i, column j of the rotation matrix).
std::optional<std::string> xsensExtra(std::string_view name) {
  if (name.size() == 7 && name.starts_with("Quat_q") && name[6] >= '0' && name[6] <= '3') {
    return std::string("orientation_") + "wxyz"[name[6] - '0'];
  }
  if (name == "Roll" || name == "Pitch" || name == "Yaw") return lowered(name) + "_deg";
  if (name.size() == 9 && name.starts_with("Mat[") && name[5] == ']' && name[6] == '[' && name[8] == ']' &&
      name[4] >= '1' && name[4] <= '3' && name[7] >= '1' && name[7] <= '3') {
    return std::string("orientation_m") + name[4] + name[7];
  }
  return std::nullopt;
}

// The one error the user can mend by giving the sample rate (needsSampleRate).
constexpr std::string_view kNeedsSampleRate =
    "the samples' times are unknown: the export has no SampleTimeFine in every row and no Update Rate in its header "
    "(export SampleTimeFine, or give the sample rate)";

// Xsens MT Manager: "//" lines (DeviceId, Update Rate), the column names, the rows. Time from
// SampleTimeFine (10 kHz ticks, wrapping at 2^32) where every row has it, else from PacketCounter (wrapping
// at 2^16) at the Update Rate. Acc_* m/s^2, Gyr_* rad/s, Mag_* normalised (arbitrary units).
Result<std::vector<ExportedSensor>> parseXsens(const std::vector<std::string_view>& lines, const std::string& file,
                                               std::optional<double> rateHz) {
  std::string device;
  std::optional<double> updateRate;
  std::size_t header = 0;
  for (; header < lines.size() && lines[header].starts_with("//"); ++header) {
    const std::string_view text = trim(lines[header].substr(2));
    if (text.starts_with("DeviceId:")) device = "Xsens " + std::string(trim(text.substr(9)));
    if (text.starts_with("Update Rate:")) {
      std::string_view value = trim(text.substr(12));
      if (value.ends_with("Hz")) value.remove_suffix(2);
      updateRate = fieldNumber(trim(value));
    }
  }
  if (header + 1 >= lines.size()) return fail("an Xsens export without column names and samples", file, header + 1);
  const std::string_view names = lines[header];
  const char delimiter = headerDelimiter(names);
  const auto columns = splitFields(names, delimiter);
  SensorReader reader;
  reader.sensor.label = device.empty() ? "Xsens" : device;
  describe(reader.sensor.recording, "Xsens MT Manager export", device);
  int counter = -1, fine = -1;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string_view name = trim(columns[c]);
    if (name == "PacketCounter") counter = static_cast<int>(c);
    if (name == "SampleTimeFine") fine = static_cast<int>(c);
    if (const auto extra = xsensExtra(name)) reader.columns.extra.push_back({*extra, static_cast<int>(c)});
    if (name.size() != 5 || name[3] != '_') continue;
    const int axis = axisIndex(name.substr(4));
    if (axis < 0) continue;
    const auto a = static_cast<std::size_t>(axis);
    if (name.starts_with("Acc")) reader.columns.acc[a] = static_cast<int>(c);
    if (name.starts_with("Gyr")) reader.columns.gyr[a] = static_cast<int>(c);
    if (name.starts_with("Mag")) reader.columns.mag[a] = static_cast<int>(c);
  }
  reader.sensor.recording.magUnit = Unit::ArbitraryMagnetic;
  if (auto ok = requireChannels(reader, file); !ok) return tl::unexpected(ok.error());

  std::vector<std::vector<std::string_view>> rows;
  bool everyFine = fine >= 0;
  for (std::size_t l = header + 1; l < lines.size(); ++l) {
    rows.push_back(trim(lines[l]).empty() ? std::vector<std::string_view>{} : splitFields(lines[l], delimiter));
    double v = 0;
    if (!rows.back().empty() &&
        (static_cast<std::size_t>(std::max(fine, 0)) >= rows.back().size() ||
         readCell(rows.back()[static_cast<std::size_t>(std::max(fine, 0))], v) != Cell::Number)) {
      everyFine = false;
    }
  }
  auto positive = [](std::optional<double> r) { return r && std::isfinite(*r) && *r > 0 ? r : std::nullopt; };
  const std::optional<double> rate = positive(rateHz) ? positive(rateHz) : positive(updateRate);
  if (!everyFine && counter < 0) {
    return fail(
        "the samples' times are unknown: the export has no SampleTimeFine in every row and no PacketCounter "
        "(export either of them)",
        file, header + 1);
  }
  if (!everyFine && !rate) return fail(std::string(kNeedsSampleRate), file, header + 1);
  reader.sensor.recording.headerSampleRateHz = rate;
  const int timeColumn = everyFine ? fine : counter;
  const double wrap = everyFine ? 4294967296.0 : 65536.0;
  const double tick_s = everyFine ? 1e-4 : 1.0 / *rate;
  double previous = -1, turns = 0, first = -1;  // first subtracted before scaling: exact tick counts
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].empty()) continue;
    const std::size_t line = header + 2 + i;
    double ticks = 0;
    const auto tc = static_cast<std::size_t>(timeColumn);
    if (tc >= rows[i].size() || readCell(rows[i][tc], ticks) != Cell::Number) {
      return fail(std::string(everyFine ? "SampleTimeFine" : "PacketCounter") + " is not a number", file, line, tc + 1);
    }
    if (previous >= 0 && ticks < previous) turns += wrap;  // the counter wrapped
    previous = ticks;
    if (first < 0) first = ticks;
    if (auto ok = reader.add(rows[i], (ticks + turns - first) * tick_s, file, line); !ok) {
      return tl::unexpected(ok.error());
    }
  }
  std::vector<SensorReader> readers{std::move(reader)};
  return finishAll(readers, file);
}

}  // namespace

bool needsSampleRate(const Error& error) {
  return error.message == kNeedsSampleRate;
}

bool isVendorExport(std::string_view text) {
  return text.starts_with("Format=7") || text.starts_with("Test Name:") || text.starts_with("// General information") ||
         text.starts_with("// Start Time") || text.starts_with("// MT Manager");
}

std::string placementOfLabel(std::string_view label) {
  const std::string l = lowered(label);
  const bool left = l.find("left") != std::string::npos, right = l.find("right") != std::string::npos;
  const std::string side = left != right ? (left ? "left" : "right") : "";
  auto has = [&](const char* word) { return l.find(word) != std::string::npos; };
  if (has("lumbar") || has("sacrum") || has("pelvis") || has("waist") || has("lower back")) return "waist";
  if (side.empty()) return {};
  if (has("foot")) return "foot_" + side;
  if (has("ankle") || has("shank") || has("shin") || has("tibia")) return "shank_" + side;
  if (has("thigh")) return "thigh_" + side;
  return {};
}

Result<std::vector<ExportedSensor>> parseVendorExport(std::string_view text, const std::string& fileName,
                                                      std::optional<double> rateHz) {
  const std::vector<std::string_view> lines = splitLines(text);
  if (text.starts_with("Format=7")) return parseApdmFormat7(lines, fileName);
  if (text.starts_with("Test Name:")) return parseApdmLabelled(lines, fileName);
  if (text.starts_with("//")) return parseXsens(lines, fileName, rateHz);
  return fail("not an APDM Mobility Lab or Xsens MT Manager export (its first line is neither's)", fileName, 1, 1);
}

Result<std::vector<ExportedSensor>> readVendorExport(const std::string& path, std::optional<double> rateHz) {
  auto text = readTextFile(path);
  if (!text) return tl::unexpected(text.error());
  return parseVendorExport(*text, path, rateHz);
}

}  // namespace passo
