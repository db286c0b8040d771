#include "io/ximu3_decoder.h"

#include <cmath>
#include <numbers>

#include "estimation/units.h"
#include "io/text_fields.h"

namespace passo {

namespace {
constexpr std::size_t kMaxLine = 256;
constexpr double kRadPerDeg = std::numbers::pi / 180;
constexpr double kMicroteslaPerGauss = 100;
}  // namespace

void Ximu3Decoder::feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) {
  for (const std::uint8_t byte : bytes) {
    const char c = static_cast<char>(byte);
    if (c == '\n') {
      line(m_line, out);
      m_line.clear();
      continue;
    }
    m_line.push_back(c);
    if (m_line.size() > kMaxLine) {  // not a line of this protocol
      m_stats.skippedBytes += m_line.size();
      m_line.clear();
    }
  }
}

void Ximu3Decoder::emitPending(std::vector<DeviceSample>& out) {
  if (!m_pendingInertial) return;
  out.push_back(m_pendingInertial->second);
  ++m_stats.frames;
  m_pendingInertial.reset();
}

void Ximu3Decoder::finish(std::vector<DeviceSample>& out) {
  emitPending(out);
}

void Ximu3Decoder::line(std::string_view text, std::vector<DeviceSample>& out) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  const auto f = splitFields(text);
  const bool inertial = f[0] == "I";
  const bool magnetic = f[0] == "M";
  if (!inertial && !magnetic) {
    // Another message type, or garbage: skipped either way, never a sample.
    if (f[0].size() != 1) m_stats.skippedBytes += text.size() + 1;
    return;
  }
  if (f.size() != (inertial ? 8u : 5u)) {
    ++m_stats.corrupted;
    return;
  }
  const auto clock = fieldUnsigned(f[1]);
  double v[6] = {};
  bool ok = clock.has_value();
  for (std::size_t i = 2; i < f.size() && ok; ++i) {
    const auto x = fieldNumber(f[i]);
    ok = x.has_value();
    if (ok) v[i - 2] = *x;
  }
  // Beyond the sensor's ranges (x-IMU3: 2000 deg/s, 16 g, 13 gauss), with margin: a corrupted digit.
  const double limit[2] = {inertial ? 4000.0 : 30.0, inertial ? 32.0 : 30.0};
  for (int i = 0; ok && i < (inertial ? 6 : 3); ++i) ok = std::abs(v[i]) <= limit[inertial && i >= 3 ? 1 : 0];
  if (!ok) {
    ++m_stats.corrupted;
    return;
  }
  if (!m_firstClock) m_firstClock = *clock;
  if (inertial) {
    emitPending(out);
    DeviceSample s;
    const std::uint64_t t = *clock;
    s.deviceTime_s = t >= *m_firstClock ? static_cast<double>(t - *m_firstClock) * 1e-6 : 0.0;
    s.gyr = Eigen::Vector3d(v[0], v[1], v[2]) * kRadPerDeg;
    s.acc = Eigen::Vector3d(v[3], v[4], v[5]) * kStandardGravity;
    if (m_pendingMag && m_pendingMag->first == *clock) {
      s.mag = m_pendingMag->second;
      m_pendingMag.reset();
      out.push_back(s);
      ++m_stats.frames;
    } else {
      m_pendingInertial = std::make_pair(*clock, s);
    }
    return;
  }
  const Eigen::Vector3d mag = Eigen::Vector3d(v[0], v[1], v[2]) * kMicroteslaPerGauss;
  if (m_pendingInertial && m_pendingInertial->first == *clock) {
    m_pendingInertial->second.mag = mag;
    emitPending(out);
  } else {
    m_pendingMag = std::make_pair(*clock, mag);
  }
}

}  // namespace passo
