#include "device/serial_session.h"

#include <QFileInfo>

#include <chrono>

#include <vector>

#include "device/serial_port_list.h"
#include "io/calibration_json.h"

namespace passo {

SerialSession::SerialSession(Settings settings, QObject* parent) : QObject(parent), m_settings(std::move(settings)) {
  qRegisterMetaType<std::vector<passo::DeviceSample>>();  // queued to the GUI thread
}

SerialSession::~SerialSession() {
  (void)m_writer.close();
}

bool SerialSession::openPort() {
  m_port->setPortName(m_settings.port);
  m_port->setBaudRate(m_settings.baud);
  m_port->setDataBits(QSerialPort::Data8);
  m_port->setParity(QSerialPort::NoParity);
  m_port->setStopBits(QSerialPort::OneStop);
  m_port->setFlowControl(QSerialPort::NoFlowControl);
  m_stats.connected = m_port->open(QIODevice::ReadOnly);
  if (m_stats.connected) {
    m_deviceNode = QFileInfo(m_settings.port).canonicalFilePath();
    m_lastData = now();
  }
  return m_stats.connected;
}

bool SerialSession::openWorkspace() {
  auto ws = Workspace::open(m_settings.workspace.toStdString());
  if (!ws) {
    emit failed(QString::fromStdString(ws.error().describe()));
    return false;
  }
  // A recording a crash left unfinished is recovered first, never lost.
  if (auto unfinished = ws->unfinishedRecordings()) {
    for (const std::int64_t id : *unfinished) (void)ws->recoverRecording(id);
  }
  const std::string pseudonym = m_settings.patient.isEmpty() ? "unnamed" : m_settings.patient.toStdString();
  auto patients = ws->findPatients(pseudonym);
  std::int64_t patientId = 0;
  for (const Patient& p : patients ? *patients : std::vector<Patient>{}) {
    if (p.pseudonym == pseudonym) patientId = p.id;
  }
  if (patientId == 0) {
    Patient p;
    p.pseudonym = pseudonym;
    auto added = ws->addPatient(p);
    if (!added) {
      emit failed(QString::fromStdString(added.error().describe()));
      return false;
    }
    patientId = *added;
  }
  auto session = m_settings.sessionId > 0
                     ? Result<std::int64_t>(m_settings.sessionId)
                     : ws->addSession({0, patientId, "", m_settings.protocolName.toStdString(),
                                       m_settings.placement.toStdString(), unit().toStdString(), std::nullopt});
  auto recording = session ? ws->beginRecording(*session, m_settings.placement.toStdString(), unit().toStdString())
                           : Result<std::int64_t>(tl::unexpected(session.error()));
  if (!recording) {
    emit failed(QString::fromStdString(recording.error().describe()));
    return false;
  }
  m_recordingId = *recording;
  m_workspace.emplace(std::move(*ws));
  return true;
}

void SerialSession::start() {
  auto decoder = makeDecoder(m_settings.protocol.toStdString());
  if (!decoder) {
    emit failed(QString::fromStdString(decoder.error().describe()));
    return;
  }
  m_decoder = std::move(*decoder);
  m_port = new QSerialPort(this);
  m_tick = new QTimer(this);
  connect(m_port, &QSerialPort::readyRead, this, &SerialSession::onReadyRead);
  connect(m_port, &QSerialPort::errorOccurred, this, &SerialSession::onError);
  connect(m_tick, &QTimer::timeout, this, &SerialSession::onTick);
  m_clock.start();
  m_unit = m_settings.device.isEmpty() ? sensorUnitOnPort(m_settings.port) : m_settings.device;
  if (!openPort()) {
    emit failed(m_settings.port + ": " + m_port->errorString());
    return;
  }
  RecordingWriter::Header header;
  header.device = unit().toStdString();
  header.protocol = m_settings.protocol.toStdString();
  header.placement = m_settings.placement.toStdString();
  header.started = isoTimestampNow();
  header.magUnit = m_decoder->magUnit();
  header.withHostTime = true;
  if (auto ok = m_writer.open(m_settings.output.toStdString(), header); !ok) {
    emit failed(QString::fromStdString(ok.error().describe()));
    return;
  }
  if (!m_settings.workspace.isEmpty() && !openWorkspace()) return;
  m_tick->start(100);  // flush deadlines, statistics, reconnection attempts
}

void SerialSession::onReadyRead() {
  const QByteArray bytes = m_port->readAll();
  const auto readAt = std::chrono::steady_clock::now();
  const double wallClock = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  if (!bytes.isEmpty()) m_lastData = now();
  std::vector<DeviceSample> samples;
  m_decoder->feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                                static_cast<std::size_t>(bytes.size())),
                  samples);
  for (DeviceSample& s : samples) {
    m_deviceClock.observe(s.deviceTime_s, wallClock);
    s.hostTime_s = m_deviceClock.hostTime(s.deviceTime_s);
  }
  if (auto ok = m_writer.append(samples, now()); !ok) emit failed(QString::fromStdString(ok.error().describe()));
  if (m_workspace && !samples.empty()) {
    // One committed chunk per read: in the database as it arrives (WAL).
    if (auto ok = m_workspace->appendSamples(m_recordingId, samples); !ok) {
      emit failed(QString::fromStdString(ok.error().describe()));
    }
  }
  const DecoderStats& d = m_decoder->stats();
  m_stats.samples = d.frames;
  m_stats.corrupted = d.corrupted;
  m_stats.dropped = d.dropped;
  m_stats.skippedBytes = d.skippedBytes;
  if (!samples.empty()) {
    emit samplesArrived(samples,
                        std::chrono::duration_cast<std::chrono::nanoseconds>(readAt.time_since_epoch()).count());
  }
}

void SerialSession::onError(QSerialPort::SerialPortError error) {
  if (error != QSerialPort::ResourceError || m_stopping) return;
  linkLost();
}

void SerialSession::linkLost() {
  // Unplugged: keep the session, mark the gap, try again on each tick.
  m_port->close();
  m_stats.connected = false;
  (void)m_writer.note("link lost (device unplugged?)", now());
}

void SerialSession::onTick() {
  const double t = now();
  (void)m_writer.flushIfDue(t);
  // Silence is not enough to call a device gone (it may be stalled); its port vanishing or now naming
  // another device node (a USB re-enumeration, a new pseudo-terminal behind a link) is.
  if (m_stats.connected && !m_stopping && t - m_lastData > 1.0 &&
      QFileInfo(m_settings.port).canonicalFilePath() != m_deviceNode) {
    linkLost();
  }
  if (!m_stats.connected && !m_stopping && t - m_lastSecond >= 0.5) {
    if (openPort()) {
      ++m_stats.reconnections;
      (void)m_writer.note("link back", t);
    }
  }
  if (t - m_lastSecond >= 1.0) {
    m_stats.rateHz = static_cast<double>(m_stats.samples - m_samplesAtLastSecond) / (t - m_lastSecond);
    m_samplesAtLastSecond = m_stats.samples;
    m_lastSecond = t;
    emit statsChanged(m_stats);
  }
}

void SerialSession::addNote(const QString& text) {
  (void)m_writer.note(text.toStdString(), now());
}

void SerialSession::stop() {
  m_stopping = true;
  if (m_port && m_port->isOpen()) {
    onReadyRead();
    m_port->close();
  }
  if (m_tick) m_tick->stop();
  if (m_decoder) {
    std::vector<DeviceSample> rest;
    m_decoder->finish(rest);
    (void)m_writer.append(rest, now());
  }
  // The clock's final mapping (the best one: every sample seen), for aligning this recording with
  // another one made at the same time.
  m_deviceClock.finish();
  (void)m_writer.note("device_clock: " + m_deviceClock.note(), now());
  if (auto ok = m_writer.close(); !ok) emit failed(QString::fromStdString(ok.error().describe()));
  if (m_workspace) (void)m_workspace->finishRecording(m_recordingId);
  emit finished();
}

}  // namespace passo
