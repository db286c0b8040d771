#include "io/recording_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include <fast_float/fast_float.h>

#include "io/number_text.h"
#include "io/text_fields.h"
#include "io/text_file.h"
#include "io/vendor_export.h"

namespace passo {

namespace {

constexpr std::array<std::string_view, 7> kRequiredColumns{"time_s", "acc_x", "acc_y", "acc_z",
                                                           "gyr_x",  "gyr_y", "gyr_z"};
constexpr std::array<std::string_view, 3> kMagColumns{"mag_x", "mag_y", "mag_z"};

// A byte-order mark, as spreadsheet programs write at the start of a UTF-8 file.
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

// Splits text into lines on LF, CRLF or a lone CR (old Mac files), so every line ending is accepted.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : m_text(text) {}

  bool next(std::string_view& line) {
    if (m_pos >= m_text.size()) return false;
    const std::size_t end = m_text.find_first_of("\r\n", m_pos);
    if (end == std::string_view::npos) {
      line = m_text.substr(m_pos);
      m_pos = m_text.size();
    } else {
      line = m_text.substr(m_pos, end - m_pos);
      m_pos = end + 1;
      if (m_text[end] == '\r' && m_pos < m_text.size() && m_text[m_pos] == '\n') ++m_pos;
    }
    ++m_number;
    return true;
  }
  [[nodiscard]] std::size_t number() const { return m_number; }
  // True when the line just read was the file's last and had no line ending.
  [[nodiscard]] bool atEndWithoutTerminator() const {
    return m_pos >= m_text.size() && !m_text.empty() && m_text.back() != '\n' && m_text.back() != '\r';
  }

 private:
  std::string_view m_text;
  std::size_t m_pos = 0;
  std::size_t m_number = 0;
};

std::optional<double> parseNumber(std::string_view cell) {
  double value = 0;
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first != last && *first == '+') ++first;  // fast_float rejects a leading '+'
  const auto result = fast_float::from_chars(first, last, value);
  if (result.ec != std::errc() || result.ptr != last) return std::nullopt;
  return value;
}

// "acc=m/s^2 gyr=rad/s mag=uT": whitespace-separated key=value pairs.
template <class Visit>
Result<void> forEachAssignment(std::string_view text, const std::string& file, std::size_t line,
                               std::size_t valueColumn, Visit visit) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
    if (pos >= text.size()) break;
    std::size_t end = text.find_first_of(" \t", pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view token = text.substr(pos, end - pos);
    const std::size_t eq = token.find('=');
    if (eq == std::string_view::npos) {
      return fail("expected key=value, found '" + std::string(token) + "'", file, line, valueColumn + pos);
    }
    auto ok = visit(token.substr(0, eq), token.substr(eq + 1), valueColumn + pos);
    if (!ok) return ok;
    pos = end;
  }
  return {};
}

struct HeaderState {
  Recording recording;
  bool sawMagUnit = false;
};

Result<void> parseUnits(HeaderState& state, std::string_view value, const std::string& file, std::size_t line,
                        std::size_t column) {
  return forEachAssignment(
      value, file, line, column, [&](std::string_view key, std::string_view text, std::size_t col) -> Result<void> {
        std::optional<Quantity> quantity;
        if (key == "acc") quantity = Quantity::Acceleration;
        if (key == "gyr") quantity = Quantity::AngularRate;
        if (key == "mag") quantity = Quantity::MagneticField;
        if (!quantity) return fail("unknown sensor '" + std::string(key) + "' in units", file, line, col);
        const std::optional<Unit> unit = parseUnit(*quantity, text);
        if (!unit) {
          return fail("unknown unit '" + std::string(text) + "' for " + std::string(key), file, line, col);
        }
        if (key == "acc") state.recording.accUnit = *unit;
        if (key == "gyr") state.recording.gyrUnit = *unit;
        if (key == "mag") state.recording.magUnit = *unit;
        return {};
      });
}

Result<void> parseNominalGain(HeaderState& state, std::string_view value, const std::string& file, std::size_t line,
                              std::size_t column) {
  return forEachAssignment(
      value, file, line, column, [&](std::string_view key, std::string_view text, std::size_t col) -> Result<void> {
        const std::optional<double> gain = parseNumber(text);
        if (!gain || !std::isfinite(*gain) || *gain == 0.0) {
          return fail("nominal gain is not a non-zero number: '" + std::string(text) + "'", file, line, col);
        }
        if (key == "acc") {
          state.recording.nominalGain.acc = gain;
        } else if (key == "gyr") {
          state.recording.nominalGain.gyr = gain;
        } else if (key == "mag") {
          state.recording.nominalGain.mag = gain;
        } else {
          return fail("unknown sensor '" + std::string(key) + "' in nominal_gain", file, line, col);
        }
        return {};
      });
}

// "# key: value" comment lines before the column header.
Result<void> parseHeaderLine(HeaderState& state, std::string_view line, const std::string& file,
                             std::size_t lineNumber) {
  const std::string_view body = trim(line.substr(1));
  const std::size_t colon = body.find(':');
  if (colon == std::string_view::npos) return {};  // a plain comment
  const std::string_view key = trim(body.substr(0, colon));
  const std::string_view value = trim(body.substr(colon + 1));
  const std::size_t valueColumn = static_cast<std::size_t>(value.data() - line.data()) + 1;
  if (key == "passo-recording") {
    if (value != "1") {
      return fail("unsupported passo-recording version '" + std::string(value) + "' (this program reads 1)", file,
                  lineNumber, valueColumn);
    }
  } else if (key == "sample_rate_hz") {
    const std::optional<double> rate = parseNumber(value);
    if (!rate || !std::isfinite(*rate) || *rate <= 0) {
      return fail("sample_rate_hz is not a positive number: '" + std::string(value) + "'", file, lineNumber,
                  valueColumn);
    }
    state.recording.headerSampleRateHz = rate;
  } else if (key == "units") {
    return parseUnits(state, value, file, lineNumber, valueColumn);
  } else if (key == "nominal_gain") {
    return parseNominalGain(state, value, file, lineNumber, valueColumn);
  } else if (key == "placement") {
    if (!value.empty() && !isKnownPlacement(std::string(value))) {
      return fail("unknown placement '" + std::string(value) + "'", file, lineNumber, valueColumn);
    }
    state.recording.placement = std::string(value);
  } else {
    state.recording.metadata.emplace_back(std::string(key), std::string(value));
  }
  return {};
}

// Where each known column sits in a row; extra columns are kept by name.
struct ColumnMap {
  std::array<std::size_t, 7> required{};
  std::optional<std::array<std::size_t, 3>> mag;
  std::vector<std::size_t> extraIndices;
  std::size_t count = 0;
};

Result<ColumnMap> parseColumnHeader(std::string_view line, Recording& recording, const std::string& file,
                                    std::size_t lineNumber) {
  if (line.find(',') == std::string_view::npos && line.find(';') != std::string_view::npos) {
    return fail("columns are separated by ';': a Passo recording uses ',' and a '.' decimal point", file, lineNumber);
  }
  const std::string_view firstCell = trim(line.substr(0, line.find(',')));
  if (parseNumber(firstCell)) {
    return fail("no column header: the first line holds numbers (expected time_s,acc_x,...)", file, lineNumber);
  }
  std::vector<std::string_view> names;
  std::vector<std::size_t> columns;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    names.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    columns.push_back(start + 1);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  ColumnMap map;
  map.count = names.size();
  auto find = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
  };
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) return fail("empty column name", file, lineNumber, columns[i]);
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
        names.begin() + static_cast<std::ptrdiff_t>(i)) {
      return fail("duplicate column '" + std::string(names[i]) + "'", file, lineNumber, columns[i]);
    }
  }
  for (std::size_t k = 0; k < kRequiredColumns.size(); ++k) {
    const auto index = find(kRequiredColumns[k]);
    if (!index) {
      return fail("missing column '" + std::string(kRequiredColumns[k]) +
                      "' (a Passo recording needs time_s, acc_x..z, gyr_x..z)",
                  file, lineNumber);
    }
    map.required[k] = *index;
  }
  std::array<std::optional<std::size_t>, 3> mag{find(kMagColumns[0]), find(kMagColumns[1]), find(kMagColumns[2])};
  const auto present = std::count_if(mag.begin(), mag.end(), [](const auto& m) { return m.has_value(); });
  if (present == 3) {
    map.mag = std::array<std::size_t, 3>{*mag[0], *mag[1], *mag[2]};
  } else if (present != 0) {
    return fail("mag_x, mag_y and mag_z must be present together", file, lineNumber);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const bool known = std::find(map.required.begin(), map.required.end(), i) != map.required.end() ||
                       (map.mag && std::find(map.mag->begin(), map.mag->end(), i) != map.mag->end());
    if (!known) {
      map.extraIndices.push_back(i);
      recording.extraColumns.push_back(ExtraColumn{std::string(names[i]), {}});
    }
  }
  return map;
}

// Splits a data row into its cells and converts each; errors name line and column.
Result<void> parseRow(std::string_view line, std::size_t lineNumber, const ColumnMap& map, const std::string& file,
                      std::vector<double>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    const std::string_view cell = trim(line.substr(start, end - start));
    const std::size_t column = cells.size() + 1;
    if (cells.size() >= map.count) {
      return fail("row has more cells than the header's " + std::to_string(map.count) + " columns", file, lineNumber,
                  column);
    }
    const std::optional<double> value = parseNumber(cell);
    if (!value) {
      return fail(cell.empty() ? std::string("empty cell") : "not a number: '" + std::string(cell) + "'", file,
                  lineNumber, column);
    }
    if (!std::isfinite(*value)) {
      return fail("not a finite number: '" + std::string(cell) + "'", file, lineNumber, column);
    }
    if (std::abs(*value) > kLargestPlausibleValue) {
      return fail("value out of range: '" + std::string(cell) + "' (no sensor or clock reports beyond 1e12)", file,
                  lineNumber, column);
    }
    cells.push_back(*value);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (cells.size() != map.count) {
    return fail("row has " + std::to_string(cells.size()) + " cells, the header has " + std::to_string(map.count), file,
                lineNumber, cells.size() + 1);
  }
  return {};
}

}  // namespace

Result<Recording> parseRecordingCsv(std::string_view text, const std::string& fileName) {
  if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
  if (text.empty()) return fail("empty file", fileName);
  if (isVendorExport(text)) {
    return fail(
        "an APDM Mobility Lab or Xsens MT Manager export, not a Passo recording: import it first "
        "(passo-cli import, or File > Import in Passo)",
        fileName, 1, 1);
  }
  if (text.find('\0') != std::string_view::npos) {
    return fail("binary data: not a text CSV file", fileName,
                1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find('\0')), '\n'));
  }
  HeaderState state;
  LineReader lines(text);
  std::string_view line;
  std::optional<ColumnMap> map;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    if (line.front() == '#') {
      auto ok = parseHeaderLine(state, line, fileName, lines.number());
      if (!ok) return tl::unexpected(ok.error());
      continue;
    }
    auto parsed = parseColumnHeader(line, state.recording, fileName, lines.number());
    if (!parsed) return tl::unexpected(parsed.error());
    map = std::move(*parsed);
    break;
  }
  if (!map) return fail("no column header line (time_s,acc_x,...)", fileName, lines.number());

  Recording& rec = state.recording;
  const std::size_t estimate = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  rec.time_s.reserve(estimate);
  rec.acc.reserve(estimate);
  rec.gyr.reserve(estimate);
  if (map->mag) rec.mag.reserve(estimate);

  std::vector<double> cells;
  cells.reserve(map->count);
  const auto& r = map->required;
  while (lines.next(line)) {
    if (trim(line).empty()) continue;
    if (line.front() == '#') {
      // A note written during the recording (a lost and restored link): kept, in order, as metadata.
      const std::string_view body = trim(line.substr(1));
      const std::size_t colon = body.find(':');
      const std::string_view key = colon == std::string_view::npos ? "note" : trim(body.substr(0, colon));
      const std::string_view value = colon == std::string_view::npos ? body : trim(body.substr(colon + 1));
      rec.metadata.emplace_back(
          std::string(key),
          std::string(value) + " (at " + std::to_string(rec.time_s.empty() ? 0.0 : rec.time_s.back()) + " s)");
      continue;
    }
    auto ok = parseRow(line, lines.number(), *map, fileName, cells);
    if (!ok && lines.atEndWithoutTerminator()) {
      // A file cut off in the middle of its last line (a copy interrupted, a disk full): the complete lines
      // are the recording; the fragment is dropped and said so.
      rec.warnings.push_back(fileName + ":" + std::to_string(lines.number()) +
                             ": the last line is incomplete (file cut off?) and was ignored");
      break;
    }
    if (!ok) return tl::unexpected(ok.error());
    const double t = cells[r[0]];
    if (!rec.time_s.empty() && t < rec.time_s.back()) {
      return fail("time goes backwards: " + std::to_string(t) + " s after " + std::to_string(rec.time_s.back()) + " s",
                  fileName, lines.number(), r[0] + 1);
    }
    rec.time_s.push_back(t);
    rec.acc.emplace_back(cells[r[1]], cells[r[2]], cells[r[3]]);
    rec.gyr.emplace_back(cells[r[4]], cells[r[5]], cells[r[6]]);
    if (map->mag) rec.mag.emplace_back(cells[(*map->mag)[0]], cells[(*map->mag)[1]], cells[(*map->mag)[2]]);
    for (std::size_t e = 0; e < map->extraIndices.size(); ++e) {
      rec.extraColumns[e].values.push_back(cells[map->extraIndices[e]]);
    }
  }
  if (rec.time_s.empty()) return fail("no samples after the column header", fileName, lines.number());
  return std::move(rec);
}

Result<Recording> readRecordingCsv(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return tl::unexpected(text.error());
  return parseRecordingCsv(*text, path);
}

namespace {

void appendVector(std::string& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out += ',';
    appendNumber(out, v[i]);
  }
}

}  // namespace

std::string formatRecordingCsv(const Recording& rec) {
  std::string out;
  out.reserve(rec.size() * 96 + 512);
  out += "# passo-recording: 1\n";
  if (rec.headerSampleRateHz) {
    out += "# sample_rate_hz: ";
    appendNumber(out, *rec.headerSampleRateHz);
    out += '\n';
  }
  out += "# units: acc=";
  out += unitName(rec.accUnit);
  out += " gyr=";
  out += unitName(rec.gyrUnit);
  if (rec.hasMag()) {
    out += " mag=";
    out += unitName(rec.magUnit);
  }
  out += '\n';
  if (!rec.placement.empty()) out += "# placement: " + rec.placement + '\n';
  const NominalGain& g = rec.nominalGain;
  if (g.acc || g.gyr || g.mag) {
    out += "# nominal_gain:";
    auto gain = [&](const char* key, const std::optional<double>& value) {
      if (!value) return;
      out += ' ';
      out += key;
      out += '=';
      appendNumber(out, *value);
    };
    gain("acc", g.acc);
    gain("gyr", g.gyr);
    gain("mag", g.mag);
    out += '\n';
  }
  for (const auto& [key, value] : rec.metadata) out += "# " + key + ": " + value + '\n';

  out += "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z";
  if (rec.hasMag()) out += ",mag_x,mag_y,mag_z";
  for (const ExtraColumn& extra : rec.extraColumns) out += ',' + extra.name;
  out += '\n';
  for (std::size_t i = 0; i < rec.size(); ++i) {
    appendNumber(out, rec.time_s[i]);
    appendVector(out, rec.acc[i]);
    appendVector(out, rec.gyr[i]);
    if (rec.hasMag()) appendVector(out, rec.mag[i]);
    for (const ExtraColumn& extra : rec.extraColumns) {
      out += ',';
      appendNumber(out, extra.values[i]);
    }
    out += '\n';
  }
  return out;
}

Result<void> writeRecordingCsv(const Recording& recording, const std::string& path) {
  return writeFileAtomically(path, formatRecordingCsv(recording));
}

}  // namespace passo
