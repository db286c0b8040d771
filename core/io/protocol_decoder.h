#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "io/device_sample.h"

namespace passo {

// A serial protocol decoder: a pure function of the bytes it is fed (no port, no clock), incremental
// (any split of a stream gives the same samples), resynchronising on the next frame after garbage or a
// corrupted frame, which is counted and never passed on (interfaces.md, "Device protocols").
class ProtocolDecoder {
 public:
  virtual ~ProtocolDecoder() = default;
  // Decodes what `bytes` completes and appends the samples to `out`.
  virtual void feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) = 0;
  // The end of the stream: emits a sample still waiting for its pair (ximu3's magnetometer line).
  virtual void finish(std::vector<DeviceSample>& out) { (void)out; }
  [[nodiscard]] const DecoderStats& stats() const { return m_stats; }
  [[nodiscard]] virtual std::string magUnit() const { return "uT"; }

 protected:
  DecoderStats m_stats;
};

// "imuline", "xbus" or "ximu3".
Result<std::unique_ptr<ProtocolDecoder>> makeDecoder(const std::string& protocol);

// Unwraps a counter of `bits` bits into a monotonic 64-bit count, and counts the values skipped.
class CounterUnwrapper {
 public:
  explicit CounterUnwrapper(int bits) : m_modulus(bits >= 64 ? 0 : (std::uint64_t{1} << bits)) {}
  // Returns the unwrapped value; `missed` gets how many values were skipped since the last one.
  std::uint64_t next(std::uint64_t raw, std::uint64_t& missed);

 private:
  std::uint64_t m_modulus;
  bool m_started = false;
  std::uint64_t m_last = 0;
};

// Unwraps a device clock that may be 32 bits wide (it wraps) or already 64: monotonic ticks.
class ClockUnwrapper {
 public:
  explicit ClockUnwrapper(int bits) : m_modulus(std::uint64_t{1} << bits) {}
  std::uint64_t next(std::uint64_t raw);

 private:
  std::uint64_t m_modulus;
  bool m_started = false;
  std::uint64_t m_offset = 0;
  std::uint64_t m_lastRaw = 0;
};

}  // namespace passo
