#pragma once

#include <vector>

#include "io/protocol_decoder.h"

namespace passo {

// Xsens MTData2 (message 0x36) in measurement mode (interfaces.md): 0xFA 0xFF 0x36 LEN DATA CS, LEN 0xFF
// announcing a two-byte length; BID+MID+LEN+DATA+CS = 0 mod 256. DATA: (XDI u16, size u8, payload),
// big-endian: 0x1020 PacketCounter u16, 0x1060 SampleTimeFine u32 (10 kHz), 0x4020 Acceleration,
// 0x8020 RateOfTurn, 0xC020 MagneticField (3 float32 each; m/s^2, rad/s, au). Other items and
// messages are skipped.
class XbusDecoder : public ProtocolDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) override;
  [[nodiscard]] std::string magUnit() const override { return "au"; }

 private:
  void message(const std::uint8_t* data, std::size_t length, std::vector<DeviceSample>& out);

  std::vector<std::uint8_t> m_buffer;
  CounterUnwrapper m_counter{16};
  ClockUnwrapper m_clock{32};
  std::optional<std::uint64_t> m_firstClock;
};

}  // namespace passo
