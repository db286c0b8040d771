// Review without a display (QT_QPA_PLATFORM=offscreen): a simulated walk opened in Review, the stride
// table model (QAbstractItemModelTester), selecting a stride, moving an event with undo and redo,
// excluding a stride, the audit log in a real workspace, and the exports (PDF, CSV, BIDS).
#include <QAbstractItemModelTester>
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QPainter>
#include <QPdfDocument>
#include <QPdfPageNavigator>
#include <QPdfSelection>
#include <QPdfView>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>
#include <QValueAxis>

#include <cmath>
#include <numbers>

#include "core_text.h"
#include "estimation/accel_calibration.h"
#include "estimation/calibration.h"
#include "estimation/calibration_sessions.h"
#include "estimation/foot_analysis.h"
#include "estimation/gyro_calibration.h"
#include "estimation/imu_simulator.h"
#include "estimation/leg_segment_analysis.h"
#include "estimation/mag_calibration.h"
#include "estimation/report_values.h"
#include "estimation/simulation_scenarios.h"
#include "estimation/waist_analysis.h"
#include "gait_cycle_chart.h"
#include "gait_phase_chart.h"
#include "io/analysis_json.h"
#include "io/calibration_json.h"
#include "io/recording_csv.h"
#include "io/sqlite_db.h"
#include "io/walk_outcome_json.h"
#include "io/workspace.h"
#include "path_view.h"
#include "report_page.h"
#include "report_plot.h"
#include "review_page.h"
#include "review_session.h"
#include "segment_stride_table_model.h"
#include "signal_chart.h"
#include "simulated_unit.h"
#include "stride_table_model.h"
#include "stride_table_view.h"
#include "test_data.h"
#include "time_scroll_bar.h"
#include "visits_view.h"

using namespace passo;

namespace {

// A PDF's text as `pdftotext -layout` lays it out: page `page` only, or every page (0); empty when pdftotext
// is missing or fails.
QString pdfText(const QString& pdf, int page = 0) {
  const QString tool = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
  if (tool.isEmpty()) return {};
  QStringList arguments{QStringLiteral("-layout")};
  if (page > 0)
    arguments << QStringLiteral("-f") << QString::number(page) << QStringLiteral("-l") << QString::number(page);
  arguments << pdf << QStringLiteral("-");
  QProcess process;
  process.start(tool, arguments);
  if (!process.waitForFinished(20000) || process.exitCode() != 0) return {};
  return QString::fromUtf8(process.readAllStandardOutput());
}

// `image` drawn on white paper (a PDF page renders with a transparent background).
QImage onWhite(const QImage& image) {
  QImage paper(image.size(), QImage::Format_RGB32);
  paper.fill(Qt::white);
  QPainter(&paper).drawImage(0, 0, image);
  return paper;
}

// The share of `image`'s pixels that are dark: text, lines and plots on a page.
double inkFraction(const QImage& image) {
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  qsizetype ink = 0;
  for (int y = 0; y < rgb.height(); ++y) {
    for (int x = 0; x < rgb.width(); ++x) ink += qGray(rgb.pixel(x, y)) < 160 ? 1 : 0;
  }
  return rgb.isNull() ? 0.0 : static_cast<double>(ink) / (static_cast<double>(rgb.width()) * rgb.height());
}

}  // namespace

class ReviewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    m_walk = writeSimulated("walk-100", 9, QStringLiteral("walk.csv"));
    QVERIFY(!m_walk.isEmpty());
  }

  // The guided workflow's in-room calibration applies to the walks recorded after it: Review reads the
  // recording's sensor unit (`# device:`) and applies the latest calibration the workspace holds for it
  // from before the recording started (`# started:`); a later calibration does not change the walk.
  void theWorkspaceCalibrationOfTheUnitApplies() {
    auto session = simulateScenario("walk-100", 9);
    QVERIFY(session);
    Recording raw = session->recording;  // counts, as the unit sends them
    const auto device = static_cast<std::size_t>(
        std::find_if(raw.metadata.begin(), raw.metadata.end(), [](const auto& m) { return m.first == "device"; }) -
        raw.metadata.begin());
    QVERIFY(device < raw.metadata.size());  // the simulated unit says which it is, as a real one does
    raw.metadata[device].second = "unit-9";
    raw.metadata.emplace_back("started", "2026-12-14T08:00:00Z");
    const QString file = m_dir.filePath(QStringLiteral("raw_walk.csv"));
    QVERIFY(writeRecordingCsv(raw, file.toStdString()));
    const std::string wsPath = m_dir.filePath(QStringLiteral("calibrated.passo")).toStdString();
    auto ws = Workspace::open(wsPath);
    QVERIFY(ws);
    Calibration truth = truthCalibration(session->model, session->site.fieldUt);
    truth.device = "unit-9";
    truth.created = "2026-12-14T07:00:00Z";
    Calibration later = truth;  // the unit calibrated again after the walk (here: 5 % off in gain)
    later.accel->gain *= 1.05;
    later.created = "2026-12-14T09:00:00Z";
    {
      auto db = SqliteDb::open(wsPath);
      QVERIFY(db);
      for (const Calibration* c : {&truth, &later}) {
        auto st = db->prepare("INSERT INTO calibration(device, created, calibration_json) VALUES(?, ?, ?)");
        QVERIFY(st);
        QVERIFY(st->bind(1, c->device).bind(2, c->created).bind(3, calibrationJson(*c).dump()).run());
      }
    }

    ReviewPage nominal;  // no workspace: the recording's nominal gains
    QString error;
    QVERIFY2(nominal.openRecording(file, &error), qPrintable(error));
    QCOMPARE(nominal.reportContext().calibration, QStringLiteral("nominal gains of the recording"));
    ReviewPage page;
    page.setWorkspace(&*ws);
    QVERIFY2(page.openRecording(file, &error), qPrintable(error));
    QVERIFY2(page.reportContext().calibration.contains(QStringLiteral("unit-9 (2026-12-14)")),
             qPrintable(page.reportContext().calibration));
    QVERIFY2(page.summaryText().contains(QStringLiteral("calibration: the workspace's calibration of unit-9")),
             qPrintable(page.summaryText()));  // said in Review too, not only in the report
    auto rmse = [&](const ReviewPage& p) {
      double sum = 0;
      const auto& strides = p.session()->analysis().strides;
      for (std::size_t i = 0; i < strides.size(); ++i) {
        sum += std::pow(strides[i].length_m - session->strides[i].length_m, 2);
      }
      return std::sqrt(sum / static_cast<double>(strides.size()));
    };
    QCOMPARE(page.session()->analysis().strides.size(), session->strides.size());
    const double calibratedRmse = rmse(page), nominalRmse = rmse(nominal);
    qInfo("[ figures ] stride length RMSE with the unit's calibration %.2f cm, with nominal gains %.2f cm",
          100 * calibratedRmse, 100 * nominalRmse);
    QVERIFY2(calibratedRmse < 0.005, qPrintable(QString::number(calibratedRmse)));
    QVERIFY(calibratedRmse < 0.5 * nominalRmse);
    // A recording that does not say when it started takes the unit's latest calibration.
    raw.metadata.pop_back();
    QVERIFY(writeRecordingCsv(raw, file.toStdString()));
    QVERIFY(page.openRecording(file, &error));
    const double latestRmse = rmse(page);
    QVERIFY2(latestRmse > 0.02, qPrintable(QString::number(latestRmse)));  // the 5 % gain: about 6 cm
    // Another unit's recording keeps its nominal gains.
    raw.metadata[device].second = "unit-10";
    QVERIFY(writeRecordingCsv(raw, file.toStdString()));
    QVERIFY(page.openRecording(file, &error));
    QCOMPARE(page.reportContext().calibration, QStringLiteral("nominal gains of the recording"));
  }

  // A recording the analysis refuses (here: only standing) still opens: the reason on the first lines,
  // the raw signals in view, and no report or stride export offered; the next walk brings them back.
  void aRefusedRecordingShowsItsSignalsAndWhy() {
    auto rest = simulateScenario("gyro-rest", 4);
    QVERIFY(rest);
    const QString file = m_dir.filePath(QStringLiteral("standing.csv"));
    QVERIFY(writeRecordingCsv(rest->recording, file.toStdString()));
    ReviewPage page;
    page.tabs()->setCurrentIndex(1);
    QString error;
    QVERIFY2(page.openRecording(file, &error), qPrintable(error));
    QVERIFY2(page.summaryText().contains(QStringLiteral("No gait analysis: no walking found")),
             qPrintable(page.summaryText()));
    QCOMPARE(page.tabs()->currentIndex(), 2);  // Signals
    QVERIFY(page.gyroChart()->seriesPointCount() > 1000);
    QVERIFY(!page.reportButton()->isEnabled());
    QVERIFY(!page.csvButton()->isEnabled());
    QVERIFY(!page.exportPdf(m_dir.filePath(QStringLiteral("standing.pdf")), &error));
    QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("standing.pdf"))));
    QVERIFY2(page.openRecording(m_walk, &error), qPrintable(error));
    QVERIFY(page.reportButton()->isEnabled());
    QVERIFY(page.csvButton()->isEnabled());
    QCOMPARE(page.tabs()->currentIndex(), 0);  // the results again
  }

  void strideTableModelIsAValidModel() {
    ReviewPage page;
    QString error;
    QVERIFY2(page.openRecording(m_walk, &error), qPrintable(error));
    QAbstractItemModelTester tester(page.strideModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    StrideTableModel* model = page.strideModel();
    QCOMPARE(model->rowCount(), 20);
    QCOMPARE(model->headerData(model->columnOf("length_m"), Qt::Horizontal, Qt::DisplayRole).toString(),
             QStringLiteral("Stride length (m)"));
    // The first stride starts from standing: partial, not in the summary; the values carry units in the header.
    QCOMPARE(model->index(0, model->flagsColumn()).data().toString(), QStringLiteral("partial"));
    QCOMPARE(model->index(5, model->columnOf("length_m")).data().toString(), QStringLiteral("1.27"));
    // A correction keeps the rows (and the tester sees a valid dataChanged).
    page.selectStride(5);
    QVERIFY(page.nudgeSelectedEvent(GaitEvent::HeelStrike, 0.01));
    QCOMPARE(model->rowCount(), 20);
  }

  void selectingAStrideHighlightsIt() {
    ReviewPage page;
    QString error;
    QVERIFY(page.openRecording(m_walk, &error));
    QCOMPARE(page.pathView()->highlightPointCount(), 0);
    // Selecting a row in the table selects the stride everywhere.
    page.strideTable()->selectRow(7);
    QCOMPARE(page.selectedStride(), std::optional<std::size_t>(7));
    QVERIFY(page.pathView()->highlightPointCount() > 10);
    const StrideResult& s = page.session()->analysis().strides[7];
    const auto [from, to] = page.phaseChart()->visibleTimeRange();
    QVERIFY(from < s.start_s && to > s.end_s && to - from < 3 * (s.end_s - s.start_s));
    // Zoomed to the stride, every sample of the pitch rate is drawn (200 Hz).
    QVERIFY(page.phaseChart()->ratePointCount() >= static_cast<int>(200 * (to - from)));
    QVERIFY(page.phaseChart()->eventMarkerCount() >= 4 * 19);
    int strikesAndLifts = 0;  // the raw signals carry every heel strike and toe-off too
    for (const StanceEvents& e : page.session()->analysis().events)
      strikesAndLifts += e.heelStrike_s.has_value() + e.toeOff_s.has_value();
    QVERIFY(strikesAndLifts >= 2 * 19);
    QCOMPARE(page.gyroChart()->eventMarkerCount(), strikesAndLifts);
    // Copy: the header and the selected row, tab-separated.
    const QString copied = page.strideTable()->selectionAsText();
    QVERIFY(copied.startsWith(QStringLiteral("Stride\tHeel strike (s)")));
    QVERIFY(copied.contains(QStringLiteral("\n8\t")));
  }

  // The gait-phase plot opens at the strides, a long walk at its first dozen, a scroll bar under the plot to
  // pan over the rest: the simulated outdoor route's 512 strides across the pane had drawn one solid block of
  // signal and markers, and the demo's 16 strides took 19 of its 50 s across.
  void thePhasePlotOpensAtTheStrides() {
    const QString loop = writeSimulated("loop", 9, QStringLiteral("loop.csv"));  // 56 strides, 70 s
    QVERIFY(!loop.isEmpty());
    ReviewPage page;
    QString error;
    QVERIFY2(page.openRecording(loop, &error), qPrintable(error));
    const auto& strides = page.session()->analysis().strides;
    QCOMPARE(strides.size(), std::size_t{56});
    auto [from, to] = page.phaseChart()->visibleTimeRange();
    // The first stride (from standing) in view, and 11 more.
    QVERIFY(from < strides[0].end_s - 0.5 && to >= strides[11].end_s);
    QVERIFY2(to < strides[20].end_s, qPrintable(QString::number(to)));  // a dozen or so, not the walk
    QValueAxis* time = page.phaseChart()->timeAxis();
    QCOMPARE(time->tickInterval(), 2.0);  // round seconds (the axis's own tick count had put them at 6, 11, 17)
    QCOMPARE(time->labelFormat(), QStringLiteral("%.0f"));
    TimeScrollBar* bar = page.phaseScrollBar();
    QVERIFY(!bar->isHidden());
    QVERIFY(std::abs(bar->value() / 1000.0 - from) < 0.01);  // the groove starts at the recording's 0 s
    // The handle at the end of the groove shows the walk's end, the span kept.
    bar->setValue(bar->maximum());
    const auto [endFrom, endTo] = page.phaseChart()->visibleTimeRange();
    QVERIFY(endTo >= page.session()->analysis().navigation.time_s.back());
    QVERIFY(std::abs((endTo - endFrom) - (to - from)) < 0.01);
    // A stride selected zooms to it, and the bar follows it there.
    page.strideTable()->selectRow(40);
    std::tie(from, to) = page.phaseChart()->visibleTimeRange();
    QVERIFY(from < strides[40].start_s && to > strides[40].end_s);
    QVERIFY(!bar->isHidden());
    QVERIFY(std::abs(bar->value() / 1000.0 - from) < 0.01);
    QVERIFY(std::abs(bar->pageStep() / 1000.0 - (to - from)) < 0.01);
    QCOMPARE(time->tickInterval(), 0.5);  // a stride's few seconds: half seconds, one decimal
    QCOMPARE(time->labelFormat(), QStringLiteral("%.1f"));
    // The raw signals zoom to it too, with a scroll bar of their own.
    const auto* signalBar = page.gyroChart()->parentWidget()->findChild<TimeScrollBar*>();
    QVERIFY(signalBar && !signalBar->isHidden());
    QVERIFY(std::abs(signalBar->pageStep() / 1000.0 -
                     (page.gyroChart()->visibleRange_s().second - page.gyroChart()->visibleRange_s().first)) < 0.01);

    // A walk of 20 strides opens at all of them, without the standing before and after (a scroll away).
    QVERIFY(page.openRecording(m_walk, &error));
    const auto& walk = page.session()->analysis().strides;
    QCOMPARE(walk.size(), std::size_t{20});
    std::tie(from, to) = page.phaseChart()->visibleTimeRange();
    QVERIFY(from < walk.front().end_s - 0.5 && to >= walk[18].end_s);
    // The 3.7 s of standing before the first heel strike are out of view but for a stride's time and a margin.
    QVERIFY2(from > 1.0, qPrintable(QString::number(from)));
    QVERIFY(!bar->isHidden());
    // Zoomed out past the recording (a right click), nothing is left to scroll to.
    page.phaseChart()->timeAxis()->setRange(-10, 100);
    QVERIFY(bar->isHidden());
  }

  void movingAnEventIsUndoableAndAudited() {
    const QString wsPath = m_dir.filePath(QStringLiteral("review.passo"));
    auto ws = Workspace::open(wsPath.toStdString());
    QVERIFY(ws);
    ReviewPage page;
    page.setWorkspace(&*ws);
    QString error;
    QVERIFY(page.openRecording(m_walk, &error));
    StrideTableModel* model = page.strideModel();
    const int hs = model->columnOf("heel_strike_s");
    const int time = model->columnOf("duration_s");
    const double before = model->index(6, hs).data(Qt::EditRole).toDouble();
    const double timeBefore = model->index(6, time).data(Qt::EditRole).toDouble();

    // Through the table, as a clinician typing a new time: 30 ms later.
    QVERIFY(model->setData(model->index(6, hs), before + 0.03, Qt::EditRole));
    QCOMPARE(model->index(6, hs).data(Qt::EditRole).toDouble(), before + 0.03);
    QVERIFY(std::abs(model->index(6, time).data(Qt::EditRole).toDouble() - (timeBefore + 0.03)) < 1e-9);
    QVERIFY(page.summaryText().contains(QStringLiteral("1 events moved")));
    QUndoStack* undo = page.undoStack();
    QCOMPARE(undo->count(), 1);
    undo->undo();
    QCOMPARE(model->index(6, hs).data(Qt::EditRole).toDouble(), before);
    QCOMPARE(model->index(6, time).data(Qt::EditRole).toDouble(), timeBefore);
    undo->redo();
    QCOMPARE(model->index(6, hs).data(Qt::EditRole).toDouble(), before + 0.03);

    // A heel strike moved into the next stance is refused, and leaves nothing to undo.
    QSignalSpy refused(model, &StrideTableModel::correctionRefused);
    QVERIFY(!model->setData(model->index(6, hs), before + 0.5, Qt::EditRole));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(undo->count(), 1);

    // Excluding through the "in summary" box: one stride fewer in the summary; undo brings it back.
    const std::size_t used = page.session()->analysis().summary.strides;
    const QModelIndex box = model->index(6, model->inSummaryColumn());
    QCOMPARE(box.data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
    QVERIFY(model->setData(box, Qt::Unchecked, Qt::CheckStateRole));
    QCOMPARE(page.session()->analysis().summary.strides, used - 1);
    QCOMPARE(box.data(Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
    QVERIFY(model->flags(box) & Qt::ItemIsUserCheckable);  // the clinician's exclusion: undone by ticking it
    // The first stride is partial: out of the summary by the rule, its box unticked and not the clinician's.
    const QModelIndex first = model->index(0, model->inSummaryColumn());
    QVERIFY(page.session()->analysis().strides[0].flags.partial);
    QCOMPARE(first.data(Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
    QVERIFY(!(model->flags(first) & Qt::ItemIsUserCheckable));
    undo->undo();
    QCOMPARE(page.session()->analysis().summary.strides, used);

    // Every correction, done and undone, is in the workspace's audit log.
    auto log = ws->auditLog();
    QVERIFY(log);
    int corrections = 0;
    int undos = 0;
    for (const AuditEntry& e : *log) {
      corrections += e.action.rfind("correction: ", 0) == 0;
      undos += e.action.rfind("undo: ", 0) == 0;
    }
    QCOMPARE(corrections, 3);  // move, redo of the move, exclude
    QCOMPARE(undos, 2);
  }

  void exportsThePdfTheCsvAndBids() {
    ReviewPage page;
    QString error;
    QVERIFY(page.openRecording(m_walk, &error));
    ReportContext context;
    context.patientId = QStringLiteral("P-0007");
    context.demographics = Demographics{67, Sex::Female};
    page.setReportContext(context);
    page.selectStride(3);
    page.toggleSelectedExcluded();
    const QString pdf = m_dir.filePath(QStringLiteral("review.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    QFile file(pdf);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.read(5) == "%PDF-");
    if (!QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) {
      const QString text = pdfText(pdf);
      QVERIFY(text.contains(QStringLiteral("P-0007")));
      QVERIFY(text.contains(QStringLiteral("1 excluded by the clinician")));
      QVERIFY(text.contains(QStringLiteral("Page 3 of 3")));
    }
    const QString csv = m_dir.filePath(QStringLiteral("strides.csv"));
    QVERIFY2(page.exportCsv(csv, &error), qPrintable(error));
    QVERIFY(QFile::exists(m_dir.filePath(QStringLiteral("strides_summary.csv"))));
    QFile strides(csv);
    QVERIFY(strides.open(QIODevice::ReadOnly));
    QCOMPARE(strides.readAll().count('\n'), 21);
    const QString bids = m_dir.filePath(QStringLiteral("bids"));
    QVERIFY2(page.exportBids(bids, QStringLiteral("07"), QStringLiteral("walk"), &error), qPrintable(error));
    QVERIFY(QFile::exists(bids + QStringLiteral("/sub-07/motion/sub-07_task-walk_tracksys-imu_motion.tsv")));
    QVERIFY(QFile::exists(bids + QStringLiteral("/sub-07/motion/sub-07_task-walk_tracksys-imu_channels.tsv")));
    QVERIFY(QFile::exists(bids + QStringLiteral("/dataset_description.json")));
    QVERIFY(!page.exportBids(bids, QStringLiteral("0-7"), QStringLiteral("walk"), &error));
    QVERIFY(error.contains(QStringLiteral("letters and digits")));
  }

  // A patient's visits from a real workspace: three analysed sessions and one not analysed.
  // A shank recording in Review: its own analysis with the patient's measures and stored constant (from
  // the workspace), shown as the summary; the foot's views stay empty.
  // Two feet: the right foot's walk open, the left foot's added. The simulator walks one foot, so the
  // "left" is walk-90 (1.16 m strides, 1.33 s) beside walk-100 (1.27 m, 1.2 s): known asymmetry.
  void theOtherFootGivesTheSymmetry() {
    const QString left = writeSlowerLeftFoot(QStringLiteral("left.csv"));
    QVERIFY(!left.isEmpty());
    ReviewPage page;
    QVERIFY(openRightFoot(page));
    QString error;
    QSignalSpy said(&page, &ReviewPage::message);
    QVERIFY2(page.addOtherFoot(left, &error), qPrintable(error));
    // walk-90 beside walk-100 is not one walk: the means are compared, not the steps.
    QVERIFY2(!said.isEmpty() && said.last().at(0).toString().contains(QStringLiteral("do not keep one rhythm")),
             qPrintable(said.isEmpty() ? QString() : said.last().at(0).toString()));
    QVERIFY(!page.symmetry().empty());
    const SymmetryItem& length = page.symmetry().front();
    QCOMPARE(QString::fromStdString(length.key), QStringLiteral("stride_length_m"));
    QVERIFY2(std::abs(length.left - 1.16) < 0.01 && std::abs(length.right - 1.27) < 0.01,
             qPrintable(QStringLiteral("%1 / %2").arg(length.left).arg(length.right)));
    QVERIFY2(std::abs(length.indexPct - 100 * (1.16 - 1.27) / 1.215) < 1, qPrintable(QString::number(length.indexPct)));
    QVERIFY2(page.summaryText().contains(QStringLiteral("<b>Left / right</b>: Stride length 1.16 / 1.27 m (SI -9.")),
             qPrintable(page.summaryText()));
    page.resize(1400, 900);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_two_feet.png")));
    // The report prints the comparison under its summary.
    const QString pdf = m_dir.filePath(QStringLiteral("two_feet.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    const QString report = pdfText(pdf).simplified();
    QVERIFY2(report.contains(QStringLiteral("Stride length (m) 1.16 1.27 -9.")) &&
                 report.contains(QStringLiteral("Symmetry index (Robinson et al. 1987)")),
             qPrintable(report.left(3000)));
    // A new recording is compared with nothing until its other foot is added.
    QVERIFY(page.openRecording(m_walk, &error));
    QVERIFY(page.symmetry().empty());
  }

  // Both feet of one walk (the simulated left foot lands half a stride after the right, on the same clock):
  // step time and double support join the comparison, and stay when the other foot is shown.
  void bothFeetOfOneWalkGiveStepTimeAndDoubleSupport() {
    auto session = simulateScenario("left-walk-100", 10);
    QVERIFY(session);
    auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
    QVERIFY(si);
    QCOMPARE(QString::fromStdString(si->placement), QStringLiteral("foot_left"));
    const QString left = m_dir.filePath(QStringLiteral("left_of_the_walk.csv"));
    QVERIFY(writeRecordingCsv(*si, left.toStdString()));
    ReviewPage page;
    QVERIFY(openRightFoot(page));
    QString error;
    QSignalSpy said(&page, &ReviewPage::message);
    QVERIFY2(page.addOtherFoot(left, &error), qPrintable(error));
    QVERIFY(!said.isEmpty() && said.last().at(0).toString().endsWith(QStringLiteral("step time and double support")));
    for (int shown = 0; shown < 2; ++shown) {
      QVERIFY2(page.summaryText().contains(QStringLiteral("Step time 0.60 / 0.60 s (SI ")) &&
                   page.summaryText().contains(QStringLiteral("Double support 19.")),
               qPrintable(page.summaryText()));
      if (shown == 0) QVERIFY2(page.showOtherFoot(&error), qPrintable(error));
    }
    QCOMPARE(page.reportContext().placement, QStringLiteral("foot_left"));
    // The summary CSV of the export carries the comparison (the columns of passo-cli's summary CSVs).
    QVERIFY2(page.exportCsv(m_dir.filePath(QStringLiteral("two_feet.csv")), &error), qPrintable(error));
    QFile summary(m_dir.filePath(QStringLiteral("two_feet_summary.csv")));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(summary.readAll()).split(QLatin1Char('\n'));
    QVERIFY(lines.size() >= 2);
    const QStringList columns = lines[0].split(QLatin1Char(','));
    const QStringList cells = lines[1].split(QLatin1Char(','));
    QCOMPARE(cells.size(), columns.size());
    for (const char* column : {"step_time_s_left", "step_time_s_right"}) {
      const double stepTime = cells[columns.indexOf(QLatin1String(column))].toDouble();
      QVERIFY2(std::abs(stepTime - 0.6) < 0.005, column);  // the simulated truth
    }
    // Over the walk: both feet's strides on the one clock, the right foot's as triangles.
    page.tabs()->setCurrentIndex(1);
    page.resize(1400, 900);
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_two_feet_trend.png")));
    auto* trend = qobject_cast<QChartView*>(page.tabs()->currentWidget());
    QVERIFY(trend);
    const QStringList names = [&] {
      QStringList n;
      for (QAbstractSeries* series : trend->chart()->series()) n << series->name();
      return n;
    }();
    QVERIFY2(names.contains(QStringLiteral("right foot (triangles)")), qPrintable(names.join(QStringLiteral(", "))));
  }

  // With both feet added, the other foot's strides, plots and path can be shown in place of the first's:
  // the feet change places in the comparison, and each keeps the corrections the clinician made to it.
  void theOtherFootCanBeShown() {
    const QString left = writeSlowerLeftFoot(QStringLiteral("left_shown.csv"));
    QVERIFY(!left.isEmpty());
    ReviewPage page;
    QVERIFY(openRightFoot(page));
    QString error;
    QVERIFY(page.otherFootButton()->isEnabled());
    QVERIFY(!page.switchFootButton()->isEnabled());
    QVERIFY(!page.showOtherFoot(&error));
    // The same foot twice is no comparison.
    QVERIFY(!page.addOtherFoot(m_walk, &error));
    QVERIFY2(error.contains(QStringLiteral("is a foot_right recording; the other foot's (foot_left) is needed")),
             qPrintable(error));
    QVERIFY2(page.addOtherFoot(left, &error), qPrintable(error));
    QVERIFY(page.switchFootButton()->isEnabled());
    QCOMPARE(page.switchFootButton()->text(), QStringLiteral("Show the left foot"));
    const std::size_t rightStrides = page.session()->analysis().strides.size();
    page.session()->setExcluded(3, true);
    const std::size_t rightInSummary = page.session()->analysis().summary.strides;

    QVERIFY2(page.showOtherFoot(&error), qPrintable(error));
    QCOMPARE(page.session()->recording(), left);
    QCOMPARE(page.reportContext().placement, QStringLiteral("foot_left"));
    QCOMPARE(page.reportContext().otherFootRecording, m_walk);
    QCOMPARE(page.switchFootButton()->text(), QStringLiteral("Show the right foot"));
    QCOMPARE(page.strideModel()->rowCount(), 20);  // walk-90's strides
    QVERIFY(page.session()->corrections().empty());
    QVERIFY(!page.undoStack()->canUndo());  // the right foot's exclusion is not undone from the left's view
    // The comparison is the same walk's, sides kept: left 1.16 m against right 1.27 m.
    QVERIFY(!page.symmetry().empty());
    const SymmetryItem length = page.symmetry().front();
    QVERIFY2(std::abs(length.left - 1.16) < 0.01 && std::abs(length.right - 1.27) < 0.01,
             qPrintable(QStringLiteral("%1 / %2").arg(length.left).arg(length.right)));
    QVERIFY2(page.summaryText().contains(QStringLiteral("left_shown.csv")) &&
                 page.summaryText().contains(QStringLiteral("<b>Left foot</b>: 20 strides")),
             qPrintable(page.summaryText()));
    page.resize(1400, 900);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_other_foot.png")));
    page.session()->setExcluded(5, true);
    const std::size_t leftInSummary = page.session()->analysis().summary.strides;

    // Back to the right foot: its exclusion is there again, and the left's counts in the comparison.
    QVERIFY2(page.showOtherFoot(&error), qPrintable(error));
    QCOMPARE(page.session()->recording(), m_walk);
    QCOMPARE(page.session()->analysis().strides.size(), rightStrides);
    QVERIFY(page.session()->corrections().excludedStrides.contains(3));
    QCOMPARE(page.session()->analysis().summary.strides, rightInSummary);
    QVERIFY2(page.summaryText().contains(QStringLiteral("excluded by you")), qPrintable(page.summaryText()));
    QVERIFY2(page.showOtherFoot(&error), qPrintable(error));
    QVERIFY(page.session()->corrections().excludedStrides.contains(5));
    QCOMPARE(page.session()->analysis().summary.strides, leftInSummary);
  }

  // The session's placement (set when it starts) does not override a file's own: a shank recording opened
  // during a foot session is analysed as a shank; a file that names no placement takes the session's.
  void aRecordingsOwnPlacementDecides() {
    auto shank = simulateLegSession("shank-walk-100", 33);
    QVERIFY(shank);
    shank->recording.placement = "shank_left";
    const QString shankFile = m_dir.filePath(QStringLiteral("own_placement_shank.csv"));
    QVERIFY(writeRecordingCsv(shank->recording, shankFile.toStdString()));
    auto foot = simulateScenario("walk-100", 33);
    QVERIFY(foot);
    foot->recording.placement.clear();
    const QString footFile = m_dir.filePath(QStringLiteral("no_placement.csv"));
    QVERIFY(writeRecordingCsv(foot->recording, footFile.toStdString()));
    ReviewPage page;
    ReportContext context;
    context.placement = QStringLiteral("foot_right");
    page.setReportContext(context);
    QString error;
    QVERIFY2(page.openRecording(shankFile, &error), qPrintable(error));
    QCOMPARE(page.reportContext().placement, QStringLiteral("shank_left"));
    QVERIFY(page.segmentAnalysis().has_value());
    QVERIFY2(page.openRecording(footFile, &error), qPrintable(error));
    QCOMPARE(page.reportContext().placement, QStringLiteral("foot_right"));
    QVERIFY(!page.segmentAnalysis().has_value());
    QVERIFY(page.session()->hasAnalysis());
  }

  // A Timed Up and Go session: timed between the way-points the clinician marked (W), in Review's summary
  // and the report's header; without two way-points it says what is missing.
  void timedUpAndGoIsTimedBetweenTheWayPoints() {
    auto session = simulateScenario("walk-100", 12);
    QVERIFY(session);
    auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
    QVERIFY(si);
    const double t0 = si->time_s.front();
    si->metadata.emplace_back("note", "waypoint 1 at device time " + std::to_string(t0 + 2.0) + " s");
    si->metadata.emplace_back("note", "waypoint 2 at device time " + std::to_string(t0 + 9.0) + " s");
    si->metadata.emplace_back("note", "waypoint 3 at device time " + std::to_string(t0 + 15.3) + " s");
    const QString file = m_dir.filePath(QStringLiteral("tug.csv"));
    QVERIFY(writeRecordingCsv(*si, file.toStdString()));
    ReviewPage page;
    ReportContext context;
    context.placement = QStringLiteral("foot_right");
    context.protocol = QStringLiteral("Timed Up and Go");
    page.setReportContext(context);
    QString error;
    QVERIFY2(page.openRecording(file, &error), qPrintable(error));
    QVERIFY2(page.summaryText().contains(QStringLiteral(
                 "<b>Timed Up and Go</b>: 13.3 s, from the first way-point to the last (3 way-points; ")) &&
                 page.summaryText().contains(QStringLiteral("m walked); phases 7.0 / 6.3 s")),
             qPrintable(page.summaryText()));
    const QString pdf = m_dir.filePath(QStringLiteral("tug.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    const QString report = pdfText(pdf).simplified();
    // (The PDF's text has the "fi" ligature: matched around it.)
    QVERIFY2(report.contains(QStringLiteral("Test result 13.3 s, from the ")) &&
                 report.contains(QStringLiteral("way-point to the last (3 way-points; ")),
             qPrintable(report.left(1500)));
    // The same walk without its way-points.
    si->metadata.clear();
    const QString bare = m_dir.filePath(QStringLiteral("tug_bare.csv"));
    QVERIFY(writeRecordingCsv(*si, bare.toStdString()));
    QVERIFY2(page.openRecording(bare, &error), qPrintable(error));
    QVERIFY2(page.summaryText().contains(
                 QStringLiteral("not measured: Timed Up and Go is timed from the first way-point")) &&
                 page.summaryText().contains(QStringLiteral("0 marked")),
             qPrintable(page.summaryText()));
  }

  // Two devices recording at once give files of as many samples: the path shown is the open one's.
  void aRecordingOfAsManySamplesRedrawsThePath() {
    const QString second = writeSimulated("walk-100", 10, QStringLiteral("same_length.csv"));
    QVERIFY(!second.isEmpty());
    ReviewPage page;
    QString error;
    QVERIFY(page.openRecording(m_walk, &error));
    const Eigen::Vector3d firstEnd = page.session()->analysis().navigation.position_m.back();
    QVERIFY(page.openRecording(second, &error));
    const auto& nav = page.session()->analysis().navigation;
    QCOMPARE(page.pathView()->sourcePointCount(), nav.position_m.size());
    QVERIFY((firstEnd - nav.position_m.back()).norm() > 1e-6);  // else the check below could not fail
    QVERIFY(page.pathView()->sourcePositions().back() == nav.position_m.back());
  }

  // A shank recording over a link that dropped out twenty times: one warning per gap. The report lists
  // what fits above the signature block and counts the rest, and nothing is drawn over the block.
  void manyWarningsStayAboveTheSignature() {
    auto sim = simulateLegSession("shank-walk-100", 32);
    QVERIFY(sim);
    Recording cut = sim->recording;
    cut.time_s.clear();
    cut.acc.clear();
    cut.gyr.clear();
    cut.mag.clear();
    // Three times the walk, one after the other, with a 0.15 s gap every 4 s: about 20 gaps.
    const double length_s = sim->recording.time_s.back() + 0.5;
    for (int copy = 0; copy < 3; ++copy) {
      for (std::size_t k = 0; k < sim->recording.size(); ++k) {
        const double t = sim->recording.time_s[k] + copy * length_s;
        if (t > 2 && std::fmod(t, 4.0) < 0.15) continue;
        cut.time_s.push_back(t);
        cut.acc.push_back(sim->recording.acc[k]);
        cut.gyr.push_back(sim->recording.gyr[k]);
        if (sim->recording.hasMag()) cut.mag.push_back(sim->recording.mag[k]);
      }
    }
    const QString file = m_dir.filePath(QStringLiteral("shank_gaps.csv"));
    QVERIFY(writeRecordingCsv(cut, file.toStdString()));
    ReviewPage page;
    ReportContext context;
    context.placement = QStringLiteral("shank_right");
    page.setReportContext(context);
    QString error;
    QVERIFY2(page.openRecording(file, &error), qPrintable(error));
    QVERIFY2(page.segmentAnalysis().has_value(), qPrintable(page.summaryText()));
    const std::size_t warnings = page.segmentAnalysis()->warnings.size();
    QVERIFY2(warnings >= 12, qPrintable(QString::number(warnings)));
    const QString pdf = m_dir.filePath(QStringLiteral("gaps.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    // Where each line is on page 1 (pdftotext -bbox: one word a line, with its box in points).
    QProcess boxes;
    boxes.start(QStandardPaths::findExecutable(QStringLiteral("pdftotext")),
                {QStringLiteral("-bbox"), QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"),
                 QStringLiteral("1"), pdf, QStringLiteral("-")});
    QVERIFY(boxes.waitForFinished(20000));
    const QString html = QString::fromUtf8(boxes.readAllStandardOutput());
    double lowestWarning = 0, signatureTop = 1e9;
    QString previous;
    const QRegularExpression word(
        QStringLiteral("<word xMin=\"[0-9.]+\" yMin=\"([0-9.]+)\" xMax=\"[0-9.]+\" "
                       "yMax=\"([0-9.]+)\">([^<]*)</word>"));
    for (auto it = word.globalMatch(html); it.hasNext();) {
      const QRegularExpressionMatch m = it.next();
      const QString text = m.captured(3);
      if ((text == QStringLiteral("Warning:") || text == QStringLiteral("more")) &&
          m.captured(2).toDouble() > lowestWarning)
        lowestWarning = m.captured(2).toDouble();
      if (previous == QStringLiteral("Clinical") && text == QStringLiteral("interpretation"))
        signatureTop = std::min(signatureTop, m.captured(1).toDouble());
      previous = text;
    }
    QVERIFY2(html.contains(QStringLiteral("more")) && html.contains(QStringLiteral("warning(s):")),
             "the warnings that do not fit are not counted");
    QVERIFY2(
        lowestWarning > 0 && lowestWarning < signatureTop,
        qPrintable(
            QStringLiteral("warnings down to %1 pt, signature block from %2 pt").arg(lowestWarning).arg(signatureTop)));
  }

  // A real lower-back walk (mobgap's HA001, straight): the summary gives the steps' times by the side that
  // lands, as the report's table does (WaistAnalysis.MobgapStepTimesBySide checks them against the cameras).
  void aLowerBackRecordingShowsItsStepsBySide() {
    const auto trial =
        test::sharedData() / "mobgap-lowerback" / "data_csv" / "HA" / "001" / "TimeMeasure1_Test5_Trial1.csv";
    if (!std::filesystem::exists(trial)) QSKIP("mobgap's example data is not here");
    const QString path = m_dir.filePath(QStringLiteral("lower_back.csv"));
    {
      QFile out(path);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(QByteArray::fromStdString(test::mobgapAsPassoRecording(trial)));
    }
    ReviewPage page;
    QString error;
    QVERIFY2(page.openRecording(path, &error), qPrintable(error));
    QVERIFY2(page.summaryText().contains(QStringLiteral("<b>Left / right</b>: Step time 0.58 / 0.62 s (SI -6.5 %)")),
             qPrintable(page.summaryText()));
    const QString pdf = m_dir.filePath(QStringLiteral("lower_back.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    const QString printed = pdfText(pdf);
    QVERIFY2(QRegularExpression(QStringLiteral("Step time \\(s\\) +0\\.58 +0\\.62 +-6\\.5")).match(printed).hasMatch(),
             qPrintable(printed));
  }

  void aShankRecordingIsAnalysedForItsPlacement() {
    auto sim = simulateLegSession("shank-walk-100", 31);
    QVERIFY(sim);
    const QString file = m_dir.filePath(QStringLiteral("shank.csv"));
    for (double& t : sim->recording.time_s) t += 100;  // a device clock that does not start at 0
    QVERIFY(writeRecordingCsv(sim->recording, file.toStdString()));
    auto ws = Workspace::open(m_dir.filePath(QStringLiteral("shank.passo")).toStdString());
    QVERIFY(ws);
    Patient patient;
    patient.pseudonym = "P-0200";
    patient.legLength_m = 0.79;
    auto id = ws->addPatient(patient);
    QVERIFY(id);
    GaitModel model;
    model.patientId = *id;
    model.placement = "shank_right";
    model.lengthModel = "pendulum";
    model.k = 0.88;
    model.distance_m = 10;
    QVERIFY(ws->storeGaitModel(model));

    ReviewPage page;
    page.setWorkspace(&*ws);
    BodyMeasures body;
    body.legLength_m = patient.legLength_m;
    page.setPatient(*id, body);
    ReportContext context;
    context.placement = QStringLiteral("shank_right");
    context.protocol = QStringLiteral("10 m walk");
    page.setReportContext(context);
    QString error;
    QVERIFY2(page.openRecording(file, &error), qPrintable(error));
    QVERIFY(page.segmentAnalysis().has_value());
    // The 10 m walk's own result from the shank's strides, on its clock (from 100 s): walk-100's truth is
    // 1.27 m strides in 1.2 s, 1.06 m/s.
    const QRegularExpressionMatch speed =
        QRegularExpression(QStringLiteral("<b>10 m walk</b>: ([0-9.]+) m/s, speed over the middle 10 m"))
            .match(page.summaryText());
    QVERIFY2(speed.hasMatch() && std::abs(speed.captured(1).toDouble() - 1.058) < 0.053,
             qPrintable(page.summaryText()));
    const SegmentAnalysis& a = *page.segmentAnalysis();
    QCOMPARE(a.strides.size(), std::size_t{19});
    QVERIFY(a.summary.strideLength_m.n > 10);
    // The stored K applies: the mean stride within 5 % of the truth (1.27 m).
    QVERIFY2(std::abs(a.summary.strideLength_m.mean - 1.27) < 0.064,
             qPrintable(QString::number(a.summary.strideLength_m.mean)));
    const QString summary = page.summaryText();
    QVERIFY2(summary.contains(QStringLiteral("steps/min")) && summary.contains(QStringLiteral("K = 0.880")),
             qPrintable(summary));
    QVERIFY2(!summary.contains(QStringLiteral("fit it again")), qPrintable(summary));  // this algorithm's
    QCOMPARE(page.strideModel()->rowCount(), 0);
    // The stride table shows the segment's strides: the columns a shank fills, contacts by their name.
    const QAbstractItemModel* table = page.strideTable()->model();
    QCOMPARE(table->rowCount(), 19);
    const SegmentStrideTableModel* strides = page.segmentStrideModel();
    QVERIFY(strides->columnOf("toe_off_s") >= 0 && strides->columnOf("length_m") >= 0);
    QCOMPARE(strides->headerData(strides->columnOf("heel_strike_s"), Qt::Horizontal, Qt::DisplayRole).toString(),
             QStringLiteral("Initial contact (s)"));
    QCOMPARE(strides->headerData(strides->columnOf("toe_off_s"), Qt::Horizontal, Qt::DisplayRole).toString(),
             QStringLiteral("Final contact (s)"));
    QCOMPARE(strides->index(4, strides->columnOf("length_m")).data().toString(),
             QString::fromStdString(formatValue(a.strides[4].length_m, 2)));
    QCOMPARE(strides->index(4, strides->sideColumn()).data().toString(), QStringLiteral("R"));
    // The events on the signal they came from: every initial and final contact marked.
    QCOMPARE(page.phaseChart()->eventMarkerCount(),
             static_cast<int>(a.initialContacts_s.size() + a.finalContacts_s.size()));
    QVERIFY(!a.finalContacts_s.empty());
    QCOMPARE(page.gyroChart()->eventMarkerCount(),  // and on the raw signals
             static_cast<int>(a.initialContacts_s.size() + a.finalContacts_s.size()));
    // Choosing a stride shows it in the signals: from its first contact to its last, half a second around.
    page.strideTable()->selectRow(4);
    const auto [from, to] = page.gyroChart()->visibleRange_s();
    QVERIFY2(std::abs(from - (a.strides[4].start_s - 0.5)) < 1e-6 && std::abs(to - (a.strides[4].end_s + 0.5)) < 1e-6,
             qPrintable(QStringLiteral("%1..%2").arg(from).arg(to)));
    // Its CSV is the segment's (interfaces.md): a row per stride, with the side.
    const QString csv = m_dir.filePath(QStringLiteral("shank_strides.csv"));
    QVERIFY2(page.exportCsv(csv, &error), qPrintable(error));
    QFile csvFile(csv);
    QVERIFY(csvFile.open(QIODevice::ReadOnly));
    const QStringList csvLines = QString::fromUtf8(csvFile.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(csvLines.size(), 20);
    QVERIFY2(csvLines[0].contains(QStringLiteral("side")), qPrintable(csvLines[0]));
    QVERIFY(QFileInfo::exists(m_dir.filePath(QStringLiteral("shank_strides_summary.csv"))));
    // Its report is the segment's: the placement, the model with the stored K, its strides.
    const QString pdf = m_dir.filePath(QStringLiteral("shank.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    const QString report = pdfText(pdf);
    QVERIFY2(report.contains(QStringLiteral("right shank")) && report.contains(QStringLiteral("K = 0.88")) &&
                 report.contains(QStringLiteral("Final contact")) && report.contains(QStringLiteral("Page 2 of")),
             qPrintable(report));
    page.resize(1400, 900);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_shank.png")));
    auto* tabs = page.findChild<QTabWidget*>();
    QVERIFY(tabs);
    tabs->setCurrentIndex(1);  // over the walk
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_shank_trend.png")));
    tabs->setCurrentIndex(2);  // the raw signals, zoomed to stride 5, with the contacts along the top
    QVERIFY(page.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_shank_signals.png")));

    // The walk was 19 strides of 1.27 m between its first and last heel strike: its personal K, stored
    // with the patient and applied at once.
    QSignalSpy said(&page, &ReviewPage::message);
    QVERIFY2(page.fitPersonalConstant(19 * 1.27, &error), qPrintable(error));
    auto stored = ws->latestGaitModel(*id, "shank_right");
    QVERIFY(stored && stored->has_value());
    QCOMPARE((*stored)->distance_m, 19 * 1.27);  // the new one, not the 10 m walk's 0.88
    QCOMPARE(QString::fromStdString((*stored)->source), file);
    const double fitted = page.segmentAnalysis()->summary.strideLength_m.mean;
    QVERIFY2(std::abs(fitted - 1.27) < 0.02, qPrintable(QString::number(fitted)));
    QVERIFY2(page.summaryText().contains(QStringLiteral("K = %1").arg((*stored)->k, 0, 'f', 3)),
             qPrintable(page.summaryText()));
    QCOMPARE(said.size(), 1);  // before the thigh: one message
    QVERIFY2(said[0][0].toString().contains(QStringLiteral("stored with the patient")),
             qPrintable(said[0][0].toString()));
    // The same leg's thigh beside it: the double-segment model (the pendulum's K is not its constant).
    auto thighSim = simulateLegSession("thigh-walk-100", 31);
    QVERIFY(thighSim);
    const QString thighFile = m_dir.filePath(QStringLiteral("thigh.csv"));
    const QString lateThigh = m_dir.filePath(QStringLiteral("thigh_other_clock.csv"));
    QVERIFY(writeRecordingCsv(thighSim->recording, lateThigh.toStdString()));  // not the shank's time base
    for (double& t : thighSim->recording.time_s) t += 100;
    QVERIFY(writeRecordingCsv(thighSim->recording, thighFile.toStdString()));
    QVERIFY(!page.addThighRecording(lateThigh, &error));
    QVERIFY2(error.contains(QStringLiteral("time base")), qPrintable(error));
    QVERIFY(page.segmentAnalysis() && page.segmentAnalysis()->lengthModel.find("pendulum") != std::string::npos);
    QVERIFY2(page.addThighRecording(thighFile, &error), qPrintable(error));
    const SegmentAnalysis& pair = *page.segmentAnalysis();
    QVERIFY2(pair.lengthModel.find("double segment") != std::string::npos, pair.lengthModel.c_str());
    QVERIFY2(page.summaryText().contains(QStringLiteral("general constant")), qPrintable(page.summaryText()));
    QCOMPARE(pair.strides.size(), std::size_t{19});
    QVERIFY(pair.summary.strideLength_m.n > 10);
    // Its own K from the same walk: the pair then measures the walk's 1.27 m strides.
    QVERIFY2(page.fitPersonalConstant(19 * 1.27, &error), qPrintable(error));
    auto pairModel = ws->latestGaitModel(*id, "shank_right");
    QVERIFY(pairModel && pairModel->has_value());
    QCOMPARE(QString::fromStdString((*pairModel)->lengthModel), QStringLiteral("double-segment"));
    QVERIFY2(std::abs(page.segmentAnalysis()->summary.strideLength_m.mean - 1.27) < 0.02,
             qPrintable(QString::number(page.segmentAnalysis()->summary.strideLength_m.mean)));
    // A model another algorithm fitted still applies (the shank alone again), and the summary says to fit it
    // again.
    model.algorithmVersion = "0.3.0";
    QVERIFY(ws->storeGaitModel(model));
    QVERIFY2(page.openRecording(file, &error), qPrintable(error));
    QVERIFY2(page.summaryText().contains(QStringLiteral("fitted by algorithm 0.3.0, this is ")),
             qPrintable(page.summaryText()));
    // Without a patient there is nowhere to keep it: refused, with the reason.
    ReviewPage anonymous;
    anonymous.setReportContext(context);
    QVERIFY(anonymous.openRecording(file, &error));
    QVERIFY(!anonymous.fitPersonalConstant(24.13, &error));
    QVERIFY2(error.contains(QStringLiteral("patient")), qPrintable(error));
  }

  // A thigh recorded by a second device, its clock 100 s behind the shank's: each file's device_clock note
  // puts it on the shank's time base, and the pair measures what the pair on one clock measures. With
  // the note on one file only, the two cannot be aligned: refused, saying so.
  void aSecondDevicesThighIsPutOnTheShanksClock() {
    auto shank = simulateLegSession("shank-walk-100", 31);
    auto thigh = simulateLegSession("thigh-walk-100", 31);
    QVERIFY(shank && thigh);
    for (double& t : shank->recording.time_s) t += 100;
    auto write = [&](Recording r, const char* name, const char* clock) {
      if (clock) r.metadata.emplace_back("note", clock);
      const QString path = m_dir.filePath(QString::fromLatin1(name));
      return writeRecordingCsv(r, path.toStdString()) ? path : QString();
    };
    const QString shankFile =
        write(shank->recording, "clock_shank.csv", "device_clock: offset_s=1700000000 drift_ppm=0");
    const QString ownClock =
        write(thigh->recording, "clock_thigh.csv", "device_clock: offset_s=1700000100 drift_ppm=0");
    const QString noClock = write(thigh->recording, "clock_thigh_none.csv", nullptr);
    for (double& t : thigh->recording.time_s) t += 100;
    const QString sameClock = write(thigh->recording, "same_clock_thigh.csv", nullptr);
    QVERIFY(!shankFile.isEmpty() && !ownClock.isEmpty() && !noClock.isEmpty() && !sameClock.isEmpty());
    auto pairLength = [&](const QString& shankPath, const QString& thighPath, QString* error) {
      ReviewPage page;
      BodyMeasures body;
      body.legLength_m = 0.79;
      page.setPatient(0, body);
      ReportContext context;
      context.placement = QStringLiteral("shank_right");
      page.setReportContext(context);
      if (!page.openRecording(shankPath, error) || !page.addThighRecording(thighPath, error)) return -1.0;
      return page.segmentAnalysis()->summary.strideLength_m.mean;
    };
    QString error;
    const QString plainShank = m_dir.filePath(QStringLiteral("clock_shank_plain.csv"));
    QVERIFY(writeRecordingCsv(shank->recording, plainShank.toStdString()));
    const double oneClock = pairLength(plainShank, sameClock, &error);
    QVERIFY2(oneClock > 1, qPrintable(error));
    const double aligned = pairLength(shankFile, ownClock, &error);
    QVERIFY2(std::abs(aligned - oneClock) < 1e-9,
             qPrintable(QStringLiteral("%1 vs %2: %3").arg(aligned).arg(oneClock).arg(error)));
    QCOMPARE(pairLength(shankFile, noClock, &error), -1.0);
    QVERIFY2(error.contains(QStringLiteral("only the first recording has its device clock")), qPrintable(error));
  }

  // The seed's walking-speed calibration in Review: this walk (cadence 100) and the same leg's walks at
  // 90, 110 and 120, each with its distance between the first and last initial contact; the patient's line
  // is stored and the walk's strides then take their length from their time alone (no leg length).
  void aSpeedCalibrationIsStoredAndApplied() {
    auto ws = Workspace::open(m_dir.filePath(QStringLiteral("speed.passo")).toStdString());
    QVERIFY(ws);
    Patient patient;
    patient.pseudonym = "P-0300";
    auto id = ws->addPatient(patient);
    QVERIFY(id);
    QStringList files;
    std::vector<double> distances;
    for (const char* scenario : {"shank-walk-100", "shank-walk-90", "shank-walk-110", "shank-walk-120"}) {
      auto sim = simulateLegSession(scenario, 7);
      QVERIFY(sim);
      const QString file = m_dir.filePath(QString::fromLatin1(scenario) + QStringLiteral(".csv"));
      QVERIFY(writeRecordingCsv(sim->recording, file.toStdString()));
      files << file;
      double d = 0;  // the truth's strides between the first and the last heel strike (not the first step)
      for (const StrideTruth& stride : sim->strides) d += stride.duration_s > 0 ? stride.length_m : 0;
      distances.push_back(d);
    }
    ReviewPage page;
    page.setWorkspace(&*ws);
    page.setPatient(*id, BodyMeasures{});
    ReportContext context;
    context.placement = QStringLiteral("shank_right");
    page.setReportContext(context);
    QString error;
    QVERIFY2(page.openRecording(files[0], &error), qPrintable(error));
    QVERIFY(page.segmentAnalysis() && page.segmentAnalysis()->summary.strideLength_m.n == 0);  // no leg length
    const QStringList others = files.mid(1);
    QVERIFY(!page.fitSpeedRegression(others.mid(0, 1), {distances[0], distances[1]}, &error));
    QVERIFY2(error.contains(QStringLiteral("three or more")), qPrintable(error));
    auto thigh = simulateLegSession("thigh-walk-100", 7);
    QVERIFY(thigh);
    const QString thighFile = m_dir.filePath(QStringLiteral("speed_thigh.csv"));
    QVERIFY(writeRecordingCsv(thigh->recording, thighFile.toStdString()));
    QVERIFY(!page.fitSpeedRegression({others[0], thighFile}, {distances[0], distances[1], distances[2]}, &error));
    QVERIFY2(error.contains(QStringLiteral("thigh_right")), qPrintable(error));

    QSignalSpy said(&page, &ReviewPage::message);
    QVERIFY2(page.fitSpeedRegression(others, distances, &error), qPrintable(error));
    auto stored = ws->latestGaitModel(*id, "shank_right");
    QVERIFY(stored && stored->has_value() && (*stored)->speedRegression);
    QCOMPARE(QString::fromStdString((*stored)->lengthModel), QStringLiteral("speed-regression"));
    QVERIFY2((*stored)->speedRegression->r2 > 0.95,  // the seed's table is nearly a line: 0.977
             qPrintable(QString::number((*stored)->speedRegression->r2)));
    const SegmentAnalysis& a = *page.segmentAnalysis();
    QVERIFY2(a.lengthModel.find("speed regression") != std::string::npos, a.lengthModel.c_str());
    QVERIFY(a.summary.strideLength_m.n > 10);
    QVERIFY2(std::abs(a.summary.strideLength_m.mean - 1.27) < 0.04,
             qPrintable(QString::number(a.summary.strideLength_m.mean)));
    QVERIFY2(page.summaryText().contains(QStringLiteral("speed regression (fitted")), qPrintable(page.summaryText()));
    QCOMPARE(said.size(), 1);
    QVERIFY2(said[0][0].toString().contains(QStringLiteral("from 4 walks")), qPrintable(said[0][0].toString()));
  }

  void visitsShowTheTrend() {
    auto ws = Workspace::open(m_dir.filePath(QStringLiteral("visits.passo")).toStdString());
    QVERIFY(ws);
    Patient patient;
    patient.pseudonym = "P-0100";
    auto id = ws->addPatient(patient);
    QVERIFY(id);
    const std::array<const char*, 3> scenarios{"walk-90", "walk-100", "walk-110"};
    for (std::size_t k = 0; k < scenarios.size(); ++k) {
      SessionRecord session;
      session.patientId = *id;
      session.date = "2026-0" + std::to_string(k + 1) + "-15T10:00:00Z";
      session.protocol = "10 m walk";
      auto sessionId = ws->addSession(session);
      QVERIFY(sessionId);
      auto sim = simulateScenario(scenarios[k], 20 + k);
      auto a = analyzeFoot(*applyCalibration(sim->recording, truthCalibration(sim->model, sim->site.fieldUt)));
      QVERIFY(a);
      auto json = analysisJson(*a, "walk.csv");
      // The last two visits had both feet: their asymmetry is stored with them.
      if (k == 1) json["symmetry"] = symmetryJson({{"stride_length_m", "m", 1.25, 1.29, -3.1, 2}});
      if (k == 2) json["symmetry"] = symmetryJson({{"step_time_s", "s", 0.52, 0.58, -10.9, 2}});
      QVERIFY(ws->storeAnalysis(*sessionId, std::nullopt, json.dump(), "0.1.0"));
    }
    SessionRecord pending;
    pending.patientId = *id;
    pending.date = "2026-05-01T09:00:00Z";
    pending.protocol = "free walk";
    QVERIFY(ws->addSession(pending));
    ReviewPage page;
    QString error;
    QVERIFY2(page.showVisits(*ws, *id, &error), qPrintable(error));
    QCOMPARE(page.visitsView()->visitCount(), 4);
    QCOMPARE(page.visitsView()->trendPointCount(), 4 * 3);  // four parameters, three analysed visits
    // Left / right over the visits, where measured: the step time's index on the third visit only.
    const QTableWidget* table = page.visitsView()->table();
    int stepColumn = -1;
    for (int c = 0; c < table->columnCount(); ++c) {
      if (table->horizontalHeaderItem(c)->text().startsWith(QStringLiteral("Step time"))) stepColumn = c;
    }
    QVERIFY(stepColumn >= 0);
    QCOMPARE(table->item(2, stepColumn)->text(), QStringLiteral("-10.9"));
    QCOMPARE(table->item(1, stepColumn)->text(), QStringLiteral("—"));
    // And plotted: one stride-length index, one step-time index.
    QCOMPARE(page.visitsView()->symmetryPointCount(), 2);
    page.visitsView()->resize(900, 800);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    QVERIFY(page.visitsView()->grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/review_visits.png")));
  }

  // The report of a session's walk ends with the patient's visits (theirs and this one, in bold), the
  // change since the earlier ones; a recording that is not the session's has no such page.
  void theReportEndsWithThePatientsVisits() {
    auto ws = Workspace::open(m_dir.filePath(QStringLiteral("report_visits.passo")).toStdString());
    QVERIFY(ws);
    Patient patient;
    patient.pseudonym = "P-0200";
    auto id = ws->addPatient(patient);
    QVERIFY(id);
    auto addSession = [&](const std::string& date) {
      SessionRecord session;
      session.patientId = *id;
      session.date = date;
      session.protocol = "10 m walk";
      return ws->addSession(session);
    };
    auto sim = simulateScenario("walk-90", 31);
    auto earlier = analyzeFoot(*applyCalibration(sim->recording, truthCalibration(sim->model, sim->site.fieldUt)));
    QVERIFY(earlier);
    for (const char* date : {"2026-01-15T10:00:00Z", "2026-02-15T10:00:00Z"}) {
      auto session = addSession(date);
      QVERIFY(session);
      QVERIFY(ws->storeAnalysis(*session, std::nullopt, analysisJson(*earlier, "walk.csv").dump(), "0.4.0"));
    }
    auto today = addSession("2026-03-15T10:00:00Z");
    QVERIFY(today);
    ReviewPage page;
    page.setWorkspace(&*ws);
    page.setPatient(*id, {});
    page.setSessionRecording(m_walk, *today);
    ReportContext context;
    context.patientId = QStringLiteral("P-0200");
    page.setReportContext(context);
    QString error;
    QVERIFY2(page.openRecording(m_walk, &error), qPrintable(error));  // stored as the third visit
    QCOMPARE(page.visitsView()->visitCount(), 3);
    const QString pdf = m_dir.filePath(QStringLiteral("visits_report.pdf"));
    QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
    const QString text = pdfText(pdf);
    QVERIFY2(text.contains(QStringLiteral("The patient's visits")) && text.contains(QStringLiteral("Page 4 of 4")),
             qPrintable(text));
    // walk-90's visits (0.87 m/s, 1.16 m) and this one, walk-100's (1.06 m/s, 1.27 m).
    for (const char* row :
         {"2026-01-15 +10 m walk +0\\.87 +1\\.16 +1\\.33", "2026-03-15 +10 m walk +1\\.06 +1\\.27 +1\\.20"}) {
      QVERIFY2(text.contains(QRegularExpression(QLatin1String(row))), row);
    }
    QVERIFY(text.contains(QStringLiteral("Speed and stride length over the visits")));
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));  // to look at: pdftoppm -f 4 report_visits.pdf
    QFile::remove(QStringLiteral(PASSO_SCREENSHOT_DIR "/report_visits.pdf"));
    QVERIFY(QFile::copy(pdf, QStringLiteral(PASSO_SCREENSHOT_DIR "/report_visits.pdf")));
    // Another file opened: its report is not the session's, and has no visits page.
    const QString other = writeSlowerLeftFoot(QStringLiteral("not_the_session.csv"));
    QVERIFY2(page.openRecording(other, &error), qPrintable(error));
    const QString otherPdf = m_dir.filePath(QStringLiteral("not_the_session.pdf"));
    QVERIFY2(page.exportPdf(otherPdf, &error), qPrintable(error));
    const QString otherText = pdfText(otherPdf);
    QVERIFY(!otherText.contains(QStringLiteral("The patient's visits")) && otherText.contains(QStringLiteral("of 3")));
  }

  // The workflow's Report step: which walk it is of (or that there is none), and the clinician's name and
  // interpretation in the PDF, the header's "Clinician" line and the interpretation box; an interpretation
  // longer than its box is cut there with an ellipsis, above the signature.
  void theReportPagePrintsTheCliniciansInterpretation() {
    ReviewPage review;
    ReportPage report(&review);
    QVERIFY(!report.pdfButton()->isEnabled() && !report.csvButton()->isEnabled());
    QVERIFY2(report.subjectText().contains(QStringLiteral("No walk to report yet")), qPrintable(report.subjectText()));
    ReportContext context;
    context.patientId = QStringLiteral("P-0400");
    context.protocol = QStringLiteral("10 m walk");
    context.sessionDate = QStringLiteral("2026-12-15");
    context.placement = QStringLiteral("foot_right");
    review.setReportContext(context);
    QString error;
    QVERIFY2(review.openRecording(m_walk, &error), qPrintable(error));
    report.refresh();
    QVERIFY(report.pdfButton()->isEnabled() && report.csvButton()->isEnabled());
    QVERIFY2(report.subjectText().contains(QStringLiteral("walk.csv (patient P-0400, 10 m walk, 2026-12-15)")),
             qPrintable(report.subjectText()));
    report.setClinician(QStringLiteral("Dr A. Rossi"));
    report.setInterpretation(QStringLiteral("Symmetric gait at a normal speed for age; no change since March."));
    const QString pdf = m_dir.filePath(QStringLiteral("interpreted.pdf"));
    QVERIFY2(review.exportPdf(pdf, &error), qPrintable(error));
    const QString first = pdfText(pdf, 1);
    QVERIFY2(first.contains(QRegularExpression(QStringLiteral("Clinician +Dr A\\. Rossi"))), qPrintable(first));
    QVERIFY2(first.contains(QStringLiteral("Reviewed by: Dr A. Rossi, ___")), qPrintable(first));  // signs beside
    QVERIFY2(first.contains(QRegularExpression(
                 QStringLiteral("Clinical interpretation\\s+Symmetric gait at a normal speed for age; no change since "
                                "March\\.\\s+Reviewed by"))),
             qPrintable(first));
    // A whole letter does not fit the box: it is cut there, and the signature line stays below it.
    QString letter;
    for (int i = 0; i < 60; ++i) letter += QStringLiteral("Sentence %1 of a long interpretation. ").arg(i);
    report.setInterpretation(letter);
    QVERIFY2(review.exportPdf(pdf, &error), qPrintable(error));
    const QString cut = pdfText(pdf, 1);
    QVERIFY2(cut.contains(QRegularExpression(QStringLiteral("Sentence 1 of a long.*…\\s+Reviewed by"),
                                             QRegularExpression::DotMatchesEverythingOption)) &&
                 !cut.contains(QStringLiteral("Sentence 59 ")),
             qPrintable(cut));
    // Another walk opened: its own interpretation, the same clinician.
    QVERIFY2(review.openRecording(m_walk, &error), qPrintable(error));
    QVERIFY2(review.exportPdf(pdf, &error), qPrintable(error));
    const QString next = pdfText(pdf, 1);
    QVERIFY2(!next.contains(QStringLiteral("Sentence")) && next.contains(QStringLiteral("Dr A. Rossi")),
             qPrintable(next));
  }

  // The core's sentences reach the reader in the reader's language: each of collectCoreSentences's is known
  // and translated, its numbers kept; a sentence nobody has translated stays in English, not lost. The table
  // matches the core's English whole, so this is what tells it from a core whose wording changed.
  void theCoresWarningsAreTranslated() {
    std::vector<std::string> warnings;
    collectCoreSentences(warnings);
    if (QTest::currentTestFailed()) return;
    for (const char* expected : {"short hole(s)",
                                 "lost samples for over 0.03 s",
                                 "gap(s) over",
                                 "the accelerometer reads 1.05",
                                 "the magnetometer has no calibration",
                                 "the last line is incomplete",
                                 "the pendulum model needs the leg length",
                                 "general constant K = 1",
                                 "leg pendulum over stance",
                                 "mid-swing peaks",
                                 "too short to analyse",
                                 "the foot never left the ground",
                                 "no valid stride found",
                                 "do not seem to be the accelerometer's: read as (",
                                 "does not move like a lower back",
                                 "does not move like a shank",
                                 "does not fit the calibration",
                                 "the gyro was never still long enough",
                                 "not enough static poses",
                                 "the session has no magnetometer columns",
                                 "beyond what any gyroscope measures",
                                 "is time_s in milliseconds or microseconds",
                                 "gait analysis needs 10 Hz at least"}) {
      QVERIFY2(std::any_of(warnings.begin(), warnings.end(),
                           [&](const std::string& w) { return w.find(expected) != std::string::npos; }),
               expected);
    }
    for (const std::string& w : warnings) QCOMPARE(CoreText::of(w), QString::fromStdString(w));  // English
    for (const QString& language : {QStringLiteral("it"), QStringLiteral("de")}) {
      QTranslator translator;
      QVERIFY(translator.load(QStringLiteral(":/i18n/passo_%1.qm").arg(language)));
      QCoreApplication::installTranslator(&translator);
      for (const std::string& w : warnings) {
        const QString translated = CoreText::of(w);
        QVERIFY2(translated != QString::fromStdString(w), qPrintable(language + QStringLiteral(": ") + translated));
        // The numbers carried over: the English's first number is in the translation.
        const QRegularExpressionMatch number =
            QRegularExpression(QStringLiteral("[0-9]+(\\.[0-9]+)?")).match(QString::fromStdString(w));
        if (number.hasMatch()) QVERIFY2(translated.contains(number.captured()), qPrintable(translated));
      }
      if (language == QStringLiteral("it")) {
        QCOMPARE(CoreText::of("16 short hole(s) in the recording (under 0.1 s: lost samples) integrated across"),
                 QStringLiteral("16 brevi lacune nella registrazione (sotto 0.1 s: campioni persi), integrate"));
      }
      QCOMPARE(CoreText::of("a warning no table knows"), QStringLiteral("a warning no table knows"));
      // A sentence carrying a file's own text (a cut-off file's name, a vendor export's sensor label) as long
      // as a hostile file makes it: translated, not a crash (libstdc++'s std::regex, which recursed once a
      // character, overflowed the stack here).
      const std::string longName(200000, 'x');
      const std::string longWarning = longName + ":3: the last line is incomplete (file cut off?) and was ignored";
      const QString longTranslated = CoreText::of(longWarning);
      QVERIFY(longTranslated.startsWith(QString::fromStdString(longName)) &&
              longTranslated != QString::fromStdString(longWarning));
      const std::string usualName =
          std::string(200, 'x') + ".csv:3: the last line is incomplete (file cut off?) and was ignored";
      QVERIFY(CoreText::of(usualName) != QString::fromStdString(usualName));
      QCoreApplication::removeTranslator(&translator);
    }
  }

  // The Report step shows the PDF that Save writes, rendered: as many pages, the clinician's name and
  // interpretation in it a moment after the typing stops; nothing is written while the step is hidden.
  void theReportPagePreviewsThePdfItWillSave() {
    ReviewPage review;
    ReportPage report(&review);
    report.resize(1400, 900);
    report.show();
    QVERIFY(QTest::qWaitForWindowExposed(&report));
    QCOMPARE(report.preview()->pageCount(), 0);
    QVERIFY2(report.previewStatus().contains(QStringLiteral("once a walk is reviewed")),
             qPrintable(report.previewStatus()));
    QString error;
    QVERIFY2(openRightFoot(review), "walk");
    // Written on a thread of its own: the call returns at once, saying so while there is no page to show.
    report.updatePreview();
    QVERIFY(report.previewPending());
    QVERIFY2(report.previewStatus().contains(QStringLiteral("Writing")), qPrintable(report.previewStatus()));
    QTRY_VERIFY_WITH_TIMEOUT(!report.previewPending(), 10000);
    const QString pdf = m_dir.filePath(QStringLiteral("previewed.pdf"));
    QVERIFY2(review.exportPdf(pdf, &error), qPrintable(error));
    const auto pages = static_cast<int>(pdfText(pdf).count(QChar(u'\f')));  // pdftotext ends each page with a form feed
    QVERIFY(pages >= 2);
    QCOMPARE(report.preview()->pageCount(), pages);
    QVERIFY2(report.previewStatus().contains(QStringLiteral("saved: %1 page").arg(pages)),
             qPrintable(report.previewStatus()));
    const QString typed = QStringLiteral("Cadence within the normal band; no change since March.");
    report.setClinician(QStringLiteral("Dr A. Rossi"));
    report.setInterpretation(typed);
    QVERIFY(!report.preview()->getAllText(0).text().contains(QStringLiteral("no change since March")));  // typing
    QTRY_VERIFY_WITH_TIMEOUT(report.preview()->getAllText(0).text().contains(QStringLiteral("no change since March")),
                             5000);
    QVERIFY2(report.preview()->getAllText(0).text().contains(QStringLiteral("Dr A. Rossi")),
             qPrintable(report.preview()->getAllText(0).text()));
    // Page 1 as the document renders it, and the view drawing it: pages with ink on white paper.
    const QImage first = onWhite(report.preview()->render(0, QSize(827, 1170)));
    const double pageInk = inkFraction(first);
    QVERIFY2(pageInk > 0.02 && pageInk < 0.4, qPrintable(QString::number(pageInk)));
    QTRY_VERIFY_WITH_TIMEOUT(inkFraction(report.previewView()->viewport()->grab().toImage()) > 0.02, 5000);
    QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
    first.save(QStringLiteral(PASSO_SCREENSHOT_DIR "/report_preview_page1.png"));
    report.grab().save(QStringLiteral(PASSO_SCREENSHOT_DIR "/report_page_preview.png"));
    // Rewritten while the clinician reads page 2, the preview stays on page 2.
    report.previewView()->pageNavigator()->jump(1, {});
    report.setInterpretation(typed + QStringLiteral(" Reviewed on page 2."));
    QTRY_VERIFY_WITH_TIMEOUT(report.preview()->getAllText(0).text().contains(QStringLiteral("Reviewed on page 2")),
                             5000);
    QCOMPARE(report.previewView()->pageNavigator()->currentPage(), 1);
    // Hidden, the step writes nothing; shown again, it catches up with what changed.
    report.hide();
    report.setInterpretation(QStringLiteral("Changed while the step was hidden."));
    QTest::qWait(1200);
    QVERIFY(report.preview()->getAllText(0).text().contains(QStringLiteral("no change since March")));
    report.show();
    QTRY_VERIFY_WITH_TIMEOUT(
        report.preview()->getAllText(0).text().contains(QStringLiteral("Changed while the step was hidden")), 5000);
  }

  // The interpretation of a session's walk is kept with the session: written, left, and found again when the
  // walk is reviewed again; a walk that is no session's starts empty and says where its interpretation is.
  void theInterpretationIsKeptWithTheSession() {
    auto ws = Workspace::open(m_dir.filePath(QStringLiteral("interpreted.passo")).toStdString());
    QVERIFY(ws);
    auto patient =
        ws->addPatient(Patient{0, "P-0401", "", std::nullopt, "", std::nullopt, std::nullopt, std::nullopt, ""});
    auto session = ws->addSession({0, *patient, "2026-12-15T09:00:00Z", "10 m walk", "foot_right", "", std::nullopt});
    QVERIFY(session);
    ReviewPage review;
    review.setWorkspace(&*ws);
    ReportPage report(&review);
    review.setSessionRecording(m_walk, *session);
    QString error;
    QVERIFY2(review.openRecording(m_walk, &error), qPrintable(error));
    QVERIFY(report.interpretation().isEmpty() && report.keptText().isEmpty());
    const QString text = QStringLiteral("Antalgic gait on the left; stance 64 %. Review in 3 months.");
    report.setClinician(QStringLiteral("Dr B. Weber"));
    report.setInterpretation(text);
    report.keepInterpretation();
    report.keepInterpretation();  // unchanged: not written twice
    auto written = ws->interpretationsOf(*session);
    QVERIFY(written);
    QCOMPARE(written->size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(written->back().text), text);
    QCOMPARE(QString::fromStdString(written->back().clinician), QStringLiteral("Dr B. Weber"));
    QVERIFY2(report.keptText().contains(QStringLiteral("Kept with the session")), qPrintable(report.keptText()));

    const QString other = m_dir.filePath(QStringLiteral("not_a_session.csv"));
    QFile::remove(other);
    QVERIFY(QFile::copy(m_walk, other));
    QVERIFY2(review.openRecording(other, &error), qPrintable(error));
    QVERIFY(report.interpretation().isEmpty());
    QVERIFY2(report.keptText().contains(QStringLiteral("no session")), qPrintable(report.keptText()));
    report.setInterpretation(QStringLiteral("A walk outside the workspace."));
    QVERIFY2(review.openRecording(m_walk, &error), qPrintable(error));  // back to the session's walk
    QCOMPARE(report.interpretation(), text);
    QVERIFY2(report.keptText().contains(QStringLiteral("written 20")), qPrintable(report.keptText()));
    QCOMPARE(ws->interpretationsOf(*session)->size(), std::size_t{1});  // the other walk's went nowhere
    report.setInterpretation(text + QStringLiteral(" Orthotic advised."));
    QVERIFY2(review.openRecording(other, &error), qPrintable(error));  // leaving it keeps the change
    QCOMPARE(ws->interpretationsOf(*session)->size(), std::size_t{2});
  }

  // A gait-cycle plot's title in a narrow pane: Italian's "Beccheggio del piede: media ± DS di 7 cicli" was
  // cut with an ellipsis at 70 % of its size; it now breaks after its colon and reads whole at 85 % or
  // more, and a wide pane keeps it on one line. The cycle's ticks are its quarters.
  void aCycleTitleBreaksRatherThanBeingCut() {
    QTranslator translator;
    QVERIFY(translator.load(QStringLiteral(":/i18n/passo_it.qm")));
    QCoreApplication::installTranslator(&translator);
    GaitCycleCurve curve;
    for (int p = 0; p <= 100; ++p) {
      curve.percent.push_back(p);
      curve.mean.push_back(std::sin(p / 16.0));
      curve.sd.push_back(0.1);
    }
    curve.strides = 7;
    curve.toeOffPct = 60;
    GaitCycleChart chart;
    const QFont base = chart.chart()->titleFont();
    chart.setCurve(curve, QCoreApplication::translate("passo::ReviewPage", "Foot pitch"), QStringLiteral("°"), 1.0);
    QCoreApplication::removeTranslator(&translator);
    chart.resize(215, 300);  // the Italian demo's pane at the window's first size
    chart.show();
    QCoreApplication::processEvents();
    const QString narrow = chart.chart()->title();
    QVERIFY2(narrow.contains(QStringLiteral("<br>media ± DS di 7 cicli")), qPrintable(narrow));
    QVERIFY2(chart.chart()->titleFont().pointSizeF() >= 0.85 * base.pointSizeF() - 1e-9,
             qPrintable(QString::number(chart.chart()->titleFont().pointSizeF())));
    QStringList lines = narrow.split(QStringLiteral("<br>"));
    for (QString& line : lines) line.remove(QRegularExpression(QStringLiteral("<[^>]*>")));
    for (const QString& line : lines) {
      QVERIFY2(QFontMetricsF(chart.chart()->titleFont()).horizontalAdvance(line) <= 215 - 56, qPrintable(line));
    }
    chart.resize(600, 300);
    QCoreApplication::processEvents();
    QVERIFY2(!chart.chart()->title().contains(QStringLiteral("<br>")), qPrintable(chart.chart()->title()));
    const auto* x = qobject_cast<const QValueAxis*>(chart.chart()->axes(Qt::Horizontal).value(0));
    QVERIFY(x);
    QCOMPARE(x->tickCount(), 5);
  }

  // A report's per-stride dots are whole at the ends of the walk: the first and last strides' as many
  // pixels as a stride's in the middle (half of them, cut by the frame, before).
  void theFirstAndLastStridesDotsAreWhole() {
    constexpr double kMm = 10;  // pixels a millimetre
    QImage image(static_cast<int>(180 * kMm), static_cast<int>(60 * kMm), QImage::Format_RGB32);
    image.fill(Qt::white);
    Plot plot;
    plot.title = QStringLiteral("Stride length over the walk");
    PlotLine strides{{10, 20, 30}, {1.4, 1.5, 1.3}, QColor(255, 0, 0), {}, true};
    plot.lines.push_back(strides);
    {
      QPainter painter(&image);
      paintPlot(painter, QRectF(0, 0, image.width(), image.height()), plot, kMm);
    }
    // The dots' pixels in the left, middle and right thirds of the image.
    std::array<int, 3> red{};
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (c.red() > 200 && c.green() < 120 && c.blue() < 120) ++red[static_cast<std::size_t>(3 * x / image.width())];
      }
    }
    QVERIFY2(red[1] > 80, qPrintable(QString::number(red[1])));
    QVERIFY2(red[0] >= 0.8 * red[1] && red[2] >= 0.8 * red[1],
             qPrintable(QStringLiteral("%1 %2 %3").arg(red[0]).arg(red[1]).arg(red[2])));
  }

  // The reports in Italian and German (longer words): both feet, the test's result and the normal ranges
  // for an age and sex crowd the first page, whose last section then goes to page 2 (the plots under it when
  // they fit), in any language. The pages are rendered for a look (build/screenshots/report_<language>-N.png).
  void aTranslatedReportKeepsItsLayout() {
    const QString left = writeSimulated("left-walk-100", 10, QStringLiteral("left_translated.csv"));
    QVERIFY(!left.isEmpty());
    for (const QString& code : {QStringLiteral("it"), QStringLiteral("de")}) {
      QTranslator translator;
      QVERIFY(translator.load(QStringLiteral(":/i18n/passo_%1.qm").arg(code)));
      QCoreApplication::installTranslator(&translator);
      ReviewPage page;
      ReportContext context;
      context.placement = QStringLiteral("foot_right");
      context.patientId = QStringLiteral("P-0300");
      context.demographics = Demographics{60, Sex::Male};
      context.protocol = QStringLiteral("10 m walk");
      page.setReportContext(context);
      QString error;
      QVERIFY2(page.openRecording(m_walk, &error), qPrintable(error));
      QVERIFY2(page.addOtherFoot(left, &error), qPrintable(error));
      const QString pdf = QStringLiteral(PASSO_SCREENSHOT_DIR "/report_%1.pdf").arg(code);
      QDir().mkpath(QStringLiteral(PASSO_SCREENSHOT_DIR));
      QVERIFY2(page.exportPdf(pdf, &error), qPrintable(error));
      QCoreApplication::removeTranslator(&translator);
      QProcess render;
      render.start(QStandardPaths::findExecutable(QStringLiteral("pdftoppm")),
                   {QStringLiteral("-r"), QStringLiteral("60"), QStringLiteral("-png"), pdf,
                    QStringLiteral(PASSO_SCREENSHOT_DIR "/report_%1").arg(code)});
      QVERIFY(render.waitForFinished(20000) && render.exitCode() == 0);
      const QString first = pdfText(pdf, 1);
      // The flags paragraph ("20 ... 18 ...") is not on the first page: it went to the second.
      QVERIFY2(!first.contains(QRegularExpression(
                   QStringLiteral("\\b20\\b[^\\n]*\\b18\\b[^\\n]*Flag|20 [^\\n]*18 [^\\n]*[Ss]egnalat"))),
               qPrintable(first));
      QVERIFY2(first.contains(QStringLiteral("%1 2").arg(code == QStringLiteral("it") ? QStringLiteral("pagina")
                                                                                      : QStringLiteral("Seite"))),
               qPrintable(first));
      // The plot over the walk: its long title whole (the legend under it), not cut with an ellipsis.
      const QString second = pdfText(pdf, 2);
      const QString titleEnd =
          code == QStringLiteral("it") ? QStringLiteral("come triangoli)") : QStringLiteral("als Dreiecke)");
      QVERIFY2(second.contains(titleEnd) && !second.contains(QStringLiteral("…")), qPrintable(second));
    }
  }

 private:
  // What the core says of real analyses and calibrations, each sentence made to happen: warnings (a foot
  // walk's short holes, a gap, an accelerometer reading 1.05 g, a raw walk's uncalibrated magnetometer, a
  // recording cut off mid-line, a shank with and without the leg length, a lower back with and without its
  // height, a free-hand pose not still), a segment's method, model and signal, and refusals (the units, too
  // short, only standing, the wrong placement, a calibration session that cannot calibrate).
  void collectCoreSentences(std::vector<std::string>& warnings) {
    auto keep = [&](const auto& analysis) {
      QVERIFY(analysis);
      warnings.insert(warnings.end(), analysis->warnings.begin(), analysis->warnings.end());
      if constexpr (requires { analysis->eventMethod; }) {  // a segment's method, model and signal too
        for (const std::string* said : {&analysis->eventMethod, &analysis->lengthModel, &analysis->signalName}) {
          if (!said->empty()) warnings.push_back(*said);
        }
      }
    };
    auto raw = simulateScenario("loop", 5);
    QVERIFY(raw);
    auto loop = applyCalibration(raw->recording, truthCalibration(raw->model, raw->site.fieldUt));
    QVERIFY(loop);
    Recording gap = *loop, heavy = *loop;
    for (std::size_t k = 0; k < gap.size(); ++k) {
      if (gap.time_s[k] > 20 && gap.time_s[k] < 20.3) gap.time_s[k] = -1;  // 0.3 s lost
    }
    for (auto* channel : {&gap.acc, &gap.gyr, &gap.mag}) {
      std::size_t at = 0;
      for (std::size_t k = 0; k < gap.size(); ++k) {
        if (gap.time_s[k] >= 0) (*channel)[at++] = (*channel)[k];
      }
      channel->resize(at);
    }
    std::erase(gap.time_s, -1.0);
    gap.clipped.clear();
    for (Eigen::Vector3d& f : heavy.acc) f *= 1.05;
    keep(analyzeFoot(gap));
    // 50 ms lost in a swing: the stride is left out.
    keep(analyzeFoot(test::withSamplesLost(*loop, loop->time_s.front() + raw->strides[10].previousToeOff_s + 0.1, 10)));
    keep(analyzeFoot(heavy));
    keep(analyzeFoot(*toSi(raw->recording)));
    const QString cut = m_dir.filePath(QStringLiteral("cut_off.csv"));
    QVERIFY(writeRecordingCsv(*loop, cut.toStdString()));
    QFile file(cut);
    QVERIFY(file.resize(file.size() - 20));  // the last line loses its end
    auto cutOff = readRecordingCsv(cut.toStdString());
    QVERIFY(cutOff);
    keep(analyzeFoot(*cutOff));
    ReviewPage demo;
    QString error;
    QVERIFY2(demo.openRecording(QStringLiteral(PASSO_RESOURCES_DIR "/demo/xio_short_walk.csv"), &error),
             qPrintable(error));
    warnings.insert(warnings.end(), demo.session()->analysis().warnings.begin(),
                    demo.session()->analysis().warnings.end());
    auto shank = simulateScenario("shank-walk-100", 5);
    QVERIFY(shank);
    auto shankSi = applyCalibration(shank->recording, truthCalibration(shank->model, shank->site.fieldUt));
    QVERIFY(shankSi);
    keep(analyzeShank(*shankSi, Side::Right));
    LegSegmentSettings withLeg;
    withLeg.legLength_m = 0.9;
    keep(analyzeShank(*shankSi, Side::Right, withLeg));
    const auto lowerBack =
        test::sharedData() / "mobgap-lowerback" / "data_csv" / "HA" / "001" / "TimeMeasure1_Test5_Trial1.csv";
    if (QFileInfo::exists(QString::fromStdString(lowerBack.string()))) {
      auto trunk = parseRecordingCsv(test::mobgapAsPassoRecording(lowerBack), lowerBack.string());
      QVERIFY(trunk);
      keep(analyzeWaist(*toSi(*trunk)));
      WaistSettings withHeight;
      withHeight.pendulumLength_m = 0.95;
      keep(analyzeWaist(*toSi(*trunk), withHeight));
    }
    // And the refusals: a gyroscope in the wrong units or another frame's axes, times in milliseconds (with a header's
    // rate and without), a walk too short, a foot only standing, a shank read as a foot, a foot read as a lower back,
    // a lower back read as a shank.
    auto refused = [&](const auto& analysis) {
      QVERIFY(!analysis);
      warnings.push_back(analysis.error().message);
    };
    Recording brief = *loop, standing;
    brief.time_s.resize(200);
    brief.acc.resize(200);
    brief.gyr.resize(200);
    brief.mag.resize(200);
    brief.clipped.clear();
    for (int k = 0; k < 1000; ++k) {
      standing.time_s.push_back(k * 0.01);
      standing.acc.emplace_back(0.01 * std::sin(k), 0, 9.81);
      standing.gyr.emplace_back(0, 0.001 * std::cos(k), 0);
    }
    Recording degrees = *loop, milliseconds = *loop, undeclared = *loop, exchanged = *loop;
    for (Eigen::Vector3d& w : degrees.gyr) w *= 180 / std::numbers::pi;                  // deg/s read as rad/s
    for (Eigen::Vector3d& w : exchanged.gyr) w = Eigen::Vector3d(w.y(), w.x(), -w.z());  // another frame's axes
    for (double& t : milliseconds.time_s) t *= 1000;
    undeclared.headerSampleRateHz.reset();
    for (double& t : undeclared.time_s) t *= 1000;
    refused(analyzeFoot(degrees));
    refused(analyzeFoot(exchanged));
    refused(analyzeFoot(milliseconds));
    refused(analyzeFoot(undeclared));
    refused(analyzeFoot(brief));
    refused(analyzeFoot(standing));
    refused(analyzeFoot(*shankSi));
    refused(analyzeWaist(*loop));
    if (QFileInfo::exists(QString::fromStdString(lowerBack.string()))) {
      auto trunk = parseRecordingCsv(test::mobgapAsPassoRecording(lowerBack), lowerBack.string());
      refused(analyzeShank(*toSi(*trunk), Side::Right));
    }
    // And a calibration's: a free-hand pose held with the sensor not quite still (its specific force 3 % off).
    {
      const ImuModel model = randomImuModel(11);
      const SiteField site;
      Recording poses = simulateImu(freeHandScript(311).sample(200, site.gravityMps2), model, site, 19);
      for (std::size_t k = 0; k < poses.size(); ++k) {
        if (poses.time_s[k] > 10 && poses.time_s[k] < 11.5) poses.acc[k] *= 1.03;
      }
      auto accel = calibrateAccelerometer(poses);
      QVERIFY(accel);
      warnings.insert(warnings.end(), accel->warnings.begin(), accel->warnings.end());
      // And three refusals: an accelerometer session of one pose (a gyro rest), a gyro "rest" that is a free
      // rotation, a magnetometer session without its columns.
      refused(calibrateAccelerometer(simulateImu(restScript().sample(200, site.gravityMps2), model, site, 17)));
      refused(calibrateGyroscope(simulateImu(magRotationScript(211).sample(200, site.gravityMps2), model, site, 18)));
      Recording noMag = poses;
      noMag.mag.clear();
      refused(calibrateMagnetometer(noMag));
      // And a magnetometer rotation with a phone carried past for 8 s of it.
      Recording rotation = simulateImu(magRotationScript(311, 60).sample(200, site.gravityMps2), model, site, 20);
      test::carryAPhonePast(rotation, 20, 28);
      auto mag = calibrateMagnetometer(rotation);
      QVERIFY(mag && !mag->warnings.empty());
      warnings.insert(warnings.end(), mag->warnings.begin(), mag->warnings.end());
    }
  }

  // m_walk in `page` as a session's right foot (the other foot's recording is then the left's).
  bool openRightFoot(ReviewPage& page) {
    ReportContext context;
    context.placement = QStringLiteral("foot_right");
    page.setReportContext(context);
    QString error;
    return page.openRecording(m_walk, &error);
  }

  // A simulated scenario through its unit's true calibration, as `name` in m_dir (on `placement` when
  // given); its path, empty when not written.
  QString writeSimulated(const char* scenario, std::uint64_t seed, const QString& name,
                         const std::string& placement = {}) {
    auto session = simulateScenario(scenario, seed);
    if (!session) return {};
    auto si = applyCalibration(session->recording, truthCalibration(session->model, session->site.fieldUt));
    if (!si) return {};
    if (!placement.empty()) si->placement = placement;
    const QString path = m_dir.filePath(name);
    return writeRecordingCsv(*si, path.toStdString()) ? path : QString();
  }

  // The simulator walks one foot: a "left" foot is walk-90 (1.16 m strides in 1.33 s) to stand beside the
  // right foot's walk-100 (1.27 m, 1.2 s), a known asymmetry. Its path in m_dir; empty when not written.
  QString writeSlowerLeftFoot(const QString& name) { return writeSimulated("walk-90", 9, name, "foot_left"); }

  QTemporaryDir m_dir;
  QString m_walk;
};

QTEST_MAIN(ReviewTest)
#include "test_review.moc"
