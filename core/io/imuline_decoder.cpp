#include "io/imuline_decoder.h"

#include <cstdio>

#include "estimation/units.h"
#include "io/text_fields.h"

namespace passo {

namespace {

constexpr std::size_t kMaxLine = 512;

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

void ImulineDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) {
  for (const std::uint8_t byte : bytes) {
    const char c = static_cast<char>(byte);
    if (c == '$') {
      if (m_inFrame) ++m_stats.corrupted;  // a frame cut short by the next one
      m_inFrame = true;
      m_line.assign(1, c);
      continue;
    }
    if (!m_inFrame) {
      ++m_stats.skippedBytes;
      continue;
    }
    if (c == '\n') {
      line(m_line, out);
      m_inFrame = false;
      continue;
    }
    m_line.push_back(c);
    if (m_line.size() > kMaxLine) {  // no end in sight: garbage that began with '$'
      m_stats.skippedBytes += m_line.size();
      m_inFrame = false;
    }
  }
}

void ImulineDecoder::line(std::string_view text, std::vector<DeviceSample>& out) {
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  const std::size_t star = text.rfind('*');
  if (star == std::string_view::npos || star + 3 != text.size()) {
    ++m_stats.corrupted;
    return;
  }
  const int hi = hexDigit(text[star + 1]);
  const int lo = hexDigit(text[star + 2]);
  unsigned checksum = 0;
  for (std::size_t i = 1; i < star; ++i) checksum ^= static_cast<unsigned char>(text[i]);
  if (hi < 0 || lo < 0 || static_cast<unsigned>(hi * 16 + lo) != checksum) {
    ++m_stats.corrupted;
    return;
  }
  const std::string_view body = text.substr(1, star - 1);
  if (body.rfind("IMUHDR,", 0) == 0) {
    if (!header(body)) ++m_stats.corrupted;
    return;
  }
  const auto f = splitFields(body);
  if (f.empty() || f[0] != "IMU" || (f.size() != 9 && f.size() != 12)) {
    ++m_stats.corrupted;
    return;
  }
  const auto seq = fieldUnsigned(f[1]);
  const auto clock = fieldUnsigned(f[2]);
  double v[9] = {};
  bool ok = seq && clock;
  for (std::size_t i = 3; i < f.size() && ok; ++i) {
    const auto x = fieldNumber(f[i]);
    ok = x.has_value();
    if (ok) v[i - 3] = *x;
  }
  if (!ok) {
    ++m_stats.corrupted;
    return;
  }
  std::uint64_t missed = 0;
  DeviceSample s;
  s.seq = m_seq.next(*seq, missed);
  m_stats.dropped += missed;
  const std::uint64_t t = m_clock.next(*clock);
  if (!m_firstClock) m_firstClock = t;
  s.deviceTime_s = static_cast<double>(t - *m_firstClock) * 1e-6;
  s.acc = Eigen::Vector3d(v[0], v[1], v[2]) * m_accScale;
  s.gyr = Eigen::Vector3d(v[3], v[4], v[5]) * m_gyrScale;
  if (f.size() == 12) s.mag = Eigen::Vector3d(v[6], v[7], v[8]) * m_magScale;
  ++m_stats.frames;
  out.push_back(s);
}

bool ImulineDecoder::header(std::string_view body) {
  const auto f = splitFields(body);
  if (f.size() < 4 || f[1] != "1") return false;
  m_deviceId = std::string(f[2]);
  double acc = 1;
  double gyr = 1;
  double mag = 1;
  for (std::size_t i = 4; i < f.size(); ++i) {
    const std::size_t eq = f[i].find('=');
    if (eq == std::string_view::npos) return false;
    const std::string_view key = f[i].substr(0, eq);
    const std::string_view value = f[i].substr(eq + 1);
    const Quantity quantity = key == "acc"   ? Quantity::Acceleration
                              : key == "gyr" ? Quantity::AngularRate
                                             : Quantity::MagneticField;
    if (key != "acc" && key != "gyr" && key != "mag") return false;
    const auto unit = parseUnit(quantity, value);
    const auto factor = unit ? siFactor(*unit) : std::nullopt;
    if (!factor) return false;
    (key == "acc" ? acc : key == "gyr" ? gyr : mag) = *factor;
  }
  m_accScale = acc;
  m_gyrScale = gyr;
  m_magScale = mag;
  return true;
}

}  // namespace passo
