// Any bytes as an APDM or Xsens export: an error or sensors' recordings, never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/recording_csv.h"
#include "io/vendor_export.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto sensors =
      passo::parseVendorExport(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv", 100.0);
  if (sensors) {
    for (const passo::ExportedSensor& s : *sensors) (void)passo::formatRecordingCsv(s.recording);
  }
  return 0;
}
