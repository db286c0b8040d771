#include "io/protocol_encoder.h"

#include <array>
#include <bit>
#include <charconv>
#include <cstdio>
#include <numbers>

#include "estimation/units.h"
#include "io/number_text.h"

namespace passo {

namespace {

void vector(std::string& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out += ',';
    appendNumber(out, v[i]);
  }
}

// "$" body "*HH\r\n", HH the XOR of the body's bytes.
std::string nmea(const std::string& body) {
  unsigned checksum = 0;
  for (const char c : body) checksum ^= static_cast<unsigned char>(c);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", checksum);
  return "$" + body + tail;
}

void bigEndian(std::vector<std::uint8_t>& out, std::uint32_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void item(std::vector<std::uint8_t>& out, std::uint16_t id, const Eigen::Vector3d& v) {
  bigEndian(out, id, 2);
  out.push_back(12);
  for (int i = 0; i < 3; ++i) bigEndian(out, std::bit_cast<std::uint32_t>(static_cast<float>(v[i])), 4);
}

}  // namespace

std::string imulineHeader(const std::string& deviceId, double rateHz) {
  std::string body = "IMUHDR,1," + deviceId + ",";
  appendNumber(body, rateHz);
  body += ",acc=m/s^2,gyr=rad/s,mag=uT";
  return nmea(body);
}

std::string imulineFrame(std::uint32_t seq, std::uint64_t timeUs, const Eigen::Vector3d& acc,
                         const Eigen::Vector3d& gyr, const std::optional<Eigen::Vector3d>& mag) {
  std::string body = "IMU," + std::to_string(seq) + "," + std::to_string(timeUs);
  vector(body, acc);
  vector(body, gyr);
  if (mag) vector(body, *mag);
  return nmea(body);
}

std::vector<std::uint8_t> xbusFrame(std::uint16_t counter, std::uint32_t sampleTimeFine, const Eigen::Vector3d& acc,
                                    const Eigen::Vector3d& gyr, const std::optional<Eigen::Vector3d>& mag) {
  std::vector<std::uint8_t> data;
  bigEndian(data, 0x1020, 2);
  data.push_back(2);
  bigEndian(data, counter, 2);
  bigEndian(data, 0x1060, 2);
  data.push_back(4);
  bigEndian(data, sampleTimeFine, 4);
  item(data, 0x4020, acc);
  item(data, 0x8020, gyr);
  if (mag) item(data, 0xC020, *mag);
  std::vector<std::uint8_t> frame{0xFA, 0xFF, 0x36};
  if (data.size() < 0xFF) {
    frame.push_back(static_cast<std::uint8_t>(data.size()));
  } else {
    frame.push_back(0xFF);
    bigEndian(frame, static_cast<std::uint32_t>(data.size()), 2);
  }
  frame.insert(frame.end(), data.begin(), data.end());
  unsigned sum = 0;
  for (std::size_t i = 1; i < frame.size(); ++i) sum += frame[i];
  frame.push_back(static_cast<std::uint8_t>((0x100 - (sum & 0xFF)) & 0xFF));
  return frame;
}

std::string ximu3Frames(std::uint64_t timeUs, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr,
                        const std::optional<Eigen::Vector3d>& mag) {
  std::string out = "I," + std::to_string(timeUs);
  vector(out, gyr * (180 / std::numbers::pi));
  vector(out, acc / kStandardGravity);
  out += "\r\n";
  if (mag) {
    out += "M," + std::to_string(timeUs);
    vector(out, *mag / 100);
    out += "\r\n";
  }
  return out;
}

}  // namespace passo
