#include "device_stream.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QProcess>
#include <QThread>

#include "device/serial_port_list.h"

namespace passo {

DeviceStream::DeviceStream(QObject* parent) : QObject(parent) {}

DeviceStream::~DeviceStream() {
  if (m_session) {
    QMetaObject::invokeMethod(m_session, &SerialSession::stop, Qt::BlockingQueuedConnection);
    m_worker->quit();
    m_worker->wait();
  }
  if (m_simulator) {
    m_simulator->disconnect(this);  // killed by us: its "crash" is not a failure to report
    m_simulator->kill();
    m_simulator->waitForFinished(2000);
  }
}

QString DeviceStream::simulatorProgram() {
  const QString fromEnvironment = qEnvironmentVariable("PASSO_IMU_SIM");
  if (!fromEnvironment.isEmpty()) return fromEnvironment;
  const QString dir = QCoreApplication::applicationDirPath();
  for (const QString& candidate : {dir + QStringLiteral("/passo-imu-sim"),                      // installed
                                   dir + QStringLiteral("/../passo-imu-sim/passo-imu-sim")}) {  // build tree
    if (QFileInfo(candidate).isExecutable()) return QFileInfo(candidate).absoluteFilePath();
  }
  return QStringLiteral("passo-imu-sim");  // on the PATH
}

QString DeviceStream::unitOf(const Source& source) {
  if (!source.port.isEmpty()) return sensorUnitOnPort(source.port);
  return QStringLiteral("passo-sim-unit-%1").arg(source.seed);  // seed 1: kSimulatedUnit
}

void DeviceStream::start(const Source& source, SerialSession::Settings recording) {
  if (running()) return;
  m_settings = std::move(recording);
  m_settings.protocol = source.protocol;
  if (m_settings.device.isEmpty()) m_settings.device = unitOf(source);
  if (!source.port.isEmpty()) {
    open(source.port);
    return;
  }
  // The simulated device prints its pseudo-terminal's path first.
  m_simulator = new QProcess(this);
  const QString protocol = source.protocol;
  connect(m_simulator, &QProcess::readyReadStandardOutput, this, [this] {
    if (m_session || !m_simulator->canReadLine()) return;
    open(QString::fromLocal8Bit(m_simulator->readLine()).trimmed());
  });
  connect(m_simulator, &QProcess::errorOccurred, this, [this](QProcess::ProcessError) {
    emit failed(tr("The simulated device could not start: %1").arg(m_simulator->errorString()));
  });
  connect(m_simulator, &QProcess::finished, this, [this](int code) {
    if (m_session || code == 0) return;  // stopped by us, or streaming already
    emit failed(tr("The simulated device stopped: %1")
                    .arg(QString::fromLocal8Bit(m_simulator->readAllStandardError()).trimmed()));
  });
  QStringList arguments{QStringLiteral("--protocol"), protocol,
                        QStringLiteral("--rate"),     QString::number(source.rateHz),
                        QStringLiteral("--scenario"), source.scenario,
                        QStringLiteral("--speed"),    QString::number(source.speed),
                        QStringLiteral("--seed"),     QString::number(source.seed)};
  if (source.startEpoch > 0) arguments << QStringLiteral("--start-epoch") << QString::number(source.startEpoch, 'f', 6);
  m_simulator->start(simulatorProgram(), arguments);
}

void DeviceStream::open(const QString& port) {
  SerialSession::Settings settings = m_settings;
  settings.port = port;
  m_session = new SerialSession(settings);
  m_worker = new QThread(this);
  m_session->moveToThread(m_worker);
  connect(m_worker, &QThread::finished, m_session, &QObject::deleteLater);
  connect(m_session, &SerialSession::samplesArrived, this,
          [this](const std::vector<DeviceSample>& s, qint64) { emit samples(s); });
  connect(m_session, &SerialSession::statsChanged, this, &DeviceStream::statsChanged);
  connect(m_session, &SerialSession::failed, this, &DeviceStream::failed);
  connect(m_session, &SerialSession::finished, this, &DeviceStream::done);
  m_worker->start();
  QMetaObject::invokeMethod(m_session, &SerialSession::start, Qt::QueuedConnection);
  emit opened();
}

void DeviceStream::addNote(const QString& text) {
  if (m_session) QMetaObject::invokeMethod(m_session, "addNote", Qt::QueuedConnection, Q_ARG(QString, text));
}

void DeviceStream::stop() {
  if (m_session) {
    QMetaObject::invokeMethod(m_session, &SerialSession::stop, Qt::QueuedConnection);
  } else if (m_simulator) {
    m_simulator->disconnect(this);  // its end is ours, not a failure to report
    m_simulator->kill();
    m_simulator->deleteLater();
    m_simulator = nullptr;
  }
}

void DeviceStream::done() {
  m_worker->quit();
  m_worker->wait();
  m_worker->deleteLater();
  m_worker = nullptr;
  m_session = nullptr;
  if (m_simulator) {
    m_simulator->disconnect(this);  // killed by us: its "crash" is not a failure to report
    m_simulator->kill();
    m_simulator->waitForFinished(2000);
    m_simulator->deleteLater();
    m_simulator = nullptr;
  }
  emit finished(m_settings.output);
}

}  // namespace passo
