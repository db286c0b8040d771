#pragma once

#include <string>

#include "io/protocol_decoder.h"

namespace passo {

// imuline (interfaces.md): `$IMU,<seq>,<t_us>,<ax>,<ay>,<az>,<gx>,<gy>,<gz>[,<mx>,<my>,<mz>]*<HH>\r\n`,
// HH the XOR of every byte between '$' and '*'; units from `$IMUHDR,1,<device>,<rate>,acc=..,gyr=..,mag=..`,
// SI without one.
class ImulineDecoder : public ProtocolDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) override;
  [[nodiscard]] const std::string& deviceId() const { return m_deviceId; }

 private:
  void line(std::string_view text, std::vector<DeviceSample>& out);
  bool header(std::string_view body);

  std::string m_line;
  bool m_inFrame = false;
  double m_accScale = 1;
  double m_gyrScale = 1;
  double m_magScale = 1;
  std::string m_deviceId;
  CounterUnwrapper m_seq{32};
  ClockUnwrapper m_clock{32};
  std::optional<std::uint64_t> m_firstClock;
};

}  // namespace passo
