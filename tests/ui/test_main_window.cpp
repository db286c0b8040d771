// Widget tests that need no display (QT_QPA_PLATFORM=offscreen).
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QListWidget>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTranslator>

#include "app_settings.h"
#include "audit_log_view.h"
#include "csv_mapping_dialog.h"
#include "estimation/calibration.h"
#include "estimation/simulation_scenarios.h"
#include "io/mapped_csv.h"
#include "io/recording_csv.h"
#include "io/text_file.h"
#include "main_window.h"
#include "patient_page.h"
#include "recording_page.h"
#include "review_page.h"
#include "signal_chart.h"
#include "time_scroll_bar.h"
#include "translations.h"
#include "workflow.h"
#include "workspace_location.h"

using namespace passo;

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    QStandardPaths::setTestModeEnabled(true);  // the workspace goes to ~/.qttest, not the user's data
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settingsDir.path());
  }

  void listsTheClinicalWorkflow() {
    MainWindow window;
    QListWidget* steps = window.workflowList();
    QCOMPARE(steps->count(), 5);
    QCOMPARE(steps->item(0)->text(), QStringLiteral("Patient & session"));
    QCOMPARE(steps->item(1)->text(), QStringLiteral("Calibration"));
    QCOMPARE(steps->item(2)->text(), QStringLiteral("Recording"));
    QCOMPARE(steps->item(3)->text(), QStringLiteral("Review"));
    QCOMPARE(steps->item(4)->text(), QStringLiteral("Report"));
    steps->setCurrentRow(3);
    QCOMPARE(window.findChild<QStackedWidget*>()->currentIndex(), 3);
  }

  // A clinic's laptop, 1366 x 768 with a taskbar and a title bar, holds the whole window: its smallest size
  // fits (it was 884 x 712, Review's Visits tab setting the height), and the window opens within the screen.
  void theWindowFitsALaptopScreen() {
    MainWindow window;
    const QSize smallest = window.minimumSizeHint();
    QVERIFY2(smallest.width() <= 1366 && smallest.height() <= 768 - 40 - 30,
             qPrintable(QStringLiteral("%1 x %2").arg(smallest.width()).arg(smallest.height())));
    const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
    QVERIFY(window.width() <= std::max(screen.width(), smallest.width()));
    QVERIFY(window.height() <= std::max(screen.height(), smallest.height()));
  }

  // File > Export patient and Import patient: the patient of one clinic's workspace, with their session,
  // into another's; a second import of the same pseudonym is refused, and without a patient chosen there
  // is nothing to export.
  void aPatientMovesToAnotherWorkspace() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("P-0900.passo-patient.json"));
    QString error;
    {
      setWorkspaceOverride(dir.filePath(QStringLiteral("first.passo")));
      MainWindow window;
      QVERIFY(!window.exportPatient(file, &error));
      QVERIFY2(error.contains(QStringLiteral("choose the patient")), qPrintable(error));
      Patient patient;
      patient.pseudonym = "P-0900";
      patient.height_m = 1.72;
      window.patientPage()->editNewPatient();
      window.patientPage()->setForm(patient);
      QVERIFY2(window.patientPage()->startSession(QStringLiteral("10 m walk"), QStringLiteral("foot_right"), &error),
               qPrintable(error));
      QVERIFY2(window.exportPatient(file, &error), qPrintable(error));
    }
    setWorkspaceOverride(dir.filePath(QStringLiteral("second.passo")));
    MainWindow other;
    QVERIFY2(other.importPatient(file, &error), qPrintable(error));
    QCOMPARE(other.patientPage()->listedPatients(), 1);
    auto found = other.workspace()->findPatients("P-0900");
    QVERIFY(found && found->size() == 1);
    QCOMPARE(found->front().height_m.value_or(0), 1.72);
    auto sessions = other.workspace()->sessionsOf(found->front().id);
    QVERIFY(sessions && sessions->size() == 1);
    QCOMPARE(QString::fromStdString(sessions->front().protocol), QStringLiteral("10 m walk"));
    QVERIFY(!other.importPatient(file, &error));
    QVERIFY2(error.contains(QStringLiteral("already in this workspace")), qPrintable(error));
    // Help > Audit log: the import is there, by this machine's user; the refused one left no entry.
    AuditLogView log;
    QVERIFY2(log.load(*other.workspace(), &error), qPrintable(error));
    QStringList actions;
    for (int row = 0; row < log.rowCount(); ++row) actions << log.item(row, 2)->text();
    QCOMPARE(actions.count(QStringLiteral("patient imported")), 1);
    QVERIFY(!log.item(0, 1)->text().isEmpty());
    log.resize(900, 300);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(log.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/audit_log.png")));
  }

  // A session may put the sensor on any segment the analysis knows, and the recording is told which.
  void aSessionsPlacementReachesTheRecording() {
    QTemporaryDir dir;  // a workspace of its own: the patient is new in it on every run
    setWorkspaceOverride(dir.filePath(QStringLiteral("workspace.passo")));
    MainWindow window;
    auto* placements = window.patientPage()->findChild<QComboBox*>(QStringLiteral("placement"));
    QVERIFY(placements);
    QStringList offered;
    for (int i = 0; i < placements->count(); ++i) offered << placements->itemData(i).toString();
    QCOMPARE(offered, (QStringList{"foot_right", "foot_left", "shank_right", "shank_left", "thigh_right", "thigh_left",
                                   "waist"}));
    Patient patient;
    patient.pseudonym = "P-0200";
    window.patientPage()->editNewPatient();
    window.patientPage()->setForm(patient);
    QString error;
    QVERIFY2(window.patientPage()->startSession(QStringLiteral("free walk"), QStringLiteral("waist"), &error),
             qPrintable(error));
    QCOMPARE(window.recordingPage()->placement(), QStringLiteral("waist"));
    setWorkspaceOverride(QString());
  }

  void settingsRoundTrip() {
    AppSettings::setLanguage(QStringLiteral("de"));
    QCOMPARE(AppSettings::language(), QStringLiteral("de"));
    AppSettings::setLanguage(QString());
    QCOMPARE(AppSettings::language(), QString());
  }

  void translationsAreEmbeddedAndLoad() {
    for (const QString& code : {QStringLiteral("it"), QStringLiteral("de")}) {
      QTranslator translator;
      QVERIFY2(translator.load(QStringLiteral(":/i18n/passo_%1.qm").arg(code)), qPrintable(code));
      QVERIFY(!translator.isEmpty());
    }
    QTranslator italian;
    QVERIFY(italian.load(QStringLiteral(":/i18n/passo_it.qm")));
    QCoreApplication::installTranslator(&italian);
    QCOMPARE(workflowStepTitle(WorkflowStep::Review), QStringLiteral("Revisione"));
    QCoreApplication::removeTranslator(&italian);
    QCOMPARE(workflowStepTitle(WorkflowStep::Review), QStringLiteral("Review"));
  }

  void badRecordingIsReportedNotCrashed() {
    MainWindow window;
    QString error;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.csv"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n0,0,0,x,0,0,0\n");
    file.close();
    QVERIFY(!window.reviewPage()->openRecording(path, &error));
    QCOMPARE(error, path + QStringLiteral(":2:4: not a number: 'x'"));
  }

  // A walk recorded with both feet is two files side by side (<time>-foot_right.csv, <time>-foot_left.csv):
  // opening either brings the other into Review, compared; a file without its pair opens alone.
  void bothFeetOfARecordingOpenTogether() {
    QTemporaryDir dir;
    auto write = [&](const char* scenario, const char* placement, const QString& name) {
      auto session = simulateScenario(scenario, 4);
      if (!session) return false;
      auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
      if (!si) return false;
      si->placement = placement;
      return static_cast<bool>(writeRecordingCsv(*si, dir.filePath(name).toStdString()));
    };
    QVERIFY(write("walk-100", "foot_right", QStringLiteral("20261214-101500-foot_right.csv")));
    QVERIFY(write("walk-90", "foot_left", QStringLiteral("20261214-101500-foot_left.csv")));
    QVERIFY(write("walk-100", "foot_right", QStringLiteral("20261214-111500-foot_right.csv")));
    MainWindow window;
    QVERIFY(window.openRecording(dir.filePath(QStringLiteral("20261214-101500-foot_left.csv"))));
    const std::vector<SymmetryItem>& symmetry = window.reviewPage()->symmetry();
    QVERIFY(!symmetry.empty());
    QVERIFY2(symmetry.front().left < symmetry.front().right,  // walk-90's 1.16 m on the left, 1.27 m right
             qPrintable(QStringLiteral("%1 / %2").arg(symmetry.front().left).arg(symmetry.front().right)));
    QVERIFY(window.reviewPage()->switchFootButton()->isEnabled());
    QVERIFY2(window.statusBar()->currentMessage().contains(
                 QStringLiteral("with the foot_right sensor's 20261214-101500-foot_right.csv")),
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(window.openRecording(dir.filePath(QStringLiteral("20261214-111500-foot_right.csv"))));
    QVERIFY(window.reviewPage()->symmetry().empty());
    QVERIFY(!window.reviewPage()->switchFootButton()->isEnabled());
  }

  // File > Import: a sensor of a real APDM export becomes a recording in the workspace's folder, in Review.
  void anExportIsImportedIntoTheWorkspaceAndReviewed() {
    const QString apdm = QStringLiteral(PASSO_SHARED_DATA_DIR "/vendor-exports/APDM/imuData01.csv");
    if (!QFileInfo::exists(apdm)) QSKIP("no ../shared/data/vendor-exports");
    MainWindow window;
    QString error;
    QVERIFY(!window.importExport(apdm, QString(), 0, &error));
    QCOMPARE(error, QStringLiteral("The export holds 4 sensors: choose one."));
    QVERIFY(!window.importExport(apdm, QStringLiteral("Left Hand"), 0, &error));
    QVERIFY2(window.importExport(apdm, QStringLiteral("Upper"), 0, &error), qPrintable(error));
    QCOMPARE(window.currentStep(), static_cast<int>(WorkflowStep::Review));
    const QString imported = recordingsFolder() + QStringLiteral("/imuData01-Upper.csv");
    QVERIFY(QFileInfo::exists(imported));
    QVERIFY2(window.reviewPage()->summaryText().contains(QStringLiteral("imuData01-Upper.csv")),
             qPrintable(window.reviewPage()->summaryText()));
    QVERIFY(window.reviewPage()->summaryText().contains(QStringLiteral("128")));  // its sample rate, Hz
  }

  // File > Import another CSV layout: mobgap's own table (samples, acc in g, gyr in deg/s, 100 Hz), its
  // mapping guessed from the names and the values, checked in the dialog, becomes a lower-back recording in
  // Review. The dialog is saved for a look (build/screenshots/csv_mapping.png).
  void anotherCsvLayoutIsMappedImportedAndReviewed() {
    const QString trial =
        QStringLiteral(PASSO_SHARED_DATA_DIR "/mobgap-lowerback/data_csv/HA/001/TimeMeasure1_Test5_Trial1.csv");
    if (!QFileInfo::exists(trial)) QSKIP("no ../shared/data/mobgap-lowerback");
    const auto text = readTextFile(trial.toStdString());
    QVERIFY(text);
    const auto columns = mappedCsvColumns(*text, trial.toStdString());
    QVERIFY(columns);
    QStringList names;
    for (const std::string& c : *columns) names << QString::fromStdString(c);
    CsvMappingDialog dialog(names, guessCsvMapping(*text));
    QCOMPARE(dialog.columnBox(0, 0)->currentText(), QStringLiteral("acc_x"));
    QCOMPARE(dialog.columnBox(1, 2)->currentText(), QStringLiteral("gyr_z"));
    QCOMPARE(dialog.columnBox(2, 0)->currentData().toString(), QString());  // no magnetometer
    QCOMPARE(dialog.unitBox(0)->currentText(), QStringLiteral("g"));
    QCOMPARE(dialog.unitBox(1)->currentText(), QStringLiteral("deg/s"));
    QCOMPARE(dialog.timeBox()->currentData().toString(), QString());  // "samples" is an index: rows at a rate
    QVERIFY(dialog.rateBox()->isEnabled());
    QPushButton* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    QVERIFY(ok->isEnabled());
    dialog.columnBox(1, 0)->setCurrentIndex(0);  // a gyroscope axis not chosen
    QVERIFY(!ok->isEnabled());
    dialog.columnBox(1, 0)->setCurrentIndex(dialog.columnBox(1, 0)->findData(QStringLiteral("gyr_x")));
    QVERIFY(ok->isEnabled());
    dialog.placementBox()->setCurrentIndex(dialog.placementBox()->findData(QStringLiteral("waist")));
    dialog.rateBox()->setValue(100);
    dialog.show();
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(dialog.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/csv_mapping.png")));

    MainWindow window;
    QString error;
    CsvMapping wrong = dialog.mapping();
    wrong.gyr[2] = "gyro_z";
    QVERIFY(!window.importMappedCsv(trial, wrong, dialog.placement(), &error));
    QVERIFY2(error.endsWith(QStringLiteral("TimeMeasure1_Test5_Trial1.csv:1: no column 'gyro_z' in the header")),
             qPrintable(error));
    QVERIFY2(window.importMappedCsv(trial, dialog.mapping(), dialog.placement(), &error), qPrintable(error));
    QCOMPARE(window.currentStep(), static_cast<int>(WorkflowStep::Review));
    const QString imported = recordingsFolder() + QStringLiteral("/TimeMeasure1_Test5_Trial1-imported.csv");
    auto written = readRecordingCsv(imported.toStdString());
    QVERIFY(written);
    QCOMPARE(written->placement, std::string("waist"));
    QCOMPARE(written->size(), std::size_t{1246});
    QVERIFY2(window.reviewPage()->summaryText().contains(QStringLiteral("TimeMeasure1_Test5_Trial1-imported.csv")),
             qPrintable(window.reviewPage()->summaryText()));
    QVERIFY2(window.reviewPage()->summaryText().contains(QStringLiteral("walking bout")),
             qPrintable(window.reviewPage()->summaryText()));
  }

  void chartDecimatesLongSignals() {
    SignalChart chart;
    QWidget host;
    TimeScrollBar bar(chart.timeAxis(), &host);
    connect(&chart, &SignalChart::extentChanged, &bar, &TimeScrollBar::setExtent);
    std::vector<double> t(720000);
    std::vector<Eigen::Vector3d> v(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = static_cast<double>(i) / 200.0;
      v[i] = Eigen::Vector3d(std::sin(t[i]), std::cos(t[i]), 0.1 * t[i]);
    }
    chart.setSignal(t, v, QStringLiteral("gyro"), QStringLiteral("deg/s"));
    QVERIFY(chart.seriesPointCount() > 3 * 1000);
    QVERIFY(chart.seriesPointCount() <= 3 * 3000);
    // Zoomed to 5 s of the hour: every sample of the stretch (1000 and the two neighbours).
    QVERIFY(bar.isHidden());  // the hour seen whole
    chart.zoomTo(100.0, 105.0);
    QCOMPARE(chart.seriesPointCount(), 3 * 1003);
    // The scroll bar pans the 5 s along the hour, down to its last sample.
    QVERIFY(!bar.isHidden());
    QCOMPARE(bar.value(), 100000);
    QCOMPARE(bar.pageStep(), 5000);
    bar.setValue(bar.maximum());
    const auto [from, to] = chart.visibleRange_s();
    QVERIFY(std::abs(to - t.back()) < 0.001 && std::abs(to - from - 5) < 0.001);
    QCOMPARE(chart.seriesPointCount(), 3 * 1002);  // the last sample has no neighbour after it
    chart.zoomTo(0.0, 3600.0);
    QVERIFY(chart.seriesPointCount() <= 3 * 3000);
    QVERIFY(bar.isHidden());
  }

 private:
  QTemporaryDir m_settingsDir;
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
