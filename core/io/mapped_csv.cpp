#include "io/mapped_csv.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "io/text_fields.h"
#include "io/text_file.h"

namespace passo {

namespace {

// The first line that is not empty and not a '#' comment: its index, or lines.size().
std::size_t headerLine(const std::vector<std::string_view>& lines) {
  std::size_t h = 0;
  while (h < lines.size() && (trim(lines[h]).empty() || trim(lines[h]).front() == '#')) ++h;
  return h;
}

// The header's index of each named column; an error naming the first the header lacks.
Result<std::vector<std::size_t>> columnIndices(const std::vector<std::string_view>& header,
                                               const std::vector<std::string>& names, const std::string& file,
                                               std::size_t line) {
  std::vector<std::size_t> at;
  for (const std::string& name : names) {
    const auto it = std::find_if(header.begin(), header.end(), [&](std::string_view h) { return trim(h) == name; });
    if (it == header.end()) return fail("no column '" + name + "' in the header", file, line);
    at.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  return at;
}

// A column name as compared: lower case, letters and digits only, without a unit in brackets ("Acc X (g)"
// is "accx").
std::string plainName(std::string_view name) {
  std::string plain;
  for (char c : name) {
    if (c == '(' || c == '[') break;
    if (std::isalnum(static_cast<unsigned char>(c)))
      plain += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return plain;
}

// The three columns named one of `prefixes` followed by x, y and z; nothing unless all three are there.
std::optional<std::array<std::string, 3>> axesNamed(const std::vector<std::string>& columns,
                                                    std::initializer_list<std::string_view> prefixes) {
  for (std::string_view prefix : prefixes) {
    std::array<std::string, 3> found;
    for (const std::string& c : columns) {
      const std::string plain = plainName(c);
      for (int a = 0; a < 3; ++a) {
        if (plain.size() == prefix.size() + 1 && plain.starts_with(prefix) && plain.back() == "xyz"[a] &&
            found[static_cast<std::size_t>(a)].empty()) {
          found[static_cast<std::size_t>(a)] = c;
        }
      }
    }
    if (std::none_of(found.begin(), found.end(), [](const std::string& f) { return f.empty(); })) return found;
  }
  return std::nullopt;
}

}  // namespace

Result<std::vector<std::string>> mappedCsvColumns(std::string_view text, const std::string& file) {
  const auto lines = splitLines(text);
  const std::size_t header = headerLine(lines);
  if (header == lines.size()) return fail("empty file: no header line", file);
  std::vector<std::string> columns;
  for (std::string_view f : splitFields(lines[header], headerDelimiter(lines[header]))) columns.emplace_back(trim(f));
  return columns;
}

CsvMapping guessCsvMapping(std::string_view text) {
  CsvMapping m;
  const auto columns = mappedCsvColumns(text, "");
  if (!columns) return m;
  if (auto acc = axesNamed(*columns, {"acc", "accel", "acceleration", "accelerometer"})) m.acc = *acc;
  if (auto gyr = axesNamed(*columns, {"gyr", "gyro", "gyroscope", "angularrate", "rateofturn"})) m.gyr = *gyr;
  m.mag = axesNamed(*columns, {"mag", "magn", "magnetometer", "magneticfield"});
  for (const std::string& c : *columns) {
    const std::string plain = plainName(c);
    if (plain == "t" || plain.starts_with("time")) {
      m.time = c;
      const std::string unit = lowered(c);  // the whole name, its bracketed unit too: "time (ms)", "time_us"
      m.timeToSeconds = unit.find("us") != std::string::npos ? 1e-6 : unit.find("ms") != std::string::npos ? 1e-3 : 1;
      break;
    }
  }
  if (m.acc[0].empty() || m.gyr[0].empty()) return m;
  // The values, read as SI at an arbitrary rate, for the units.
  CsvMapping asRead = m;
  asRead.time.clear();
  asRead.rateHz = 100;
  asRead.mag.reset();
  const auto values = parseMappedCsv(text, "", asRead);
  if (!values || values->size() == 0) return m;
  std::vector<double> magnitudes;
  double fastest = 0;
  for (std::size_t k = 0; k < values->size(); ++k) {
    magnitudes.push_back(values->acc[k].norm());
    fastest = std::max(fastest, values->gyr[k].cwiseAbs().maxCoeff());
  }
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() / 2),
                   magnitudes.end());
  m.accUnit = magnitudes[magnitudes.size() / 2] < 3 ? Unit::StandardGravity : Unit::MetresPerSecond2;
  m.gyrUnit = fastest > 40 ? Unit::DegreesPerSecond : Unit::RadiansPerSecond;
  return m;
}

Result<Recording> parseMappedCsv(std::string_view text, const std::string& file, const CsvMapping& m) {
  if (m.time.empty() && !(m.rateHz && *m.rateHz > 0)) {
    return fail("the samples' times are unknown: map a time column or give the sample rate", file);
  }
  const auto lines = splitLines(text);
  const std::size_t header = headerLine(lines);
  if (header == lines.size()) return fail("empty file: no header line", file);
  const char delimiter = headerDelimiter(lines[header]);
  std::vector<std::string> names(m.acc.begin(), m.acc.end());
  names.insert(names.end(), m.gyr.begin(), m.gyr.end());
  if (m.mag) names.insert(names.end(), m.mag->begin(), m.mag->end());
  if (!m.time.empty()) names.push_back(m.time);
  auto columns = columnIndices(splitFields(lines[header], delimiter), names, file, header + 1);
  if (!columns) return tl::unexpected(columns.error());

  Recording r;
  r.accUnit = m.accUnit;
  r.gyrUnit = m.gyrUnit;
  r.magUnit = m.magUnit;
  r.headerSampleRateHz = m.rateHz;
  std::size_t row = 0, lost = 0;
  for (std::size_t l = header + 1; l < lines.size(); ++l) {
    const std::string_view line = lines[l];
    const std::size_t number = l + 1;
    if (trim(line).empty() || trim(line).front() == '#') continue;
    const auto fields = splitFields(line, delimiter);
    const std::size_t needed = *std::max_element(columns->begin(), columns->end()) + 1;
    if (fields.size() < needed) {
      if (l + 1 == lines.size() && text.back() != '\n') {
        // A file cut off in its last line (a copy interrupted, a logger's battery): the complete rows are the
        // recording; the fragment is dropped and said so.
        r.warnings.push_back(file + ":" + std::to_string(number) +
                             ": the last line is incomplete (file cut off?) and was ignored");
        break;
      }
      return fail(
          "short row: " + std::to_string(fields.size()) + " fields, the mapping reads " + std::to_string(needed), file,
          number, fields.size() + 1);
    }
    std::vector<double> values(columns->size(), NAN);
    bool missing = false;
    for (std::size_t i = 0; i < columns->size(); ++i) {
      const std::size_t c = (*columns)[i];
      const std::string_view cell = trim(fields[c]);
      if (isLostCell(cell)) {
        missing = true;
        continue;
      }
      const auto value = fieldNumber(cell);
      if (!value) return fail("not a number: '" + std::string(cell) + "'", file, number, c + 1);
      values[i] = *value;
    }
    // The time column's own value until the first sample's is taken from it (a logger's epoch milliseconds
    // keep their precision), in seconds after.
    const double t = m.time.empty() ? static_cast<double>(row) / *m.rateHz : values.back();
    ++row;
    if (missing || !std::isfinite(t)) {
      ++lost;
      continue;
    }
    if (!r.time_s.empty() && t < r.time_s.back()) {
      return fail("time goes backwards", file, number, (*columns).back() + 1);
    }
    r.time_s.push_back(t);
    r.acc.emplace_back(values[0], values[1], values[2]);
    r.gyr.emplace_back(values[3], values[4], values[5]);
    if (m.mag) r.mag.emplace_back(values[6], values[7], values[8]);
  }
  if (r.time_s.empty()) {
    return fail(lost == 0 ? "no samples: the header is the file's last line"
                          : "no samples: every row lacks a number in a mapped column",
                file, header + 1);
  }
  const double t0 = r.time_s.front();
  const double toSeconds = m.time.empty() ? 1.0 : m.timeToSeconds;
  for (double& t : r.time_s) t = (t - t0) * toSeconds;
  if (lost > 0) {
    r.warnings.push_back(std::to_string(lost) +
                         " rows with empty or NaN cells left out (lost samples: holes in the timing)");
  }
  return r;
}

Result<Recording> readMappedCsv(const std::string& path, const CsvMapping& mapping) {
  auto text = readTextFile(path);
  if (!text) return tl::unexpected(text.error());
  return parseMappedCsv(*text, path, mapping);
}

}  // namespace passo
