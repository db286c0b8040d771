// Any bytes as an APDM or Xsens export, and as a CSV of another layout read through a mapping of its columns
// (io/mapped_csv.h; timed by a column, and at a rate): an error or recordings, never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/mapped_csv.h"
#include "io/recording_csv.h"
#include "io/vendor_export.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto sensors =
      passo::parseVendorExport(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv", 100.0);
  if (sensors) {
    for (const passo::ExportedSensor& s : *sensors) (void)passo::formatRecordingCsv(s.recording);
  }
  passo::CsvMapping mapping;
  mapping.acc = {"acc_x", "acc_y", "acc_z"};
  mapping.gyr = {"gyr_x", "gyr_y", "gyr_z"};
  mapping.mag = {{"mag_x", "mag_y", "mag_z"}};
  for (const char* time : {"t", ""}) {
    mapping.time = time;
    mapping.rateHz = 100;
    auto mapped =
        passo::parseMappedCsv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv", mapping);
    if (mapped) (void)passo::formatRecordingCsv(*mapped);
  }
  return 0;
}
