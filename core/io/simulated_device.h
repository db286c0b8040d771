#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "io/device_sample.h"

namespace passo {

// What passo-imu-sim sends: a source of samples (the simulator or a recording) as frames of a protocol,
// with the faults of a real link injected on purpose (interfaces.md protocols; the recording issue's
// fault list): garbage between frames, corrupted frames, dropped frames.
struct DeviceFaults {
  double garbageProbability = 0;  // chance of a burst of random bytes before a frame
  double corruptProbability = 0;  // chance a frame has one byte flipped
  double dropProbability = 0;     // chance a frame is not sent at all
  std::uint64_t seed = 1;
};

class SimulatedDevice {
 public:
  SimulatedDevice(std::string protocol, std::vector<DeviceSample> samples, double rateHz, DeviceFaults faults,
                  std::string deviceId = "passo-sim");
  static Result<void> checkProtocol(const std::string& protocol);

  // The bytes of the next sample (with the header first for imuline), looping over the source with the
  // clock and counter running on. Returns false for a frame dropped on purpose (nothing to send).
  bool next(std::vector<std::uint8_t>& bytes);
  [[nodiscard]] std::uint64_t sent() const { return m_index; }
  [[nodiscard]] double rateHz() const { return m_rate; }

 private:
  std::string m_protocol;
  std::vector<DeviceSample> m_samples;
  double m_rate;
  DeviceFaults m_faults;
  std::string m_deviceId;
  std::mt19937_64 m_rng;
  std::uint64_t m_index = 0;
};

}  // namespace passo
