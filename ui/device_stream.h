#pragma once

#include <QObject>
#include <QString>

#include <vector>

#include "device/serial_session.h"

class QProcess;
class QThread;

namespace passo {

// A device streaming into a recording file while a page watches its samples: a serial port, or the
// simulated device (passo-imu-sim on a pseudo-terminal) playing a scenario. The Recording page records a
// walk through it, the calibration wizard each of its steps (the file is what the core then reads).
class DeviceStream : public QObject {
  Q_OBJECT

 public:
  // The simulated device's unit name (seed 1): its calibrations and recordings are stored under it.
  static constexpr const char* kSimulatedUnit = "passo-sim-unit-1";

  struct Source {
    QString port;  // empty: the simulated device
    QString protocol = QStringLiteral("imuline");
    QString scenario;  // the simulated device's scenario
    int rateHz = 200;
    double speed = 1;       // the simulated device faster than real time (tests)
    int seed = 1;           // the simulated device's unit (passo-sim-unit-<seed>): a second device is another unit
    double startEpoch = 0;  // the simulated walk starts at this wall-clock time (two devices, one walk); 0: now
  };

  explicit DeviceStream(QObject* parent = nullptr);
  ~DeviceStream() override;

  // `recording` says where the samples go (output, and optionally the workspace, patient, session,
  // placement); its port and protocol come from `source`.
  void start(const Source& source, SerialSession::Settings recording);
  void stop();  // finished() follows once the file is complete (nothing when no port was open yet)
  void addNote(const QString& text);  // a line in the recording, at this point
  [[nodiscard]] bool running() const { return m_session != nullptr || m_simulator != nullptr; }
  [[nodiscard]] bool recording() const { return m_session != nullptr; }
  [[nodiscard]] QString output() const { return m_settings.output; }
  [[nodiscard]] static QString simulatorProgram();
  // The sensor unit a source's calibrations and recordings are stored under: the simulated device's name,
  // or the unit on the port (sensorUnitOnPort: a USB sensor's serial number, else the port).
  [[nodiscard]] static QString unitOf(const Source& source);

 signals:
  void opened();  // the port is open and recording
  void samples(const std::vector<passo::DeviceSample>& samples);
  void statsChanged(const passo::LinkStats& stats);
  void finished(const QString& output);
  void failed(const QString& message);

 private:
  void open(const QString& port);
  void done();

  QProcess* m_simulator = nullptr;
  SerialSession* m_session = nullptr;
  QThread* m_worker = nullptr;
  SerialSession::Settings m_settings;
};

}  // namespace passo
