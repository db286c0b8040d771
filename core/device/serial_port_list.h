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
};

// The serial ports present now (QSerialPortInfo), sorted by name.
QList<SerialPortEntry> availableSerialPorts();

}  // namespace passo
