// Any bytes as a calibration file: an error or a calibration, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/calibration_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto cal = passo::parseCalibrationJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  if (cal) (void)passo::calibrationJson(*cal).dump();
  return 0;
}
