// The three serial protocols of interfaces.md: frames from the encoders (written from the same
// descriptions), decoded whole, byte by byte, through garbage, corruption and loss.
#include <gtest/gtest.h>

#include <random>

#include "io/protocol_decoder.h"
#include "io/protocol_encoder.h"

namespace passo {

namespace {

// Rounds each component to float32. Through a volatile: Debian 12's GCC 12 at -O2 vectorises
// double -> float -> double over two lanes into nothing (seen here: the x and y components came back
// unrounded, z rounded), so a plain cast is not to be trusted in this test.
double float32(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

Eigen::Vector3d float32(const Eigen::Vector3d& v) {
  return {float32(v.x()), float32(v.y()), float32(v.z())};
}

struct Truth {
  std::vector<DeviceSample> samples;
  std::vector<std::vector<std::uint8_t>> frames;  // one per sample (ximu3: both lines)
};

Truth makeStream(const std::string& protocol, int n, bool withMag) {
  Truth t;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0, 3);
  for (int k = 0; k < n; ++k) {
    DeviceSample s;
    s.seq = static_cast<std::uint64_t>(k);
    s.deviceTime_s = k * 0.005;
    s.acc = Eigen::Vector3d(g(rng), g(rng), 9.81 + g(rng));
    s.gyr = Eigen::Vector3d(g(rng), g(rng), g(rng));
    if (withMag) s.mag = Eigen::Vector3d(20 + g(rng), -5 + g(rng), -40 + g(rng));
    const auto timeUs = static_cast<std::uint64_t>(k) * 5000;
    std::vector<std::uint8_t> bytes;
    if (protocol == "imuline") {
      const std::string text = imulineFrame(static_cast<std::uint32_t>(k), timeUs, s.acc, s.gyr, s.mag);
      bytes.assign(text.begin(), text.end());
    } else if (protocol == "xbus") {
      bytes = xbusFrame(static_cast<std::uint16_t>(k), static_cast<std::uint32_t>(k * 50), s.acc, s.gyr, s.mag);
      s.acc = float32(s.acc);  // the wire carries float32
      s.gyr = float32(s.gyr);
      if (s.mag) s.mag = float32(*s.mag);
    } else {
      const std::string text = ximu3Frames(timeUs, s.acc, s.gyr, s.mag);
      bytes.assign(text.begin(), text.end());
      s.seq.reset();
    }
    t.samples.push_back(s);
    t.frames.push_back(bytes);
  }
  return t;
}

std::vector<std::uint8_t> join(const std::vector<std::vector<std::uint8_t>>& frames) {
  std::vector<std::uint8_t> all;
  for (const auto& f : frames) all.insert(all.end(), f.begin(), f.end());
  return all;
}

std::vector<DeviceSample> decode(const std::string& protocol, const std::vector<std::uint8_t>& bytes, std::size_t chunk,
                                 DecoderStats* stats = nullptr) {
  auto decoder = makeDecoder(protocol);
  std::vector<DeviceSample> out;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - i);
    (*decoder)->feed(std::span<const std::uint8_t>(bytes.data() + i, n), out);
  }
  (*decoder)->finish(out);
  if (stats) *stats = (*decoder)->stats();
  return out;
}

void expectSame(const std::vector<DeviceSample>& a, const std::vector<DeviceSample>& b, double tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR((a[i].acc - b[i].acc).norm(), 0, tolerance) << i;
    EXPECT_NEAR((a[i].gyr - b[i].gyr).norm(), 0, tolerance) << i;
    EXPECT_NEAR(a[i].deviceTime_s, b[i].deviceTime_s, 1e-9) << i;
    EXPECT_EQ(a[i].mag.has_value(), b[i].mag.has_value()) << i;
    if (a[i].mag && b[i].mag) {
      EXPECT_NEAR((*a[i].mag - *b[i].mag).norm(), 0, tolerance) << i;
    }
    EXPECT_EQ(a[i].seq, b[i].seq) << i;
  }
}

// Exact for imuline (shortest round-trip decimals) and xbus (float32 on the wire, compared as float32);
// ximu3 converts to deg/s, g and gauss and back.
double toleranceOf(const std::string& protocol) {
  return protocol == "ximu3" ? 1e-12 : 0.0;
}

}  // namespace

class Protocol : public ::testing::TestWithParam<std::string> {};

TEST_P(Protocol, DecodesEveryFrameExactly) {
  const Truth t = makeStream(GetParam(), 200, true);
  DecoderStats stats;
  const auto out = decode(GetParam(), join(t.frames), 1 << 20, &stats);
  expectSame(out, t.samples, toleranceOf(GetParam()));
  EXPECT_EQ(stats.frames, 200u);
  EXPECT_EQ(stats.corrupted, 0u);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_EQ(stats.skippedBytes, 0u);
}

TEST_P(Protocol, AnySplitGivesTheSameSamples) {
  const Truth t = makeStream(GetParam(), 60, true);
  const auto bytes = join(t.frames);
  const auto whole = decode(GetParam(), bytes, bytes.size());
  for (std::size_t chunk : {1u, 2u, 3u, 7u, 13u, 64u}) expectSame(decode(GetParam(), bytes, chunk), whole, 0.0);
}

TEST_P(Protocol, ResynchronisesAfterGarbage) {
  Truth t = makeStream(GetParam(), 50, false);
  std::mt19937 rng(7);
  std::vector<std::uint8_t> bytes;
  for (const auto& f : t.frames) {
    for (int i = 0; i < 17; ++i) bytes.push_back(static_cast<std::uint8_t>(rng() % 256));  // line noise
    bytes.push_back('\n');  // garbage ends a ximu3 "line"; binary noise for the others
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  DecoderStats stats;
  const auto out = decode(GetParam(), bytes, 5, &stats);
  // Every intact frame gets through; garbage may cost a frame only by forming a false one, never by
  // passing a wrong value: whatever comes out is a true sample.
  EXPECT_GE(out.size(), 49u);
  EXPECT_GT(stats.skippedBytes + stats.corrupted, 0u);
  for (const DeviceSample& s : out) {
    const auto match = std::find_if(t.samples.begin(), t.samples.end(), [&](const DeviceSample& x) {
      return (x.acc - s.acc).norm() <= 1e-9 && (x.gyr - s.gyr).norm() <= 1e-9;
    });
    EXPECT_NE(match, t.samples.end());
  }
}

TEST_P(Protocol, CorruptedFramesAreCountedAndDropped) {
  Truth t = makeStream(GetParam(), 40, false);
  // Flip one bit in the middle of frames 10 and 25 (inside a number or a float).
  for (const int k : {10, 25})
    t.frames[static_cast<std::size_t>(k)][t.frames[static_cast<std::size_t>(k)].size() / 2] ^= 0x04;
  DecoderStats stats;
  const auto out = decode(GetParam(), join(t.frames), 9, &stats);
  if (GetParam() == "ximu3") {
    // No checksum in x-IMU3 ASCII: a flipped digit is a wrong value nobody can see; a flipped
    // separator a line that fails to parse. Either way no crash and the rest is intact.
    EXPECT_GE(out.size(), 38u);
    return;
  }
  EXPECT_EQ(out.size(), 38u);
  EXPECT_EQ(stats.corrupted, 2u);
  for (const DeviceSample& s : out) EXPECT_NE(*s.seq, 10u);
}

TEST_P(Protocol, LostFramesAreCountedFromThePacketCounter) {
  if (GetParam() == "ximu3") GTEST_SKIP() << "x-IMU3 ASCII has no packet counter";
  Truth t = makeStream(GetParam(), 30, false);
  t.frames.erase(t.frames.begin() + 12, t.frames.begin() + 15);  // three frames never arrive
  DecoderStats stats;
  const auto out = decode(GetParam(), join(t.frames), 11, &stats);
  EXPECT_EQ(out.size(), 27u);
  EXPECT_EQ(stats.dropped, 3u);
  EXPECT_EQ(*out[12].seq, 15u);
}

INSTANTIATE_TEST_SUITE_P(All, Protocol, ::testing::Values("imuline", "xbus", "ximu3"));

TEST(Imuline, HeaderUnitsAreApplied) {
  // $IMUHDR with g and deg/s: the decoder converts to SI.
  std::string body = "IMUHDR,1,left-foot,200,acc=g,gyr=deg/s,mag=uT";
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char hex[4];
  std::snprintf(hex, sizeof hex, "%02X", x);
  std::string stream = "$" + body + "*" + hex + "\r\n" + imulineFrame(7, 1000, {0, 0, 1}, {90, 0, 0}, std::nullopt);
  auto decoder = makeDecoder("imuline");
  std::vector<DeviceSample> out;
  (*decoder)->feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(stream.data()), stream.size()),
                   out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].acc.z(), 9.80665);
  EXPECT_DOUBLE_EQ(out[0].gyr.x(), std::numbers::pi / 2);
}

TEST(Xbus, ExtendedLengthAndUnknownItems) {
  // A long message (LEN 0xFF + two bytes) with an unknown item before the inertial ones.
  std::vector<std::uint8_t> data;
  data.insert(data.end(), {0x20, 0x30, 250});  // an unknown XDI with a 250-byte payload
  data.insert(data.end(), 250, 0xAB);
  const auto frame = xbusFrame(3, 300, {1, 2, 3}, {0.1, 0.2, 0.3}, std::nullopt);
  // Rebuild with the unknown item first: payload = unknown + original payload.
  std::vector<std::uint8_t> payload(data);
  payload.insert(payload.end(), frame.begin() + 4, frame.end() - 1);
  std::vector<std::uint8_t> bytes{0xFA,
                                  0xFF,
                                  0x36,
                                  0xFF,
                                  static_cast<std::uint8_t>(payload.size() >> 8),
                                  static_cast<std::uint8_t>(payload.size() & 0xFF)};
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  unsigned sum = 0;
  for (std::size_t i = 1; i < bytes.size(); ++i) sum += bytes[i];
  bytes.push_back(static_cast<std::uint8_t>((0x100 - (sum & 0xFF)) & 0xFF));
  auto decoder = makeDecoder("xbus");
  std::vector<DeviceSample> out;
  (*decoder)->feed(bytes, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FLOAT_EQ(static_cast<float>(out[0].acc.y()), 2.0f);
  EXPECT_EQ(*out[0].seq, 3u);
}

TEST(Ximu3, MagnetometerBeforeInertialIsPairedToo) {
  const std::string stream = "M,5000,0.2,0.1,-0.4\r\nI,5000,1,2,3,0,0,1\r\nA,5000,ignored\r\nI,10000,1,2,3,0,0,1\r\n";
  auto decoder = makeDecoder("ximu3");
  std::vector<DeviceSample> out;
  (*decoder)->feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(stream.data()), stream.size()),
                   out);
  (*decoder)->finish(out);
  ASSERT_EQ(out.size(), 2u);
  ASSERT_TRUE(out[0].mag);
  EXPECT_DOUBLE_EQ(out[0].mag->x(), 20.0);  // 0.2 gauss
  EXPECT_FALSE(out[1].mag);
  EXPECT_DOUBLE_EQ(out[1].deviceTime_s, 0.005);
}

}  // namespace passo
