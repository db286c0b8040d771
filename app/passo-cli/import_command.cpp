// passo-cli import EXPORT [--sensor LABEL] [--rate HZ] [--placement P] -o REC.csv
// passo-cli import FILE.csv --acc X,Y,Z --acc-unit U --gyr X,Y,Z --gyr-unit U [--mag X,Y,Z --mag-unit U]
//                  [--time COLUMN [--time-unit s|ms|us] | --rate HZ] [--placement P] -o REC.csv
// One sensor of an APDM Mobility Lab or Xsens MT Manager export, or a CSV of another layout through an
// explicit mapping of its columns and units, as a Passo recording, which every other command (and the GUI)
// then reads.
#include <iostream>

#include "commands.h"
#include "io/mapped_csv.h"
#include "io/recording_csv.h"
#include "io/vendor_export.h"

namespace passo::cli {

namespace {

std::string labels(const std::vector<ExportedSensor>& sensors) {
  std::string out;
  for (const ExportedSensor& s : sensors) out += (out.empty() ? "'" : ", '") + s.label + "'";
  return out;
}

// The imported recording at --placement (when given) written to -o; its warnings and what was written said
// on stderr, after `label` (the export's sensor).
int writeImported(Recording recording, const std::string& label, const ImportOptions& o) {
  if (!o.placement.empty()) {
    if (!isKnownPlacement(o.placement)) return badInput("unknown placement '" + o.placement + "'");
    recording.placement = o.placement;
  }
  if (auto ok = writeRecordingCsv(recording, o.out); !ok) return badInput(ok.error().describe());
  for (const std::string& w : recording.warnings) std::cerr << "passo-cli: warning: " << w << '\n';
  std::cerr << "passo-cli: " << label << recording.size() << " samples"
            << (recording.placement.empty() ? " (no placement: give --placement)" : ", " + recording.placement)
            << " -> " << o.out << '\n';
  return kExitOk;
}

// The mapping the options give: every mapped channel's three columns and its unit, the time's source.
Result<CsvMapping> mappingOf(const ImportOptions& o) {
  CsvMapping m;
  auto channel = [](const char* option, const std::vector<std::string>& columns, const std::string& unitText,
                    Quantity q, std::array<std::string, 3>& into, Unit& unit) -> Result<void> {
    if (columns.size() != 3) return fail(std::string("--") + option + ": give its x,y,z columns");
    const auto parsed = parseUnit(q, unitText);
    if (!parsed) {
      return fail(std::string("--") + option +
                  "-unit: " + (unitText.empty() ? "give the unit of the columns" : "unknown unit '" + unitText + "'"));
    }
    std::copy(columns.begin(), columns.end(), into.begin());
    unit = *parsed;
    return {};
  };
  if (auto ok = channel("acc", o.acc, o.accUnit, Quantity::Acceleration, m.acc, m.accUnit); !ok) {
    return tl::unexpected(ok.error());
  }
  if (auto ok = channel("gyr", o.gyr, o.gyrUnit, Quantity::AngularRate, m.gyr, m.gyrUnit); !ok) {
    return tl::unexpected(ok.error());
  }
  if (!o.mag.empty()) {
    m.mag.emplace();
    if (auto ok = channel("mag", o.mag, o.magUnit, Quantity::MagneticField, *m.mag, m.magUnit); !ok) {
      return tl::unexpected(ok.error());
    }
  }
  if (o.time.empty() && o.rateHz <= 0) return fail("the samples' times: give --time COLUMN or --rate HZ");
  m.time = o.time;
  m.timeToSeconds = o.timeUnit == "ms" ? 1e-3 : o.timeUnit == "us" ? 1e-6 : 1.0;
  if (o.rateHz > 0) m.rateHz = o.rateHz;
  return m;
}

// A CSV of another layout through the mapping the options give.
int importMapped(const ImportOptions& o) {
  if (!o.sensor.empty()) return badInput("--sensor: a mapped CSV holds one sensor");
  auto mapping = mappingOf(o);
  if (!mapping) return badInput(mapping.error().describe());
  auto recording = readMappedCsv(o.file, *mapping);
  if (!recording) return badInput(recording.error().describe());
  return writeImported(std::move(*recording), "", o);
}

}  // namespace

int importExport(const ImportOptions& o) {
  if (!o.acc.empty() || !o.gyr.empty() || !o.mag.empty()) return importMapped(o);
  auto sensors = readVendorExport(o.file, o.rateHz > 0 ? std::optional<double>(o.rateHz) : std::nullopt);
  if (!sensors) return badInput(sensors.error().describe());
  const ExportedSensor* chosen = nullptr;
  for (const ExportedSensor& s : *sensors) {
    if (o.sensor.empty() ? sensors->size() == 1 : s.label == o.sensor) chosen = &s;
  }
  if (!chosen) {
    return badInput(o.file + ": " + (o.sensor.empty() ? "" : "no sensor '" + o.sensor + "': ") + "the export holds " +
                    std::to_string(sensors->size()) + " sensors (" + labels(*sensors) + "): choose one with --sensor");
  }
  return writeImported(chosen->recording, "'" + chosen->label + "': ", o);
}

}  // namespace passo::cli
