#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QSerialPort>
#include <QString>
#include <QTimer>

#include <memory>

#include "io/device_clock.h"
#include "io/protocol_decoder.h"
#include "io/recording_writer.h"
#include "io/workspace.h"

namespace passo {

// The link's health, as the recording screen and `passo-cli record` report it.
struct LinkStats {
  quint64 samples = 0;
  double rateHz = 0;  // over the last second
  quint64 corrupted = 0;
  quint64 dropped = 0;
  quint64 skippedBytes = 0;
  int reconnections = 0;
  bool connected = false;
};

// One device on one serial port, recorded to disk: QSerialPort (on whatever thread this object lives,
// a worker thread in the GUI), the protocol decoder, and the crash-safe RecordingWriter (every sample on
// disk within 0.5 s). An unplugged port (resource error) is reopened every half second; the session
// goes on and the gap is marked in the file. Queued calls only (QGroundControl's SerialLink model).
class SerialSession : public QObject {
  Q_OBJECT

 public:
  struct Settings {
    QString port;
    // The sensor unit, as its calibrations are stored in the workspace (calibrationsOf) and written in
    // the recording's `# device:`; empty: sensorUnitOnPort (a USB sensor's serial number, else the port).
    QString device;
    qint32 baud = 115200;
    QString protocol;
    QString output;
    QString placement;
    QString workspace;  // when set, samples also go to this workspace as they arrive
    QString patient;    // the patient's pseudonym there (created when new)
    QString protocolName = "free walk";
    qint64 sessionId = 0;  // the workspace session to record into; 0: a new one for the patient
  };

  explicit SerialSession(Settings settings, QObject* parent = nullptr);
  ~SerialSession() override;

  [[nodiscard]] LinkStats stats() const { return m_stats; }

 public slots:
  void start();
  void stop();
  // A line in the recording at this point (a way-point, the metronome's cadence), kept by readers.
  void addNote(const QString& text);

 signals:
  void statsChanged(const passo::LinkStats& stats);
  // Every batch of samples as decoded (after it went to the file), for live plots: `readNs` is
  // std::chrono::steady_clock when the bytes were read.
  void samplesArrived(const std::vector<passo::DeviceSample>& samples, qint64 readNs);
  void failed(const QString& message);
  void finished();

 private:
  // The sensor unit: the settings' device, else the unit on the port (sensorUnitOnPort), named at start.
  [[nodiscard]] QString unit() const { return m_unit; }
  void onReadyRead();
  void onError(QSerialPort::SerialPortError error);
  void onTick();
  void linkLost();
  bool openWorkspace();
  bool openPort();
  [[nodiscard]] double now() const { return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9; }

  Settings m_settings;
  QSerialPort* m_port = nullptr;
  QTimer* m_tick = nullptr;
  QElapsedTimer m_clock;
  std::unique_ptr<ProtocolDecoder> m_decoder;
  DeviceClock m_deviceClock;
  RecordingWriter m_writer;
  std::optional<Workspace> m_workspace;
  std::int64_t m_recordingId = 0;
  LinkStats m_stats;
  quint64 m_samplesAtLastSecond = 0;
  double m_lastSecond = 0;
  bool m_stopping = false;
  double m_lastData = 0;
  QString m_deviceNode;  // what the port name resolved to when opened
  QString m_unit;
};

}  // namespace passo

Q_DECLARE_METATYPE(std::vector<passo::DeviceSample>)
