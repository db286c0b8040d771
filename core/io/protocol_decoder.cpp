#include "io/protocol_decoder.h"

#include "io/imuline_decoder.h"
#include "io/xbus_decoder.h"
#include "io/ximu3_decoder.h"

namespace passo {

std::uint64_t CounterUnwrapper::next(std::uint64_t raw, std::uint64_t& missed) {
  missed = 0;
  if (!m_started) {
    m_started = true;
    m_last = raw;
    return raw;
  }
  std::uint64_t step = 0;
  if (m_modulus == 0) {
    step = raw - m_last;
  } else {
    const std::uint64_t previous = m_last % m_modulus;
    step = (raw + m_modulus - previous) % m_modulus;
  }
  // A step of zero is a repeated frame; a huge one (more than half the range) a counter going back,
  // i.e. a device restart: neither counts as lost frames.
  if (step > 1 && (m_modulus == 0 || step < m_modulus / 2)) missed = step - 1;
  if (m_modulus != 0 && step >= m_modulus / 2) step = 1;
  m_last += step;
  return m_last;
}

std::uint64_t ClockUnwrapper::next(std::uint64_t raw) {
  if (m_started && raw < m_lastRaw && m_lastRaw - raw > m_modulus / 2 && raw < m_modulus) m_offset += m_modulus;
  m_started = true;
  m_lastRaw = raw;
  return raw + m_offset;
}

Result<std::unique_ptr<ProtocolDecoder>> makeDecoder(const std::string& protocol) {
  if (protocol == "imuline") return std::unique_ptr<ProtocolDecoder>(std::make_unique<ImulineDecoder>());
  if (protocol == "xbus") return std::unique_ptr<ProtocolDecoder>(std::make_unique<XbusDecoder>());
  if (protocol == "ximu3") return std::unique_ptr<ProtocolDecoder>(std::make_unique<Ximu3Decoder>());
  return fail("unknown protocol '" + protocol + "' (imuline, xbus or ximu3)");
}

}  // namespace passo
