// Any bytes as a recording CSV: an error or a recording, never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/recording_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto rec = passo::parseRecordingCsv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  if (rec) (void)passo::formatRecordingCsv(*rec);
  return 0;
}
