#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QScreen>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>

#include <QDate>

#include <algorithm>

#include "app_settings.h"
#include "audit_log_view.h"
#include "estimation/version.h"
#include "io/mapped_csv.h"
#include "io/recording_csv.h"
#include "io/text_file.h"
#include "io/vendor_export.h"
#include "io/workspace.h"

#include "calibration_page.h"
#include "csv_mapping_dialog.h"
#include "patient_page.h"
#include "recording_page.h"
#include "recording_pair.h"
#include "report_page.h"
#include "review_page.h"
#include "translations.h"
#include "workflow.h"
#include "workspace_location.h"

namespace passo {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Passo — gait assessment"));
  // 1400 x 860 where the screen has room; on a laptop's 1366 x 768 the window had run off the screen's
  // bottom and right edges: there it takes what the screen offers, less a title bar and frame (the
  // window's smallest, 884 x 664, fits it with a taskbar).
  const QSize preferred(1400, 860);
  const QScreen* screen = QGuiApplication::primaryScreen();
  resize(screen ? preferred.boundedTo(screen->availableGeometry().size() - QSize(16, 40)) : preferred);

  m_steps = new QListWidget;
  m_steps->setObjectName(QStringLiteral("workflowList"));
  m_steps->setMaximumWidth(230);
  QFont stepFont = m_steps->font();
  stepFont.setPointSizeF(stepFont.pointSizeF() * 1.25);  // large targets for a clinic
  m_steps->setFont(stepFont);
  m_steps->setSpacing(4);

  m_pages = new QStackedWidget;
  m_review = new ReviewPage;
  m_recording = new RecordingPage;
  for (WorkflowStep step : kWorkflowSteps) {
    QString title = workflowStepTitle(step);
    m_steps->addItem(title.replace(QStringLiteral("&&"), QStringLiteral("&")));
    switch (step) {
      case WorkflowStep::PatientSession:
        m_patients = new PatientPage;
        m_pages->addWidget(m_patients);
        break;
      case WorkflowStep::Calibration:
        m_calibration = new CalibrationPage([this] {
          DeviceStream::Source source;
          source.port = m_recording->devicePort();
          source.protocol = m_recording->protocol();
          return source;
        });
        m_pages->addWidget(m_calibration);
        break;
      case WorkflowStep::Recording: m_pages->addWidget(m_recording); break;
      case WorkflowStep::Review: m_pages->addWidget(m_review); break;
      case WorkflowStep::Report:
        m_report = new ReportPage(m_review);
        m_pages->addWidget(m_report);
        break;
    }
  }
  // As wide as its longest step ("Patient und Sitzung"), never squeezed to clip them.
  m_steps->setMinimumWidth(std::min(230, m_steps->sizeHintForColumn(0) + 2 * m_steps->frameWidth() + 12));
  connect(m_steps, &QListWidget::currentRowChanged, m_pages, &QStackedWidget::setCurrentIndex);

  auto* central = new QWidget;
  auto* layout = new QHBoxLayout(central);
  layout->addWidget(m_steps);
  layout->addWidget(m_pages, 1);
  setCentralWidget(central);

  buildMenus();
  statusBar()->showMessage(tr("Ready"));
  connect(m_recording, &RecordingPage::message, this, [this](const QString& text) { statusBar()->showMessage(text); });
  connect(m_review, &ReviewPage::message, this, [this](const QString& text) { statusBar()->showMessage(text); });
  connect(m_recording, &RecordingPage::recordingFinished, this, &MainWindow::openRecordedWalk);
  connect(m_patients, &PatientPage::message, this, [this](const QString& text) { statusBar()->showMessage(text); });
  // The guided path: a session started -> calibration -> recording -> review.
  connect(m_patients, &PatientPage::sessionStarted, this,
          [this](const Patient& patient, qint64 sessionId, const QString& protocol, const QString& placement,
                 const QString& secondPlacement) {
            m_recording->setPatient(QString::fromStdString(patient.pseudonym));
            BodyMeasures body;
            body.height_m = patient.height_m;
            body.legLength_m = patient.legLength_m;
            m_review->setPatient(patient.id, body);
            m_recording->setSession(sessionId);
            m_recording->setPlacement(placement);
            m_recording->setSecondPlacement(secondPlacement);
            m_recording->setProtocol(protocol);
            ReportContext context;
            context.patientId = QString::fromStdString(patient.pseudonym);
            if (patient.birthYear && (patient.sex == "female" || patient.sex == "male")) {
              context.demographics = Demographics{QDate::currentDate().year() - *patient.birthYear,
                                                  patient.sex == "male" ? Sex::Male : Sex::Female};
            }
            context.protocol = protocol;
            context.placement = placement;
            context.sessionDate = QDate::currentDate().toString(Qt::ISODate);
            m_review->setReportContext(context);
            statusBar()->showMessage(
                tr("Session started for %1: calibrate, then record").arg(QString::fromStdString(patient.pseudonym)));
            showStep(1);
          });
  connect(m_calibration, &CalibrationPage::done, this, [this](bool) { showStep(2); });

  // The workspace, and whatever a crash left unfinished in it: recovered, never lost.
  Workspace* workspace = nullptr;
  QString error;
  const int recovered = openWorkspaceAndRecover(&workspace, &error);
  m_workspace.reset(workspace);
  if (recovered < 0) {
    statusBar()->showMessage(tr("The workspace could not be opened: %1").arg(error));
  } else {
    m_review->setWorkspace(m_workspace.get());
    m_patients->setWorkspace(m_workspace.get());
    m_calibration->setWorkspace(m_workspace.get());
    if (recovered > 0) {
      statusBar()->showMessage(tr("%n unfinished recording(s) recovered in the workspace", nullptr, recovered));
    }
  }
  m_steps->setCurrentRow(0);
}

MainWindow::~MainWindow() = default;

int MainWindow::currentStep() const {
  return m_steps->currentRow();
}

void MainWindow::showStep(int index) {
  m_steps->setCurrentRow(index);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open recording…"), this, &MainWindow::chooseRecording);
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("&Import APDM or Xsens export…"), this, &MainWindow::chooseExport);
  file->addAction(tr("Import another CSV &layout…"), this, &MainWindow::chooseMappedCsv);
  file->addSeparator();
  file->addAction(tr("E&xport patient…"), this, &MainWindow::choosePatientExport);
  file->addAction(tr("Im&port patient…"), this, &MainWindow::choosePatientImport);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* settings = menuBar()->addMenu(tr("&Settings"));
  settings->addAction(tr("&Language…"), this, &MainWindow::chooseLanguage);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("Audit &log…"), this, &MainWindow::showAuditLog);
  help->addAction(tr("&About Passo"), this, &MainWindow::showAbout);
}

bool MainWindow::exportPatient(const QString& path, QString* error) {
  const std::optional<Patient> patient = m_patients->currentPatient();
  if (!m_workspace || !patient) {
    *error = tr("choose the patient on the Patient & session page first");
    return false;
  }
  auto exported = m_workspace->exportPatient(patient->id);
  if (!exported) {
    *error = QString::fromStdString(exported.error().describe());
    return false;
  }
  if (auto ok = writeFileAtomically(path.toStdString(), exported->dump()); !ok) {
    *error = QString::fromStdString(ok.error().describe());
    return false;
  }
  statusBar()->showMessage(tr("%1 exported to %2").arg(QString::fromStdString(patient->pseudonym), path));
  return true;
}

bool MainWindow::importPatient(const QString& path, QString* error) {
  if (!m_workspace) {
    *error = tr("no workspace is open");
    return false;
  }
  auto text = readTextFile(path.toStdString());
  if (!text) {
    *error = QString::fromStdString(text.error().describe());
    return false;
  }
  const auto in = nlohmann::ordered_json::parse(*text, nullptr, false);
  if (in.is_discarded()) {
    *error = tr("%1 is not a patient export (not JSON)").arg(path);
    return false;
  }
  if (auto id = m_workspace->importPatient(in); !id) {
    *error = QFileInfo(path).fileName() + ": " + QString::fromStdString(id.error().message);
    return false;
  }
  const QString pseudonym = QString::fromStdString(in.at("patient").value("pseudonym", ""));
  m_patients->search(pseudonym);  // the newcomer listed
  statusBar()->showMessage(tr("%1 imported with their sessions").arg(pseudonym));
  return true;
}

void MainWindow::choosePatientExport() {
  const std::optional<Patient> patient = m_patients->currentPatient();
  const QString suggested =
      patient ? QString::fromStdString(patient->pseudonym) + QStringLiteral(".passo-patient.json") : QString();
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export patient"), suggested, tr("Passo patient exports (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!exportPatient(path, &error)) QMessageBox::warning(this, tr("Export patient"), error);
}

void MainWindow::choosePatientImport() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Import patient"), QString(), tr("Passo patient exports (*.json)"));
  if (path.isEmpty()) return;
  QString error;
  if (!importPatient(path, &error)) QMessageBox::warning(this, tr("Import patient"), error);
}

bool MainWindow::openRecording(const QString& path) {
  QString error;
  if (!m_review->openRecording(path, &error)) {
    statusBar()->showMessage(tr("Could not open the recording"));
    QMessageBox::warning(this, tr("Could not open the recording"), error);
    return false;
  }
  AppSettings::setLastRecordingPath(path);
  showStep(static_cast<int>(WorkflowStep::Review));
  statusBar()->showMessage(tr("Opened %1").arg(path));
  if (const auto pair = pairedRecording(path)) joinSecondSensor(path, *pair);
  return true;
}

void MainWindow::joinSecondSensor(const QString& path, const PairedRecording& pair) {
  const bool thigh = pair.placement.startsWith(QStringLiteral("thigh_"));
  QString error;
  if (thigh ? m_review->addThighRecording(pair.path, &error) : m_review->addOtherFoot(pair.path, &error)) {
    statusBar()->showMessage(tr("Opened %1 with the %2 sensor's %3")
                                 .arg(QFileInfo(path).fileName(), pair.placement, QFileInfo(pair.path).fileName()));
  } else if (thigh) {
    statusBar()->showMessage(tr("The thigh recording was not added: %1").arg(error));
  } else {
    statusBar()->showMessage(tr("The other foot's recording was not compared: %1").arg(error));
  }
}

void MainWindow::openRecordedWalk(const QString& path) {
  m_review->setSessionRecording(path, m_recording->sessionId());  // its analysis is the session's visit
  if (!openRecording(path)) return;  // the second sensor's file joins it there when Review pairs the two
  const QString second = m_recording->secondOutputPath();
  if (second.isEmpty() || second == path) return;
  const auto pair = pairedRecording(path);
  if (pair && QFileInfo(pair->path) == QFileInfo(second)) return;
  statusBar()->showMessage(
      tr("Opened %1; the %2 sensor's recording is %3 (File > Open recording)")
          .arg(QFileInfo(path).fileName(), m_recording->secondPlacement(), QFileInfo(second).fileName()));
}

void MainWindow::chooseRecording() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open recording"), AppSettings::lastRecordingPath(),
                                                    tr("Passo recordings (*.csv)"));
  if (!path.isEmpty()) openRecording(path);
}

bool MainWindow::importExport(const QString& path, const QString& sensor, double rateHz, QString* error) {
  auto sensors = readVendorExport(path.toStdString(), rateHz > 0 ? std::optional<double>(rateHz) : std::nullopt);
  if (!sensors) {
    *error = QString::fromStdString(sensors.error().describe());
    return false;
  }
  const ExportedSensor* chosen = nullptr;
  for (const ExportedSensor& s : *sensors) {
    if (sensor.isEmpty() ? sensors->size() == 1 : QString::fromStdString(s.label) == sensor) chosen = &s;
  }
  if (!chosen) {
    *error = sensor.isEmpty() ? tr("The export holds %1 sensors: choose one.").arg(sensors->size())
                              : tr("The export holds no sensor '%1'.").arg(sensor);
    return false;
  }
  return writeAndOpen(chosen->recording,
                      QFileInfo(path).completeBaseName() + QStringLiteral("-") + QString::fromStdString(chosen->label),
                      error);
}

void MainWindow::chooseExport() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import an export"), AppSettings::lastRecordingPath(),
                                                    tr("APDM or Xsens exports (*.csv *.txt)"));
  if (path.isEmpty()) return;
  double rate = 0;
  auto sensors = readVendorExport(path.toStdString());
  if (!sensors && needsSampleRate(sensors.error())) {
    // An Xsens export that does not say its rate: the clinician knows it (MT Manager's setting).
    bool ok = false;
    rate = QInputDialog::getDouble(this, tr("Sample rate"),
                                   tr("The export does not say its sample rate. Sample rate (Hz):"), 100, 1, 10000, 1,
                                   &ok);
    if (!ok) return;
    sensors = readVendorExport(path.toStdString(), rate);
  }
  QString label;
  if (sensors && sensors->size() > 1) {
    QStringList labels;
    for (const ExportedSensor& s : *sensors) labels << QString::fromStdString(s.label);
    bool ok = false;
    label = QInputDialog::getItem(this, tr("Sensor"), tr("The export holds several sensors. Sensor:"), labels, 0, false,
                                  &ok);
    if (!ok) return;
  }
  QString error;
  if (!sensors) {
    error = QString::fromStdString(sensors.error().describe());
  } else if (importExport(path, label, rate, &error)) {
    return;
  }
  if (error.isEmpty()) return;  // imported; Review already said why it could not open it
  statusBar()->showMessage(tr("Could not import the export"));
  QMessageBox::warning(this, tr("Could not import the export"), error);
}

// The recording written into the recordings folder as `name`.csv (made file-name safe) and opened in Review.
bool MainWindow::writeAndOpen(const Recording& recording, QString name, QString* error) {
  name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]+")), QStringLiteral("_"));
  QDir().mkpath(recordingsFolder());
  const QString out = recordingsFolder() + QStringLiteral("/") + name + QStringLiteral(".csv");
  if (auto ok = writeRecordingCsv(recording, out.toStdString()); !ok) {
    *error = QString::fromStdString(ok.error().describe());
    return false;
  }
  return openRecording(out);
}

bool MainWindow::importMappedCsv(const QString& path, const CsvMapping& mapping, const QString& placement,
                                 QString* error) {
  auto recording = readMappedCsv(path.toStdString(), mapping);
  if (!recording) {
    *error = QString::fromStdString(recording.error().describe());
    return false;
  }
  recording->placement = placement.toStdString();
  return writeAndOpen(*recording, QFileInfo(path).completeBaseName() + QStringLiteral("-imported"), error);
}

void MainWindow::chooseMappedCsv() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import another CSV layout"),
                                                    AppSettings::lastRecordingPath(), tr("CSV files (*.csv *.txt)"));
  if (path.isEmpty()) return;
  QString error;
  const auto text = readTextFile(path.toStdString());
  const auto columns = text ? mappedCsvColumns(*text, path.toStdString()) : Result<std::vector<std::string>>{};
  if (!text || !columns) {
    error = QString::fromStdString((text ? columns.error() : text.error()).describe());
  } else {
    QStringList names;
    for (const std::string& c : *columns) names << QString::fromStdString(c);
    CsvMappingDialog dialog(names, guessCsvMapping(*text), this);
    if (dialog.exec() != QDialog::Accepted) return;
    if (importMappedCsv(path, dialog.mapping(), dialog.placement(), &error)) return;
  }
  if (error.isEmpty()) return;  // imported; Review already said why it could not open it
  statusBar()->showMessage(tr("Could not import the file"));
  QMessageBox::warning(this, tr("Could not import the file"), error);
}

void MainWindow::chooseLanguage() {
  QStringList names;
  const QStringList codes = availableLanguages();
  for (const QString& code : codes) names << languageName(code);
  const int current = std::max<int>(0, static_cast<int>(codes.indexOf(AppSettings::language())));
  bool ok = false;
  const QString chosen = QInputDialog::getItem(this, tr("Language"), tr("Language (applies at the next start):"), names,
                                               current, false, &ok);
  if (ok) AppSettings::setLanguage(codes.at(names.indexOf(chosen)));
}

void MainWindow::showAuditLog() {
  if (!m_workspace) {
    QMessageBox::warning(this, tr("Audit log"), tr("no workspace is open"));
    return;
  }
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Audit log of %1").arg(QString::fromStdString(m_workspace->path())));
  auto* view = new AuditLogView;
  QString error;
  if (!view->load(*m_workspace, &error)) {
    delete view;
    QMessageBox::warning(this, tr("Audit log"), error);
    return;
  }
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(view);
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(close, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(close);
  dialog.resize(900, 500);
  dialog.exec();
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About Passo"),
      tr("<h3>Passo %1</h3><p>Clinical gait assessment with body-worn inertial sensors.</p>"
         "<p>Algorithm version %2</p><p>Open source. The demo walk is x-io Technologies' "
         "Gait-Tracking recording (MIT licence).</p>")
          .arg(QString::fromUtf8(programVersion().data(), static_cast<int>(programVersion().size())),
               QString::fromUtf8(algorithmVersion().data(), static_cast<int>(algorithmVersion().size()))));
}

}  // namespace passo
