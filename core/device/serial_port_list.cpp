#include "device/serial_port_list.h"

#include <QFileInfo>
#include <QSerialPortInfo>

#include <algorithm>

namespace passo {

QList<SerialPortEntry> availableSerialPorts() {
  QList<SerialPortEntry> ports;
  for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
    ports.append(SerialPortEntry{info.portName(), info.systemLocation(), info.description(), info.manufacturer(),
                                 info.serialNumber()});
  }
  std::sort(ports.begin(), ports.end(),
            [](const SerialPortEntry& a, const SerialPortEntry& b) { return a.portName < b.portName; });
  return ports;
}

QString sensorUnitName(const SerialPortEntry& port) {
  const QString serial = port.serialNumber.trimmed();
  const bool generic = std::all_of(serial.begin(), serial.end(), [](QChar c) { return c == u'0' || c == u'1'; });
  if (serial.isEmpty() || generic) return port.systemPath.isEmpty() ? port.portName : port.systemPath;
  const QString maker = port.description.trimmed().isEmpty() ? port.manufacturer.trimmed() : port.description.trimmed();
  return maker.isEmpty() ? serial : maker + u' ' + serial;
}

QString sensorUnitOnPort(const QString& port) {
  const QString resolved = QFileInfo(port).canonicalFilePath();
  for (const SerialPortEntry& entry : availableSerialPorts()) {
    if (entry.portName == port || entry.systemPath == port ||
        (!resolved.isEmpty() && QFileInfo(entry.systemPath).canonicalFilePath() == resolved)) {
      return sensorUnitName(entry);
    }
  }
  return port;
}

}  // namespace passo
