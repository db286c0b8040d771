#pragma once

#include <QString>
#include <QWidget>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "device/serial_session.h"
#include "device_stream.h"
#include "estimation/live_gait.h"
#include "estimation/live_segment_strides.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace passo {

class LiveChart;

// Recording: pick a device (a serial port, or the simulated device: passo-imu-sim on a pseudo-terminal,
// so that everything can be tried without hardware), start, watch the live angular rate and the link's
// statistics, stop. Samples reach the recording file and the workspace as they arrive (SerialSession);
// the live plot keeps the last 10 s and redraws at most 25 times a second whatever the sample rate.
class RecordingPage : public QWidget {
  Q_OBJECT

 public:
  explicit RecordingPage(QWidget* parent = nullptr);
  ~RecordingPage() override;

  void refreshDevices();
  void setPatient(const QString& pseudonym) { m_patient = pseudonym; }
  void setSession(qint64 sessionId) { m_sessionId = sessionId; }
  [[nodiscard]] qint64 sessionId() const { return m_sessionId; }
  // Where the sensor is (foot_right, shank_left, waist, ...): written in the recording and the workspace,
  // and the simulated device walks that segment.
  void setPlacement(const QString& placement);
  [[nodiscard]] QString placement() const { return m_placement; }
  // A second sensor recorded at once (the other foot, the thigh of the shank's leg), on its own device, one
  // file each on one time base (each file's device clock); empty: one sensor.
  void setSecondPlacement(const QString& placement);
  [[nodiscard]] QString secondPlacement() const { return m_secondPlacement; }
  // The chosen device, for the calibration wizard.
  [[nodiscard]] QString devicePort() const;  // empty: the simulated device
  [[nodiscard]] QString protocol() const;
  // Starts recording from the chosen device for `seconds` (0: until stop()).
  void start();
  void stop();
  void selectSimulatedDevice();
  void setDuration(int seconds);
  void setSimulatorRate(int hz) { m_simulatorRate = hz; }
  void setSimulatorSpeed(double timesRealTime) { m_simulatorSpeed = timesRealTime; }  // tests
  // The session's test protocol: its instructions on screen and its usual duration.
  void setProtocol(const QString& protocol);
  void markWaypoint();
  // Paced walking: a beat at this cadence (steps/min; 0: off), recorded in the file.
  void setMetronome(int stepsPerMinute);
  [[nodiscard]] std::size_t liveStrides() const {
    return m_segmentCounter ? m_segmentCounter->strides() : m_counter.strides();
  }
  [[nodiscard]] int waypoints() const { return m_waypoints; }
  [[nodiscard]] int metronomeBeats() const { return m_beats; }

  [[nodiscard]] bool isRecording() const { return m_stream->recording() || m_secondStream->recording(); }
  [[nodiscard]] LinkStats stats() const { return m_lastStats; }
  [[nodiscard]] QString outputPath() const { return m_output; }
  [[nodiscard]] QString secondOutputPath() const { return m_secondOutput; }  // empty: one sensor
  [[nodiscard]] int livePointCount() const;
  [[nodiscard]] int redraws() const { return m_redraws; }

 signals:
  void recordingFinished(const QString& path);
  void message(const QString& text);

 private:
  void onOpened();
  void onSamples(const std::vector<passo::DeviceSample>& samples);
  void onStats(const passo::LinkStats& stats);
  void showStats();
  [[nodiscard]] static QString linkText(const passo::LinkStats& stats, quint64 lostBefore);
  [[nodiscard]] QString sourcesRefused(const DeviceStream::Source& first, const DeviceStream::Source& second) const;
  [[nodiscard]] static QString simulatedRefusal(const QString& placement);
  void streamEnded(bool first, bool opened);
  void redraw();

  QComboBox* m_device = nullptr;
  QComboBox* m_secondDevice = nullptr;
  QFormLayout* m_form = nullptr;
  QComboBox* m_protocol = nullptr;
  QSpinBox* m_duration = nullptr;
  QPushButton* m_start = nullptr;
  QPushButton* m_stop = nullptr;
  QLabel* m_statsLabel = nullptr;
  QLabel* m_elapsed = nullptr;
  QLabel* m_instructions = nullptr;
  QLabel* m_strideLabel = nullptr;
  QLabel* m_placementLabel = nullptr;
  QLabel* m_beat = nullptr;
  QSpinBox* m_cadence = nullptr;
  QTimer* m_metronome = nullptr;
  LiveStrideCounter m_counter;                               // a foot's
  std::optional<LiveSegmentStrideCounter> m_segmentCounter;  // a shank's, thigh's or lower back's
  int m_waypoints = 0;
  int m_simulatorRate = 200;
  double m_simulatorSpeed = 1;
  qint64 m_sessionId = 0;
  int m_beats = 0;
  LiveChart* m_gyroChart = nullptr;
  LiveChart* m_accChart = nullptr;
  LiveChart* m_magChart = nullptr;
  QTimer* m_redrawTimer = nullptr;
  QTimer* m_stopTimer = nullptr;

  DeviceStream* m_stream = nullptr;
  DeviceStream* m_secondStream = nullptr;
  bool m_firstRunning = false;
  bool m_secondRunning = false;
  QString m_output;
  QString m_secondOutput;
  QString m_secondPlacement;
  LinkStats m_secondStats;
  quint64 m_lostShown = 0;  // each link's losses when its statistics were last shown
  quint64 m_secondLostShown = 0;
  QString m_patient = QStringLiteral("unassigned");
  QString m_placement = QStringLiteral("foot_right");
  LinkStats m_lastStats;
  int m_redraws = 0;
};

}  // namespace passo
