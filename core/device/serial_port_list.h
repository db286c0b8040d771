#pragma once

#include <QList>
#include <QString>

namespace passo {

// A serial port the clinician can pick: USB and Bluetooth SPP sensors show up as serial ports.
struct SerialPortEntry {
  QString portName;     // ttyUSB0
  QString systemPath;   // /dev/ttyUSB0
  QString description;  // "CP2102 USB to UART Bridge Controller"
  QString manufacturer;
  QString serialNumber;  // a USB device's own serial number; empty for a pty, a Bluetooth link, a UART
};

// The serial ports present now (QSerialPortInfo), sorted by name.
QList<SerialPortEntry> availableSerialPorts();

// The name a sensor unit's calibrations and recordings are stored under (the workspace's device, the
// recording's `# device:`). A USB sensor with a serial number of its own is named by its description and
// serial number, the same in whichever socket it is plugged (its port name changes: ttyUSB0 today, ttyUSB1
// tomorrow, and its calibration would be lost). Otherwise, and for the generic serial numbers cheap
// USB-serial bridges all share ("0001": made only of 0s and 1s), the port's path names it.
QString sensorUnitName(const SerialPortEntry& port);

// The unit on `port` (a name such as ttyUSB0 or a path) as sensorUnitName names it; the port itself when
// it is not among the ports present.
QString sensorUnitOnPort(const QString& port);

}  // namespace passo
