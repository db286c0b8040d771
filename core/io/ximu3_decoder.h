#pragma once

#include <optional>
#include <string>

#include "io/protocol_decoder.h"

namespace passo {

// x-io x-IMU3 ASCII (interfaces.md): `I,<t_us>,<gx>,<gy>,<gz>,<ax>,<ay>,<az>` (deg/s, g) and
// `M,<t_us>,<mx>,<my>,<mz>` (gauss), one message a line; a magnetometer value joins the inertial sample of
// the same timestamp, whichever comes first. Other message types are ignored. The ASCII protocol has no
// checksum: a line is refused only when it does not parse or a value is beyond any x-IMU3's range.
class Ximu3Decoder : public ProtocolDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::vector<DeviceSample>& out) override;
  void finish(std::vector<DeviceSample>& out) override;

 private:
  void line(std::string_view text, std::vector<DeviceSample>& out);
  void emitPending(std::vector<DeviceSample>& out);

  std::string m_line;
  std::optional<std::uint64_t> m_firstClock;
  std::optional<std::pair<std::uint64_t, DeviceSample>> m_pendingInertial;
  std::optional<std::pair<std::uint64_t, Eigen::Vector3d>> m_pendingMag;
};

}  // namespace passo
