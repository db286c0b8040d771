#include "device/serial_port_list.h"

#include <QSerialPortInfo>

#include <algorithm>

namespace passo {

QList<SerialPortEntry> availableSerialPorts() {
  QList<SerialPortEntry> ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    ports.append(SerialPortEntry{info.portName(), info.systemLocation(), info.description(), info.manufacturer()});
  }
  std::sort(ports.begin(), ports.end(),
            [](const SerialPortEntry& a, const SerialPortEntry& b) { return a.portName < b.portName; });
  return ports;
}

}  // namespace passo
