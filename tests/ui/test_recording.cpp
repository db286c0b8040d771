// Recording in the GUI without a display (offscreen): the simulated device (passo-imu-sim on a real
// pseudo-terminal) recorded for 3 s through the Recording page, the live plot redrawn at most 25 times a
// second, the file and the workspace filled as samples arrive; and the recovery of an unfinished
// recording when the main window starts.
#include <QAbstractButton>
#include <QApplication>
#include <QChartView>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QTimer>

#include <QDir>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTranslator>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "calibration_page.h"
#include "calibration_wizard.h"
#include "device/serial_port_list.h"
#include "estimation/calibration_sessions.h"
#include "estimation/imu_simulator.h"
#include "io/device_clock.h"
#include "io/recording_csv.h"
#include "io/workspace.h"
#include "main_window.h"
#include "patient_page.h"
#include "recording_page.h"
#include "review_page.h"
#include "review_session.h"
#include "simulated_unit.h"
#include "squeezed_text.h"
#include "visits_view.h"
#include "workspace_location.h"

using namespace passo;

class RecordingTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_dir.isValid());
    setWorkspaceOverride(m_dir.filePath(QStringLiteral("workspace.passo")));
  }

  // A USB sensor keeps its name (and so its calibration) in whichever socket it is plugged; a port
  // without a serial number of its own (a pty, Bluetooth, a bridge's generic "0001") is named by its path.
  void unitsAreNamedByTheirSerialNumber() {
    const SerialPortEntry xsens{QStringLiteral("ttyUSB0"), QStringLiteral("/dev/ttyUSB0"),
                                QStringLiteral("MTi-630 AHRS"), QStringLiteral("Xsens"), QStringLiteral("DB123456")};
    QCOMPARE(sensorUnitName(xsens), QStringLiteral("MTi-630 AHRS DB123456"));
    SerialPortEntry elsewhere = xsens;
    elsewhere.portName = QStringLiteral("ttyUSB3");
    elsewhere.systemPath = QStringLiteral("/dev/ttyUSB3");
    QCOMPARE(sensorUnitName(elsewhere), sensorUnitName(xsens));
    SerialPortEntry noDescription = xsens;
    noDescription.description.clear();
    QCOMPARE(sensorUnitName(noDescription), QStringLiteral("Xsens DB123456"));
    SerialPortEntry generic = xsens;
    generic.serialNumber = QStringLiteral("0001");
    QCOMPARE(sensorUnitName(generic), QStringLiteral("/dev/ttyUSB0"));
    SerialPortEntry bluetooth{QStringLiteral("rfcomm0"), QStringLiteral("/dev/rfcomm0"), {}, {}, {}};
    QCOMPARE(sensorUnitName(bluetooth), QStringLiteral("/dev/rfcomm0"));
    // A port that is not listed (a pseudo-terminal: the simulated device, the tests' socat) is its own name.
    QCOMPARE(sensorUnitOnPort(QStringLiteral("/tmp/no-such-port")), QStringLiteral("/tmp/no-such-port"));
  }

  void recordsTheSimulatedDevice() {
    RecordingPage page;
    page.setPatient(QStringLiteral("P-0042"));
    page.selectSimulatedDevice();
    page.setProtocol(QStringLiteral("free walk"));
    page.setDuration(8);
    page.setMetronome(120);
    page.setSimulatorRate(1000);  // issue 9: smooth at 1 kHz
    QSignalSpy finished(&page, &RecordingPage::recordingFinished);
    // How long the GUI thread is ever kept from its event loop while recording (issue 9: under 50 ms).
    QElapsedTimer sinceTick;
    qint64 longestGapMs = 0;
    QTimer watchdog;
    connect(&watchdog, &QTimer::timeout, [&] {
      if (sinceTick.isValid()) longestGapMs = std::max(longestGapMs, sinceTick.elapsed());
      sinceTick.restart();
    });
    watchdog.start(5);
    page.start();
    QTimer::singleShot(4000, &page, &RecordingPage::markWaypoint);
    QVERIFY(finished.wait(30000));
    watchdog.stop();
    std::printf("[ figures ] GUI thread while recording 1 kHz: longest gap between 5 ms ticks %lld ms\n",
                static_cast<long long>(longestGapMs));
    const QString path = finished.at(0).at(0).toString();
    QVERIFY(path.startsWith(recordingsFolder()));
    auto rec = readRecordingCsv(path.toStdString());
    QVERIFY2(rec, rec ? "" : rec.error().describe().c_str());
    // 8 s at 1 kHz: the simulator's start-up takes a little of it.
    QVERIFY2(rec->size() >= 6500 && rec->size() <= 8500, qPrintable(QString::number(rec->size())));
    QVERIFY(page.livePointCount() > 300);
    // At most 25 redraws a second whatever the sample rate (plus one at the end).
    QVERIFY2(page.redraws() >= 40 && page.redraws() <= 8 * 25 + 15, qPrintable(QString::number(page.redraws())));
    // The walk starts after a few seconds of standing: strides seen live, the beats, the way-point.
    QVERIFY2(page.liveStrides() >= 2, qPrintable(QString::number(page.liveStrides())));
    QVERIFY2(page.metronomeBeats() >= 12, qPrintable(QString::number(page.metronomeBeats())));
    bool waypoint = false;
    bool metronome = false;
    for (const auto& [key, value] : rec->metadata) {
      waypoint = waypoint || value.rfind("waypoint 1 at device time", 0) == 0;
      metronome = metronome || value.rfind("metronome: 120 steps/min", 0) == 0;
    }
    QVERIFY(waypoint && metronome);
    // Review compares the imposed cadence with the measured one.
    ReviewPage review;
    QString error;
    QVERIFY2(review.openRecording(path, &error), qPrintable(error));
    QVERIFY2(review.summaryText().contains(QStringLiteral("paced at <b>120</b> steps/min (60.0 strides/min)")),
             qPrintable(review.summaryText()));
    QCOMPARE(page.stats().corrupted, quint64{0});
    page.resize(1000, 700);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/recording_simulated.png")));

    auto ws = Workspace::open(workspacePath().toStdString());
    QVERIFY(ws);
    auto unfinished = ws->unfinishedRecordings();
    QVERIFY(unfinished && unfinished->empty());
    auto patients = ws->findPatients("P-0042");
    QVERIFY(patients && patients->size() == 1);
  }

  // The session's placement reaches the file and the workspace, and the simulated device walks that
  // segment: a shank session records a shank, which Review analyses as one. A lower-back session cannot be
  // simulated, and says so instead of recording a foot under the wrong name.
  void aShankSessionRecordsTheShank() {
    RecordingPage page;
    page.setPatient(QStringLiteral("P-0043"));
    page.setPlacement(QStringLiteral("shank_left"));
    page.selectSimulatedDevice();
    page.setDuration(5);
    page.setSimulatorSpeed(4);  // 20 s of the simulated walk
    QSignalSpy finished(&page, &RecordingPage::recordingFinished);
    QSignalSpy messages(&page, &RecordingPage::message);
    page.start();
    QVERIFY(finished.wait(30000));
    const QString path = finished.at(0).at(0).toString();
    auto rec = readRecordingCsv(path.toStdString());
    QVERIFY2(rec, rec ? "" : rec.error().describe().c_str());
    QCOMPARE(QString::fromStdString(rec->placement), QStringLiteral("shank_left"));
    // Stopping the simulated device at the end is not a "recording problem".
    QVERIFY2(messages.isEmpty(), qPrintable(messages.isEmpty() ? QString() : messages.at(0).at(0).toString()));
    page.resize(1000, 700);
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/recording_shank.png")));
    ReviewPage review;
    QString error;
    QVERIFY2(review.openRecording(path, &error), qPrintable(error));
    // 20 s of the simulated walk-100 on a shank: its strides, at its cadence, from the shank's own method.
    const QString summary = review.summaryText();
    const QRegularExpressionMatch strides =
        QRegularExpression(QStringLiteral("<b>left shank</b>: (\\d+) strides")).match(summary);
    QVERIFY2(strides.hasMatch() && strides.captured(1).toInt() >= 8, qPrintable(summary));
    // The live count, by the shank's own method over the last seconds, is the one Review shows.
    QCOMPARE(page.liveStrides(), static_cast<std::size_t>(strides.captured(1).toInt()));
    // Which 20 s of the walk were recorded moves the contacts by a sample or two: 100 +- 0.5 steps/min.
    const QRegularExpressionMatch cadence =
        QRegularExpression(QStringLiteral("Cadence <b>([0-9.]+)</b> steps/min")).match(summary);
    QVERIFY2(cadence.hasMatch() && std::abs(cadence.captured(1).toDouble() - 100) <= 0.5, qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("sagittal angular rate")), qPrintable(summary));

    RecordingPage waist;
    waist.setPlacement(QStringLiteral("waist"));
    waist.selectSimulatedDevice();
    QSignalSpy said(&waist, &RecordingPage::message);
    waist.start();
    QVERIFY(!waist.isRecording());
    QCOMPARE(said.size(), 1);
    QVERIFY2(said.at(0).at(0).toString().contains(QStringLiteral("not a waist")),
             qPrintable(said.at(0).at(0).toString()));
  }

  // Two sensors at once, the thigh and the shank of one leg on two simulated devices walking one walk:
  // two files, two units, each with its device clock; Review pairs them for the double-segment model.
  void twoSensorsAtOnce() {
    MainWindow window;
    Patient patient;
    patient.pseudonym = "P-0300";
    patient.height_m = 1.80;
    window.patientPage()->editNewPatient();
    window.patientPage()->setForm(patient);
    QString error;
    QVERIFY(!window.patientPage()->startSession(QStringLiteral("free walk"), QStringLiteral("shank_right"), &error,
                                                QStringLiteral("shank_right")));
    QVERIFY2(error.contains(QStringLiteral("on shank_right too")), qPrintable(error));
    QVERIFY2(window.patientPage()->startSession(QStringLiteral("free walk"), QStringLiteral("shank_right"), &error,
                                                QStringLiteral("thigh_right")),
             qPrintable(error));
    RecordingPage* recording = window.recordingPage();
    recording->selectSimulatedDevice();
    recording->setDuration(6);
    recording->setSimulatorSpeed(4);
    QSignalSpy finished(recording, &RecordingPage::recordingFinished);
    recording->start();
    QVERIFY(finished.wait(40000));
    recording->resize(1000, 700);
    QVERIFY(recording->grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/recording_two_sensors.png")));
    window.patientPage()->resize(1200, 700);
    QVERIFY(window.patientPage()->grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/patient_two_sensors.png")));
    const QString shankPath = recording->outputPath();
    const QString thighPath = recording->secondOutputPath();
    QVERIFY2(shankPath.endsWith(QStringLiteral("-shank_right.csv")) &&
                 thighPath.endsWith(QStringLiteral("-thigh_right.csv")),
             qPrintable(shankPath + QStringLiteral(" ") + thighPath));
    auto shank = readRecordingCsv(shankPath.toStdString());
    auto thigh = readRecordingCsv(thighPath.toStdString());
    QVERIFY(shank && thigh);
    QCOMPARE(QString::fromStdString(shank->placement), QStringLiteral("shank_right"));
    QCOMPARE(QString::fromStdString(thigh->placement), QStringLiteral("thigh_right"));
    QCOMPARE(QString::fromStdString(recordingDevice(*shank)), QStringLiteral("passo-sim-unit-1"));
    QCOMPARE(QString::fromStdString(recordingDevice(*thigh)), QStringLiteral("passo-sim-unit-2"));
    // Both walks started at one wall-clock instant: their device times 0 map to one host time (0.5-4 ms
    // here; a loaded machine may wake a simulator late).
    const auto shankClock = deviceClockOf(*shank);
    const auto thighClock = deviceClockOf(*thigh);
    QVERIFY(shankClock && thighClock);
    const double apart = thighClock->hostTime(0) - shankClock->hostTime(0);
    std::printf("[ figures ] two simulated devices: walks start %.2f ms apart on the host\n", 1000 * apart);
    QVERIFY2(std::abs(apart) < 0.025, qPrintable(QString::number(apart)));  // 5 samples; unaligned: 1.5 s
    // Review opened the shank with its thigh: the double-segment model's stride length (walk-100: 1.27 m;
    // the segment lengths come from the body height, so not exactly the simulated leg's).
    const QString summary = window.reviewPage()->summaryText();
    QVERIFY2(summary.contains(QStringLiteral("thigh and shank double segment")), qPrintable(summary));
    const QRegularExpressionMatch length =
        QRegularExpression(QStringLiteral("Stride length <b>([0-9.]+)</b>")).match(summary);
    QVERIFY2(length.hasMatch() && std::abs(length.captured(1).toDouble() - 1.27) < 0.15, qPrintable(summary));

    // Both feet: the left foot's recording is compared with the right's. The two simulated devices walk
    // one walk (the left foot landing half a stride after the right), symmetric but for each unit's own
    // errors; their clocks are put on one time base, so step time and double support are compared too.
    QVERIFY2(window.patientPage()->startSession(QStringLiteral("free walk"), QStringLiteral("foot_right"), &error,
                                                QStringLiteral("foot_left")),
             qPrintable(error));
    recording->setDuration(6);  // the session's protocol set the free walk's: until stopped
    QSignalSpy feet(recording, &RecordingPage::recordingFinished);
    recording->start();
    QVERIFY(feet.wait(40000));
    const auto& symmetry = window.reviewPage()->symmetry();
    QVERIFY2(!symmetry.empty(), qPrintable(window.reviewPage()->summaryText()));
    std::optional<SymmetryItem> step, doubleSupport;
    for (const SymmetryItem& item : symmetry) {
      if (item.key == "step_time_s") step = item;
      if (item.key == "double_support_pct") doubleSupport = item;
      if (step && item.key == step->key) continue;
      if (doubleSupport && item.key == doubleSupport->key) continue;
      QVERIFY2(std::abs(item.indexPct) < 3,
               qPrintable(QString::fromStdString(item.key) + QStringLiteral(" SI ") + QString::number(item.indexPct) +
                          QStringLiteral(": ") + window.reviewPage()->summaryText()));
    }
    QVERIFY2(step && doubleSupport, qPrintable(window.reviewPage()->summaryText()));
    // The devices' start, milliseconds apart on the host, is 4 times as far apart in the walk (the simulator
    // runs 4 times as fast) and moves time from one foot's step to the other's: their sum is the stride
    // (walk-100: 1.2 s), and the double support's two parts add up to 20 % whatever the offset.
    std::printf("[ figures ] two simulated feet: step time %.3f / %.3f s, double support %.2f / %.2f %%\n", step->left,
                step->right, doubleSupport->left, doubleSupport->right);
    QVERIFY2(std::abs(step->left + step->right - 1.2) < 0.01 && std::abs(step->left - 0.6) < 0.06,
             qPrintable(QStringLiteral("%1 / %2 s").arg(step->left).arg(step->right)));
    QVERIFY2(std::abs(doubleSupport->left - 20) < 1.5 && std::abs(doubleSupport->right - 20) < 1.5,
             qPrintable(QStringLiteral("%1 / %2 %").arg(doubleSupport->left).arg(doubleSupport->right)));
  }

  void startUpRecoversAnUnfinishedRecording() {
    {
      auto ws = Workspace::open(workspacePath().toStdString());
      QVERIFY(ws);
      Patient p;
      p.pseudonym = "P-CRASH";
      auto patient = ws->addPatient(p);
      SessionRecord s;
      s.patientId = *patient;
      s.date = "2026-12-13T10:00:00Z";
      s.protocol = "free walk";
      auto session = ws->addSession(s);
      auto recording = ws->beginRecording(*session, "foot_right", "sim");
      QVERIFY(recording);
      std::vector<DeviceSample> samples(50);
      QVERIFY(ws->appendSamples(*recording, samples));
      // ... and the program dies here: never finished.
    }
    MainWindow window;
    QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("recovered")));
    auto ws = Workspace::open(workspacePath().toStdString());
    QVERIFY(ws->unfinishedRecordings()->empty());
  }

  // The calibration wizard to the end on the simulated device (ten times faster than real time): the six
  // faces and six edges captured, the rest counted down, the sphere covered, the result computed and
  // saved; the gyro's gain from the turns between the faces and edges, its bias from the rest.
  void calibrationWizardToTheEnd() {
    auto ws = Workspace::open(workspacePath().toStdString());
    QVERIFY(ws);
    DeviceStream::Source source;
    source.speed = 10;
    CalibrationWizard wizard(source, QStringLiteral("passo-sim-unit-1"), &*ws);
    wizard.show();
    wizard.restart();
    for (int page : {CalibrationWizard::AccelPage, CalibrationWizard::GyroPage, CalibrationWizard::MagPage}) {
      QCOMPARE(wizard.currentId(), page);
      for (int i = 0; i < 300 && !wizard.currentPage()->isComplete(); ++i) QTest::qWait(100);
      wizard.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/calibration_page_%1.png").arg(page));
      QVERIFY2(wizard.currentPage()->isComplete(), qPrintable(QString::number(page)));
      wizard.next();
    }
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::ResultPage));
    QVERIFY(!wizard.accelFile.isEmpty() && !wizard.gyroFile.isEmpty() && !wizard.magFile.isEmpty());
    QVERIFY(wizard.calibration && wizard.calibration->accel && wizard.calibration->gyro && wizard.calibration->mag);
    auto* result = wizard.currentPage()->findChild<QTextBrowser*>();
    QVERIFY(result);
    // Said with the page's text, which tells why the flips gave no gain if they did not.
    QVERIFY2(wizard.calibration->gyro->method == "flips", qPrintable(result->toPlainText()));
    auto* save = wizard.currentPage()->findChild<QPushButton*>();
    QVERIFY(save && save->isEnabled());
    save->click();
    QVERIFY(wizard.saved);
    auto stored = ws->calibrationsOf("passo-sim-unit-1");
    QVERIFY(stored && stored->size() == 1);
    wizard.resize(720, 560);
    QVERIFY(wizard.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/calibration_result.png")));
  }

  // The result page says what each step's calibration warns of: here a free-hand pose held with the sensor
  // not quite still (its specific force 3 % off for 1.5 s), shown under the accelerometer's figures, and a
  // phone carried past the sensor for 8 s of its magnetometer rotation, under the magnetometer's.
  void calibrationResultShowsEachStepsWarnings() {
    const ImuModel model = randomImuModel(11);
    const SiteField site;
    Recording poses = simulateImu(freeHandScript(311).sample(200, site.gravityMps2), model, site, 19);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (poses.time_s[k] > 10 && poses.time_s[k] < 11.5) poses.acc[k] *= 1.03;
    }
    Recording rotation = simulateImu(magRotationScript(311, 60).sample(200, site.gravityMps2), model, site, 20);
    test::carryAPhonePast(rotation, 20, 28);
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("poses.csv"));
    QVERIFY(writeRecordingCsv(poses, file.toStdString()));
    const QString magFile = dir.filePath(QStringLiteral("rotation.csv"));
    QVERIFY(writeRecordingCsv(rotation, magFile.toStdString()));
    DeviceStream::Source source;
    CalibrationWizard wizard(source, QStringLiteral("passo-sim-unit-11"), nullptr);
    wizard.accelFile = file;
    wizard.magFile = magFile;
    wizard.setStartId(CalibrationWizard::ResultPage);
    wizard.restart();
    auto* text = wizard.currentPage()->findChild<QTextBrowser*>();
    QVERIFY(text);
    const QString shown = text->toPlainText();
    QVERIFY2(shown.contains(QRegularExpression(QStringLiteral("Accelerometer.*poses.*the pose at 10\\.[0-9]+ s does "
                                                              "not fit the calibration.*was the sensor still\\?"),
                                               QRegularExpression::DotMatchesEverythingOption)),
             qPrintable(shown));
    QVERIFY2(shown.contains(QRegularExpression(QStringLiteral("Magnetometer.*[0-9]+ rejected.*Warning: [0-9]+ samples "
                                                              "were rejected as disturbed \\(most between 2[0-9.]+ "
                                                              "and 2[0-9.]+ s\\): calibrate away from metal and "
                                                              "electronics"),
                                               QRegularExpression::DotMatchesEverythingOption)),
             qPrintable(shown));
    QVERIFY(wizard.calibration && wizard.calibration->accel && wizard.calibration->mag);
    wizard.resize(720, 560);
    QVERIFY(wizard.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/calibration_result_warning.png")));
  }

  // Each page of the calibration wizard, its own window, in Italian and German at its smallest: it fits a
  // laptop's screen, and no visible button or one-line label is narrower than its text (the workflow pages'
  // check, ReviewGlTest::everyPageFitsItsTextInEveryLanguage, does not reach this window). The pages are
  // saved for a look (build/screenshots/calibration_<language>_<page>.png).
  void theCalibrationWizardFitsItsTextInEveryLanguage() {
    auto ws = Workspace::open(workspacePath().toStdString());
    QVERIFY(ws);
    for (const QString& code : {QStringLiteral("it"), QStringLiteral("de")}) {
      QTranslator translator;
      QVERIFY(translator.load(QStringLiteral(":/i18n/passo_%1.qm").arg(code)));
      QCoreApplication::installTranslator(&translator);
      for (int page : {CalibrationWizard::AccelPage, CalibrationWizard::GyroPage, CalibrationWizard::MagPage,
                       CalibrationWizard::ResultPage}) {
        CalibrationWizard wizard(DeviceStream::Source{}, QStringLiteral("passo-sim-unit-1"), &*ws);
        wizard.setStartId(page);
        wizard.restart();
        wizard.resize(300, 200);
        wizard.show();
        QTest::qWait(200);
        QCOMPARE(wizard.currentId(), page);
        QStringList squeezed;
        if (wizard.width() > 1366 || wizard.height() > 720)
          squeezed << QStringLiteral("the window is at least %1 x %2 px").arg(wizard.width()).arg(wizard.height());
        squeezed << test::squeezedText(&wizard);
        for (QChartView* chart : wizard.findChildren<QChartView*>()) {
          if (chart->isVisibleTo(&wizard) && chart->height() < 200)
            squeezed << QStringLiteral("a chart %1 px high").arg(chart->height());
        }
        // Nothing drawn over its neighbour: each widget at least the height its layout promised it.
        for (QWidget* widget : wizard.currentPage()->findChildren<QWidget*>()) {
          const int needed = std::max(widget->minimumHeight(), widget->minimumSizeHint().height());
          if (widget->isVisibleTo(&wizard) && widget->height() < needed)
            squeezed << QStringLiteral("%1 '%2' %3 < %4 px high")
                            .arg(QLatin1String(widget->metaObject()->className()))
                            .arg(widget->property("text").toString().left(30))
                            .arg(widget->height())
                            .arg(needed);
        }
        QVERIFY(wizard.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/calibration_%1_%2.png").arg(code).arg(page)));
        QVERIFY2(squeezed.isEmpty(), qPrintable(code + QStringLiteral(" page ") + QString::number(page) +
                                                QStringLiteral(": ") + squeezed.join(QStringLiteral("; "))));
      }
      QCoreApplication::removeTranslator(&translator);
    }
  }

  // The whole clinical path with the simulated device: a new patient, the calibration wizard to the
  // end, 20 s of walking recorded, the analysis in Review; the session and its calibration in the workspace.
  void wholePathFromPatientToReview() {
    if (QGuiApplication::platformName() == QStringLiteral("offscreen")) {
      QSKIP("a shown main window needs a real display for its 3D view: run under xvfb-run (ui.whole_path)");
    }
    MainWindow window;
    window.resize(1500, 900);
    window.show();
    auto shot = [&](const char* name) {
      QVERIFY(window.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/path_%1.png").arg(QLatin1String(name))));
    };
    Patient patient;
    patient.pseudonym = "P-0100";
    patient.birthYear = 1958;
    patient.sex = "female";
    patient.height_m = 1.64;
    window.patientPage()->editNewPatient();
    window.patientPage()->setForm(patient);
    shot("1_patient");
    QString error;
    QVERIFY2(window.patientPage()->startSession(QStringLiteral("2-minute walk"), QStringLiteral("foot_right"), &error),
             qPrintable(error));
    QCOMPARE(window.currentStep(), 1);  // calibration next

    window.recordingPage()->selectSimulatedDevice();
    window.calibrationPage()->setSpeed(10);
    window.calibrationPage()->runWizard();
    auto* wizard = window.findChild<CalibrationWizard*>();
    QVERIFY(wizard);
    for (int page : {CalibrationWizard::AccelPage, CalibrationWizard::GyroPage, CalibrationWizard::MagPage}) {
      QTRY_VERIFY_WITH_TIMEOUT(wizard->currentId() == page && wizard->currentPage()->isComplete(), 30000);
      if (page == CalibrationWizard::AccelPage)
        QVERIFY(wizard->grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/path_2_flips.png")));
      wizard->next();
    }
    wizard->currentPage()->findChild<QPushButton*>()->click();
    QVERIFY(wizard->saved);
    wizard->accept();
    QTRY_COMPARE(window.currentStep(), 2);  // recording next

    RecordingPage* recording = window.recordingPage();
    recording->setDuration(20);  // the 2-minute walk, shortened for the test
    QSignalSpy finished(recording, &RecordingPage::recordingFinished);
    recording->start();
    QTest::qWait(12000);
    shot("3_recording");
    QVERIFY(finished.wait(30000));
    QTRY_COMPARE(window.currentStep(), 3);  // the recording opens in Review
    QTest::qWait(300);
    shot("4_review");
    QVERIFY(window.reviewPage()->session()->hasAnalysis());
    QVERIFY(window.reviewPage()->session()->analysis().summary.stridesFound >= 8);
    // The calibration made in the room is the one the walk is analysed with (and its report names).
    QVERIFY2(window.reviewPage()->reportContext().calibration.contains(QStringLiteral("passo-sim-unit-1")),
             qPrintable(window.reviewPage()->reportContext().calibration));

    auto ws = Workspace::open(workspacePath().toStdString());
    auto found = ws->findPatients("P-0100");
    QVERIFY(found && found->size() == 1);
    auto sessions = ws->sessionsOf(found->front().id);
    QVERIFY(sessions && sessions->size() == 1);
    QCOMPARE(QString::fromStdString(sessions->front().protocol), QStringLiteral("2-minute walk"));
    auto calibrations = ws->calibrationsOf("passo-sim-unit-1");
    QVERIFY(calibrations && !calibrations->empty());
    QVERIFY(ws->unfinishedRecordings()->empty());
    // The session's analysis is stored as its visit, and the Visits tab shows it (without the path: the
    // recording's to recompute).
    auto analyses = ws->analysesOf(sessions->front().id);
    QVERIFY(analyses && !analyses->empty());
    const auto stored = nlohmann::json::parse(analyses->back().resultJson);
    QCOMPARE(stored["summary"]["strides_found"].get<std::size_t>(),
             window.reviewPage()->session()->analysis().summary.stridesFound);
    QVERIFY(!stored.contains("trajectory"));
    QCOMPARE(window.reviewPage()->visitsView()->visitCount(), 1);
    QVERIFY(window.reviewPage()->visitsView()->trendPointCount() >= 3);
    QCOMPARE(window.reviewPage()->visitsView()->symmetryPointCount(), 0);  // one foot: no left / right
    window.reviewPage()->tabs()->setCurrentWidget(window.reviewPage()->visitsView());
    QTest::qWait(100);
    shot("5_visits");
  }

 private:
  QTemporaryDir m_dir;
};

QTEST_MAIN(RecordingTest)
#include "test_recording.moc"
