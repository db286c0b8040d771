// passo-cli import EXPORT [--sensor LABEL] [--rate HZ] [--placement P] -o REC.csv
// One sensor of an APDM Mobility Lab or Xsens MT Manager export as a Passo recording, which every other
// command (and the GUI) then reads.
#include <iostream>

#include "commands.h"
#include "io/recording_csv.h"
#include "io/vendor_export.h"

namespace passo::cli {

namespace {

std::string labels(const std::vector<ExportedSensor>& sensors) {
  std::string out;
  for (const ExportedSensor& s : sensors) out += (out.empty() ? "'" : ", '") + s.label + "'";
  return out;
}

}  // namespace

int importExport(const ImportOptions& o) {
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
  Recording recording = chosen->recording;
  if (!o.placement.empty()) {
    if (!isKnownPlacement(o.placement)) return badInput("unknown placement '" + o.placement + "'");
    recording.placement = o.placement;
  }
  if (auto ok = writeRecordingCsv(recording, o.out); !ok) return badInput(ok.error().describe());
  for (const std::string& w : recording.warnings) std::cerr << "passo-cli: warning: " << w << '\n';
  std::cerr << "passo-cli: '" << chosen->label << "': " << recording.size() << " samples"
            << (recording.placement.empty() ? " (no placement: give --placement)" : ", " + recording.placement)
            << " -> " << o.out << '\n';
  return kExitOk;
}

}  // namespace passo::cli
