#include "io/simulated_device.h"

#include <cmath>

#include "io/protocol_encoder.h"

namespace passo {

SimulatedDevice::SimulatedDevice(std::string protocol, std::vector<DeviceSample> samples, double rateHz,
                                 DeviceFaults faults, std::string deviceId)
    : m_protocol(std::move(protocol)),
      m_samples(std::move(samples)),
      m_rate(rateHz),
      m_faults(faults),
      m_deviceId(std::move(deviceId)),
      m_rng(faults.seed) {}

Result<void> SimulatedDevice::checkProtocol(const std::string& protocol) {
  if (protocol == "imuline" || protocol == "xbus" || protocol == "ximu3") return {};
  return fail("unknown protocol '" + protocol + "' (imuline, xbus or ximu3)");
}

bool SimulatedDevice::next(std::vector<std::uint8_t>& bytes) {
  bytes.clear();
  std::uniform_real_distribution<double> chance(0, 1);
  const std::uint64_t k = m_index++;
  const DeviceSample& s = m_samples[k % m_samples.size()];
  const auto timeUs = static_cast<std::uint64_t>(std::llround(static_cast<double>(k) * 1e6 / m_rate));
  if (m_protocol == "imuline" && k % 1000 == 0) {
    const std::string header = imulineHeader(m_deviceId, m_rate);  // sent at start and repeated
    bytes.insert(bytes.end(), header.begin(), header.end());
  }
  if (chance(m_rng) < m_faults.dropProbability) return !bytes.empty();
  if (chance(m_rng) < m_faults.garbageProbability) {
    const int n = 1 + static_cast<int>(m_rng() % 24);
    for (int i = 0; i < n; ++i) bytes.push_back(static_cast<std::uint8_t>(m_rng() % 256));
    if (m_protocol == "ximu3") bytes.push_back('\n');  // line noise ends with the line
  }
  std::vector<std::uint8_t> frame;
  if (m_protocol == "imuline") {
    const std::string text = imulineFrame(static_cast<std::uint32_t>(k), timeUs, s.acc, s.gyr, s.mag);
    frame.assign(text.begin(), text.end());
  } else if (m_protocol == "xbus") {
    frame = xbusFrame(static_cast<std::uint16_t>(k), static_cast<std::uint32_t>(timeUs / 100), s.acc, s.gyr, s.mag);
  } else {
    const std::string text = ximu3Frames(timeUs, s.acc, s.gyr, s.mag);
    frame.assign(text.begin(), text.end());
  }
  if (chance(m_rng) < m_faults.corruptProbability && frame.size() > 4) {
    frame[2 + m_rng() % (frame.size() - 4)] ^= static_cast<std::uint8_t>(1u << (m_rng() % 8));
  }
  bytes.insert(bytes.end(), frame.begin(), frame.end());
  return true;
}

}  // namespace passo
