// Decoder throughput per protocol (MB/s of stream) on 10 s of simulated 1 kHz frames with magnetometer.
#include <benchmark/benchmark.h>

#include <string>

#include "io/protocol_decoder.h"
#include "io/protocol_encoder.h"

namespace {

std::vector<std::uint8_t> stream(const std::string& protocol) {
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 10000; ++k) {
    const Eigen::Vector3d acc(0.1 * k, -2.5, 9.81);
    const Eigen::Vector3d gyr(0.01, -0.2 * (k % 7), 1.5);
    const Eigen::Vector3d mag(21.5, -3.25, -44.0);
    const auto t = static_cast<std::uint64_t>(k) * 1000;
    if (protocol == "imuline") {
      const std::string f = passo::imulineFrame(static_cast<std::uint32_t>(k), t, acc, gyr, mag);
      bytes.insert(bytes.end(), f.begin(), f.end());
    } else if (protocol == "xbus") {
      const auto f = passo::xbusFrame(static_cast<std::uint16_t>(k), static_cast<std::uint32_t>(k * 10), acc, gyr, mag);
      bytes.insert(bytes.end(), f.begin(), f.end());
    } else {
      const std::string f = passo::ximu3Frames(t, acc, gyr, mag);
      bytes.insert(bytes.end(), f.begin(), f.end());
    }
  }
  return bytes;
}

void decode(benchmark::State& state, const std::string& protocol) {
  const std::vector<std::uint8_t> bytes = stream(protocol);
  std::vector<passo::DeviceSample> out;
  out.reserve(10000);
  for (auto _ : state) {
    auto decoder = passo::makeDecoder(protocol);
    out.clear();
    // In 256-byte reads, as a serial port delivers them.
    for (std::size_t i = 0; i < bytes.size(); i += 256) {
      (*decoder)->feed(std::span<const std::uint8_t>(bytes.data() + i, std::min<std::size_t>(256, bytes.size() - i)),
                       out);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes.size()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 10000);
}

void BM_DecodeImuline(benchmark::State& state) {
  decode(state, "imuline");
}
void BM_DecodeXbus(benchmark::State& state) {
  decode(state, "xbus");
}
void BM_DecodeXimu3(benchmark::State& state) {
  decode(state, "ximu3");
}
BENCHMARK(BM_DecodeImuline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeXbus)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecodeXimu3)->Unit(benchmark::kMillisecond);

}  // namespace
