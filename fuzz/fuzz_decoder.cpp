// Any bytes on the serial line, in any split: samples or counted garbage, never a crash or a hang.
// The first byte chooses how the rest is split into reads, as a port would deliver it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "io/protocol_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  auto decoder = passo::makeDecoder(PASSO_FUZZ_PROTOCOL);
  const std::size_t chunk = 1 + data[0] % 64;
  std::vector<passo::DeviceSample> out;
  for (std::size_t i = 1; i < size; i += chunk) {
    (*decoder)->feed(std::span<const std::uint8_t>(data + i, std::min(chunk, size - i)), out);
  }
  (*decoder)->finish(out);
  return 0;
}
