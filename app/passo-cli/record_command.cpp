// passo-cli record --port P --protocol imuline|xbus|ximu3 [--baud B] --duration S -o REC.csv
// The GUI's recording code (passo_device's SerialSession on a worker thread), without a window.
#include <QCoreApplication>
#include <QMetaObject>
#include <QThread>
#include <QTimer>

#include <iostream>

#include "commands.h"
#include "device/serial_session.h"

namespace passo::cli {

int record(const RecordOptions& o) {
  int argc = 1;
  char name[] = "passo-cli";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);

  SerialSession::Settings settings;
  settings.port = QString::fromStdString(o.port);
  settings.baud = o.baud;
  settings.protocol = QString::fromStdString(o.protocol);
  settings.output = QString::fromStdString(o.output);
  settings.workspace = QString::fromStdString(o.workspace);
  settings.patient = QString::fromStdString(o.patient);
  auto* session = new SerialSession(settings);
  QThread worker;
  session->moveToThread(&worker);
  QObject::connect(&worker, &QThread::finished, session, &QObject::deleteLater);

  int exitCode = kExitOk;
  QObject::connect(session, &SerialSession::failed, &app, [&](const QString& message) {
    std::cerr << "passo-cli: " << message.toStdString() << '\n';
    exitCode = kExitBadInput;
    QMetaObject::invokeMethod(session, &SerialSession::stop, Qt::QueuedConnection);
  });
  QObject::connect(session, &SerialSession::statsChanged, &app, [](const LinkStats& s) {
    std::cerr << "passo-cli: " << s.samples << " samples, " << s.rateHz << " Hz, " << s.dropped << " dropped, "
              << s.corrupted << " corrupted" << (s.connected ? "" : ", DISCONNECTED") << '\n';
  });
  QObject::connect(session, &SerialSession::finished, &app, [&] {
    const LinkStats s = session->stats();
    std::cerr << "passo-cli: recorded " << s.samples << " samples to " << o.output << " (" << s.dropped << " dropped, "
              << s.corrupted << " corrupted, " << s.reconnections << " reconnections)\n";
    app.quit();
  });
  worker.start();
  QMetaObject::invokeMethod(session, &SerialSession::start, Qt::QueuedConnection);
  QTimer::singleShot(static_cast<int>(o.duration * 1000), &app,
                     [session] { QMetaObject::invokeMethod(session, &SerialSession::stop, Qt::QueuedConnection); });
  QCoreApplication::exec();
  worker.quit();
  worker.wait();
  return exitCode;
}

}  // namespace passo::cli
