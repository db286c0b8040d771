#include "io/xbus_decoder.h"

#include <bit>
#include <cstring>

namespace passo {

namespace {

constexpr std::uint8_t kPreamble = 0xFA;
constexpr std::uint8_t kBusId = 0xFF;
constexpr std::uint8_t kMtData2 = 0x36;
constexpr std::size_t kMaxLength = 2048;

std::uint32_t bigEndian(const std::uint8_t* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

float floatBigEndian(const std::uint8_t* p) {
  return std::bit_cast<float>(bigEndian(p, 4));
}

Eigen::Vector3d vectorBigEndian(const std::uint8_t* p) {
  return {floatBigEndian(p), floatBigEndian(p + 4), floatBigEndian(p + 8)};
}

}  // namespace

void XbusDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) {
  m_buffer.insert(m_buffer.end(), bytes.begin(), bytes.end());
  std::size_t pos = 0;
  while (true) {
    // Resynchronise on the preamble and bus id.
    std::size_t start = pos;
    while (start + 1 < m_buffer.size() && !(m_buffer[start] == kPreamble && m_buffer[start + 1] == kBusId)) ++start;
    if (start + 1 >= m_buffer.size()) {
      // Keep a trailing 0xFA: it may start a frame.
      const std::size_t keep = !m_buffer.empty() && start < m_buffer.size() && m_buffer[start] == kPreamble ? 1 : 0;
      m_stats.skippedBytes += m_buffer.size() - pos - keep;
      pos = m_buffer.size() - keep;
      break;
    }
    m_stats.skippedBytes += start - pos;
    pos = start;
    if (pos + 4 > m_buffer.size()) break;
    std::size_t header = 4;
    std::size_t length = m_buffer[pos + 3];
    if (length == 0xFF) {
      if (pos + 6 > m_buffer.size()) break;
      length = bigEndian(&m_buffer[pos + 4], 2);
      header = 6;
    }
    if (length > kMaxLength) {  // not a real frame: skip its preamble and look again
      ++m_stats.skippedBytes;
      ++pos;
      continue;
    }
    const std::size_t total = header + length + 1;
    if (pos + total > m_buffer.size()) break;  // wait for the rest
    unsigned sum = 0;
    for (std::size_t i = pos + 1; i < pos + total; ++i) sum += m_buffer[i];
    if ((sum & 0xFF) != 0) {
      ++m_stats.corrupted;  // a bad checksum: drop, resynchronise just past the preamble
      ++pos;
      continue;
    }
    if (m_buffer[pos + 2] == kMtData2) message(&m_buffer[pos + header], length, out);
    pos += total;
  }
  m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(pos));
}

void XbusDecoder::message(const std::uint8_t* data, std::size_t length, std::vector<DeviceSample>& out) {
  std::optional<std::uint32_t> counter;
  std::optional<std::uint32_t> fine;
  std::optional<Eigen::Vector3d> acc;
  std::optional<Eigen::Vector3d> gyr;
  std::optional<Eigen::Vector3d> mag;
  std::size_t i = 0;
  while (i + 3 <= length) {
    const std::uint32_t id = bigEndian(data + i, 2);
    const std::size_t size = data[i + 2];
    const std::uint8_t* payload = data + i + 3;
    if (i + 3 + size > length) {
      ++m_stats.corrupted;  // an item running past its message
      return;
    }
    if (id == 0x1020 && size == 2) counter = bigEndian(payload, 2);
    if (id == 0x1060 && size == 4) fine = bigEndian(payload, 4);
    if (id == 0x4020 && size == 12) acc = vectorBigEndian(payload);
    if (id == 0x8020 && size == 12) gyr = vectorBigEndian(payload);
    if (id == 0xC020 && size == 12) mag = vectorBigEndian(payload);
    i += 3 + size;
  }
  if (!acc || !gyr) return;  // a message without inertial data is not a sample
  if (!acc->allFinite() || !gyr->allFinite() || (mag && !mag->allFinite())) {
    ++m_stats.corrupted;
    return;
  }
  DeviceSample s;
  if (counter) {
    std::uint64_t missed = 0;
    s.seq = m_counter.next(*counter, missed);
    m_stats.dropped += missed;
  }
  if (fine) {
    const std::uint64_t t = m_clock.next(*fine);
    if (!m_firstClock) m_firstClock = t;
    s.deviceTime_s = static_cast<double>(t - *m_firstClock) / 10000.0;
  }
  s.acc = *acc;
  s.gyr = *gyr;
  s.mag = mag;
  ++m_stats.frames;
  out.push_back(s);
}

}  // namespace passo
